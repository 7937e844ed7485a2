//! Aerodynamic coefficient tables C_D(α, Re), C_L(α, Re), C_M(α, Re) (seed Eqs. 11–13).
//!
//! File format (CSV, `#` starts a comment line, one header line):
//!
//! ```text
//! # provenance ...
//! alpha_deg, CD, CL, CM            (optionally a `Re` column anywhere)
//! 0.0, 1.10, 0.00, 0.000
//! ...
//! ```
//!
//! Angles are in degrees and must cover a full turn (a closing row at first + 360° is accepted when
//! it repeats the first row). With a `Re` column, the rows of each Reynolds number form one full-turn
//! block. Galloping depends on dC/dα, so each coefficient is interpolated in α with a periodic cubic
//! spline (C²), and between Reynolds-number blocks linearly in ln Re (clamped outside the range).

use std::f64::consts::TAU;
use std::fmt;
use std::path::{Path, PathBuf};

/// A table that could not be read, with the file and (1-based) line at fault.
#[derive(Debug, Clone, PartialEq)]
pub struct TableError {
    pub file: PathBuf,
    pub line: Option<usize>,
    pub message: String,
}

impl fmt::Display for TableError {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        match self.line {
            Some(line) => write!(f, "{}:{}: {}", self.file.display(), line, self.message),
            None => write!(f, "{}: {}", self.file.display(), self.message),
        }
    }
}

impl std::error::Error for TableError {}

/// Coefficients and their derivatives at one (α, Re).
#[derive(Debug, Clone, Copy, Default, PartialEq)]
pub struct CoeffSample {
    pub cd: f64,
    pub cl: f64,
    pub cm: f64,
    /// dC/dα per radian.
    pub dcd_dalpha: f64,
    pub dcl_dalpha: f64,
    pub dcm_dalpha: f64,
    /// dC/dRe (zero for a table without a Reynolds-number axis, or outside its range).
    pub dcd_dre: f64,
    pub dcl_dre: f64,
    pub dcm_dre: f64,
}

/// Periodic cubic spline over one full turn (period 2π) in α [rad].
#[derive(Debug, Clone, PartialEq)]
pub struct PeriodicSpline {
    /// Knots in [α0, α0 + 2π), strictly increasing.
    knots: Vec<f64>,
    values: Vec<f64>,
    /// Second derivatives at the knots.
    curvature: Vec<f64>,
}

impl PeriodicSpline {
    /// Builds the periodic interpolating cubic spline. Needs at least 3 knots spanning less than 2π.
    pub fn new(knots: Vec<f64>, values: Vec<f64>) -> Self {
        let n = knots.len();
        assert!(
            n >= 3 && values.len() == n,
            "periodic spline needs >= 3 knots"
        );
        let h = |i: usize| {
            if i + 1 < n {
                knots[i + 1] - knots[i]
            } else {
                knots[0] + TAU - knots[n - 1]
            }
        };
        let y = |i: usize| values[i % n];
        // Cyclic tridiagonal system h_{i-1} M_{i-1} + 2(h_{i-1}+h_i) M_i + h_i M_{i+1} = r_i.
        let mut sub = vec![0.0; n];
        let mut diag = vec![0.0; n];
        let mut sup = vec![0.0; n];
        let mut rhs = vec![0.0; n];
        for i in 0..n {
            let hp = h((i + n - 1) % n);
            let hi = h(i);
            sub[i] = hp;
            diag[i] = 2.0 * (hp + hi);
            sup[i] = hi;
            rhs[i] = 6.0 * ((y(i + 1) - y(i)) / hi - (y(i) - y(i + n - 1)) / hp);
        }
        let curvature = solve_cyclic_tridiagonal(&sub, &diag, &sup, &rhs);
        Self {
            knots,
            values,
            curvature,
        }
    }

    /// Value and first derivative at α [rad] (any real α; wrapped into the period).
    pub fn eval(&self, alpha: f64) -> (f64, f64) {
        let n = self.knots.len();
        let a0 = self.knots[0];
        let a = a0 + (alpha - a0).rem_euclid(TAU);
        // Index of the interval [k_i, k_{i+1}) containing a (the last one wraps to k_0 + 2π).
        let i = match self.knots.partition_point(|&k| k <= a) {
            0 => 0,
            p => p - 1,
        };
        let (x0, x1) = if i + 1 < n {
            (self.knots[i], self.knots[i + 1])
        } else {
            (self.knots[i], a0 + TAU)
        };
        let j = (i + 1) % n;
        let h = x1 - x0;
        let (y0, y1) = (self.values[i], self.values[j]);
        let (m0, m1) = (self.curvature[i], self.curvature[j]);
        let s = (x1 - a) / h;
        let t = (a - x0) / h;
        let value = s * y0 + t * y1 + ((s * s * s - s) * m0 + (t * t * t - t) * m1) * h * h / 6.0;
        let slope = (y1 - y0) / h + ((3.0 * t * t - 1.0) * m1 - (3.0 * s * s - 1.0) * m0) * h / 6.0;
        (value, slope)
    }
}

/// Solves a cyclic tridiagonal system (Sherman–Morrison on the Thomas algorithm).
/// Row i: sub[i]·x[i-1] + diag[i]·x[i] + sup[i]·x[i+1] = rhs[i], indices modulo n.
fn solve_cyclic_tridiagonal(sub: &[f64], diag: &[f64], sup: &[f64], rhs: &[f64]) -> Vec<f64> {
    let n = diag.len();
    let alpha = sup[n - 1]; // couples the last row to x[0]
    let beta = sub[0]; // couples the first row to x[n-1]
    let gamma = -diag[0];
    let mut b = diag.to_vec();
    b[0] -= gamma;
    b[n - 1] -= alpha * beta / gamma;
    let x = solve_tridiagonal(sub, &b, sup, rhs);
    let mut u = vec![0.0; n];
    u[0] = gamma;
    u[n - 1] = alpha;
    let z = solve_tridiagonal(sub, &b, sup, &u);
    let fact = (x[0] + beta * x[n - 1] / gamma) / (1.0 + z[0] + beta * z[n - 1] / gamma);
    x.iter().zip(&z).map(|(xi, zi)| xi - fact * zi).collect()
}

fn solve_tridiagonal(sub: &[f64], diag: &[f64], sup: &[f64], rhs: &[f64]) -> Vec<f64> {
    let n = diag.len();
    let mut c = vec![0.0; n];
    let mut d = vec![0.0; n];
    c[0] = sup[0] / diag[0];
    d[0] = rhs[0] / diag[0];
    for i in 1..n {
        let denom = diag[i] - sub[i] * c[i - 1];
        c[i] = sup[i] / denom;
        d[i] = (rhs[i] - sub[i] * d[i - 1]) / denom;
    }
    let mut x = vec![0.0; n];
    x[n - 1] = d[n - 1];
    for i in (0..n - 1).rev() {
        x[i] = d[i] - c[i] * x[i + 1];
    }
    x
}

/// The three coefficient curves at one Reynolds number.
#[derive(Debug, Clone, PartialEq)]
struct CoeffCurves {
    reynolds: f64,
    cd: PeriodicSpline,
    cl: PeriodicSpline,
    cm: PeriodicSpline,
}

impl CoeffCurves {
    fn eval(&self, alpha: f64) -> [(f64, f64); 3] {
        [
            self.cd.eval(alpha),
            self.cl.eval(alpha),
            self.cm.eval(alpha),
        ]
    }
}

/// A parsed coefficient table.
#[derive(Debug, Clone, PartialEq)]
pub struct AeroTable {
    source: PathBuf,
    /// Sorted by Reynolds number; a single entry (Re = NaN) without a Re axis.
    curves: Vec<CoeffCurves>,
}

/// One data row as read from the file.
struct Row {
    line: usize,
    alpha_deg: f64,
    reynolds: f64,
    c: [f64; 3],
}

impl AeroTable {
    /// Reads and validates a table file.
    pub fn from_file(path: &Path) -> Result<Self, TableError> {
        let text = std::fs::read_to_string(path).map_err(|e| TableError {
            file: path.to_path_buf(),
            line: None,
            message: format!("cannot read coefficient table: {e}"),
        })?;
        Self::parse(&text, path)
    }

    /// Parses table text; `source` names the file in error messages.
    pub fn parse(text: &str, source: &Path) -> Result<Self, TableError> {
        let err = |line: Option<usize>, message: String| TableError {
            file: source.to_path_buf(),
            line,
            message,
        };
        let mut header: Option<(usize, [usize; 4], Option<usize>, usize)> = None;
        let mut rows: Vec<Row> = Vec::new();
        for (idx, raw) in text.lines().enumerate() {
            let line_no = idx + 1;
            let line = raw.trim();
            if line.is_empty() || line.starts_with('#') {
                continue;
            }
            let fields: Vec<&str> = line.split(',').map(str::trim).collect();
            match header {
                None => {
                    let (cols, re_col) =
                        parse_header(&fields).map_err(|m| err(Some(line_no), m))?;
                    header = Some((line_no, cols, re_col, fields.len()));
                }
                Some((_, cols, re_col, width)) => {
                    if fields.len() != width {
                        return Err(err(
                            Some(line_no),
                            format!("expected {width} fields, found {}", fields.len()),
                        ));
                    }
                    let num = |col: usize| -> Result<f64, TableError> {
                        let v: f64 = fields[col].parse().map_err(|_| {
                            err(Some(line_no), format!("'{}' is not a number", fields[col]))
                        })?;
                        if v.is_finite() {
                            Ok(v)
                        } else {
                            Err(err(
                                Some(line_no),
                                format!("'{}' is not finite", fields[col]),
                            ))
                        }
                    };
                    let reynolds = match re_col {
                        Some(c) => {
                            let re = num(c)?;
                            if re <= 0.0 {
                                return Err(err(
                                    Some(line_no),
                                    format!("Reynolds number {re} must be positive"),
                                ));
                            }
                            re
                        }
                        None => f64::NAN,
                    };
                    rows.push(Row {
                        line: line_no,
                        alpha_deg: num(cols[0])?,
                        reynolds,
                        c: [num(cols[1])?, num(cols[2])?, num(cols[3])?],
                    });
                }
            }
        }
        let Some((header_line, _, re_col, _)) = header else {
            return Err(err(None, "no header line (alpha_deg, CD, CL, CM)".into()));
        };
        if rows.is_empty() {
            return Err(err(
                Some(header_line),
                "no data rows after the header".into(),
            ));
        }

        // Group into blocks of equal Re, in file order; blocks must not interleave.
        let mut blocks: Vec<Vec<Row>> = Vec::new();
        for row in rows {
            match blocks.last_mut() {
                Some(b) if same_re(b[0].reynolds, row.reynolds) => b.push(row),
                _ => {
                    if let Some(prev) = blocks.iter().find(|b| same_re(b[0].reynolds, row.reynolds))
                    {
                        return Err(err(
                            Some(row.line),
                            format!(
                                "rows for Re = {} must be contiguous (block started on line {})",
                                row.reynolds, prev[0].line
                            ),
                        ));
                    }
                    blocks.push(vec![row]);
                }
            }
        }
        let mut curves = blocks
            .into_iter()
            .map(|b| build_curves(b, &err))
            .collect::<Result<Vec<_>, _>>()?;
        if re_col.is_some() {
            curves.sort_by(|a, b| a.reynolds.total_cmp(&b.reynolds));
        }
        Ok(Self {
            source: source.to_path_buf(),
            curves,
        })
    }

    /// The file the table was read from.
    pub fn source(&self) -> &Path {
        &self.source
    }

    /// True when the table has a Reynolds-number axis with more than one block.
    pub fn has_reynolds_axis(&self) -> bool {
        self.curves.len() > 1
    }

    /// Coefficients at angle of attack α [rad] and Reynolds number `re`.
    pub fn eval(&self, alpha: f64, re: f64) -> CoeffSample {
        let n = self.curves.len();
        if n == 1 {
            return sample(self.curves[0].eval(alpha), [0.0; 3]);
        }
        let ln_re = re.max(f64::MIN_POSITIVE).ln();
        let first = &self.curves[0];
        let last = &self.curves[n - 1];
        if ln_re <= first.reynolds.ln() {
            return sample(first.eval(alpha), [0.0; 3]);
        }
        if ln_re >= last.reynolds.ln() {
            return sample(last.eval(alpha), [0.0; 3]);
        }
        let k = self.curves.partition_point(|c| c.reynolds.ln() <= ln_re) - 1;
        let (lo, hi) = (&self.curves[k], &self.curves[k + 1]);
        let (l0, l1) = (lo.reynolds.ln(), hi.reynolds.ln());
        let w = (ln_re - l0) / (l1 - l0);
        let (a, b) = (lo.eval(alpha), hi.eval(alpha));
        let mut mixed = [(0.0, 0.0); 3];
        let mut d_re = [0.0; 3];
        for i in 0..3 {
            mixed[i] = (
                (1.0 - w) * a[i].0 + w * b[i].0,
                (1.0 - w) * a[i].1 + w * b[i].1,
            );
            // dC/dRe = dC/dlnRe / Re
            d_re[i] = (b[i].0 - a[i].0) / (l1 - l0) / re;
        }
        sample(mixed, d_re)
    }
}

fn sample(c: [(f64, f64); 3], d_re: [f64; 3]) -> CoeffSample {
    CoeffSample {
        cd: c[0].0,
        cl: c[1].0,
        cm: c[2].0,
        dcd_dalpha: c[0].1,
        dcl_dalpha: c[1].1,
        dcm_dalpha: c[2].1,
        dcd_dre: d_re[0],
        dcl_dre: d_re[1],
        dcm_dre: d_re[2],
    }
}

fn same_re(a: f64, b: f64) -> bool {
    (a.is_nan() && b.is_nan()) || a == b
}

/// Header → ([alpha, CD, CL, CM] column indices, optional Re column index).
fn parse_header(fields: &[&str]) -> Result<([usize; 4], Option<usize>), String> {
    let find = |names: &[&str]| {
        fields
            .iter()
            .position(|f| names.iter().any(|n| f.eq_ignore_ascii_case(n)))
    };
    let need = |names: &[&str]| {
        find(names).ok_or_else(|| {
            format!(
                "header must name columns alpha_deg, CD, CL, CM (missing '{}'); found '{}'",
                names[0],
                fields.join(",")
            )
        })
    };
    let cols = [
        need(&["alpha_deg", "alpha"])?,
        need(&["CD", "C_D"])?,
        need(&["CL", "C_L"])?,
        need(&["CM", "C_M"])?,
    ];
    let re = find(&["Re", "Reynolds"]);
    Ok((cols, re))
}

fn build_curves(
    mut rows: Vec<Row>,
    err: &impl Fn(Option<usize>, String) -> TableError,
) -> Result<CoeffCurves, TableError> {
    for pair in rows.windows(2) {
        if pair[1].alpha_deg <= pair[0].alpha_deg {
            return Err(err(
                Some(pair[1].line),
                format!(
                    "alpha_deg must increase strictly ({} follows {})",
                    pair[1].alpha_deg, pair[0].alpha_deg
                ),
            ));
        }
    }
    let first_alpha = rows[0].alpha_deg;
    let span = rows[rows.len() - 1].alpha_deg - first_alpha;
    if span > 360.0 + 1e-9 {
        let bad = rows
            .iter()
            .find(|r| r.alpha_deg - first_alpha > 360.0 + 1e-9);
        return Err(err(
            bad.map(|r| r.line),
            "alpha_deg spans more than one full turn (360°)".into(),
        ));
    }
    if (span - 360.0).abs() <= 1e-9 {
        // Closing row: must repeat the first one, then it is redundant.
        let closing = rows.pop().expect("non-empty");
        let same = closing
            .c
            .iter()
            .zip(&rows[0].c)
            .all(|(a, b)| (a - b).abs() <= 1e-9 * (1.0 + b.abs()));
        if !same {
            return Err(err(
                Some(closing.line),
                format!(
                    "row at alpha_deg = {} closes the turn but differs from the row at {}",
                    closing.alpha_deg, first_alpha
                ),
            ));
        }
    }
    if rows.len() < 4 {
        return Err(err(
            Some(rows[rows.len() - 1].line),
            format!(
                "need at least 4 distinct angles over a full turn, found {}",
                rows.len()
            ),
        ));
    }
    let max_gap = rows
        .windows(2)
        .map(|p| p[1].alpha_deg - p[0].alpha_deg)
        .fold(0.0, f64::max);
    let wrap_gap = first_alpha + 360.0 - rows[rows.len() - 1].alpha_deg;
    if wrap_gap > max_gap * 1.5 + 1e-9 {
        return Err(err(
            Some(rows[rows.len() - 1].line),
            format!(
                "alpha_deg must cover a full turn: gap of {wrap_gap}° from the last angle back to \
                 {first_alpha}° + 360°, larger than the table spacing ({max_gap}°)"
            ),
        ));
    }
    let knots: Vec<f64> = rows.iter().map(|r| r.alpha_deg.to_radians()).collect();
    let column = |k: usize| rows.iter().map(|r| r.c[k]).collect::<Vec<_>>();
    Ok(CoeffCurves {
        reynolds: rows[0].reynolds,
        cd: PeriodicSpline::new(knots.clone(), column(0)),
        cl: PeriodicSpline::new(knots.clone(), column(1)),
        cm: PeriodicSpline::new(knots, column(2)),
    })
}

#[cfg(test)]
mod tests {
    use super::*;

    fn table_text(n: usize, f: impl Fn(f64) -> [f64; 3]) -> String {
        let mut s = String::from("# test table\nalpha_deg,CD,CL,CM\n");
        for i in 0..n {
            let a = 360.0 * i as f64 / n as f64;
            let c = f(a.to_radians());
            s.push_str(&format!("{a},{},{},{}\n", c[0], c[1], c[2]));
        }
        s
    }

    #[test]
    fn spline_reproduces_smooth_periodic_function_and_its_slope() {
        let text = table_text(72, |a| {
            [1.0 + 0.3 * a.cos(), 0.5 * (2.0 * a).sin(), 0.1 * a.sin()]
        });
        let t = AeroTable::parse(&text, Path::new("mem.csv")).unwrap();
        for k in 0..1000 {
            let a = -7.0 + 14.0 * k as f64 / 1000.0; // also outside [0, 2π)
            let s = t.eval(a, 1e5);
            assert!((s.cd - (1.0 + 0.3 * a.cos())).abs() < 2e-5, "cd at {a}");
            assert!((s.cl - 0.5 * (2.0 * a).sin()).abs() < 2e-5, "cl at {a}");
            assert!((s.dcl_dalpha - (2.0 * a).cos()).abs() < 2e-3, "dcl at {a}");
            assert!((s.dcd_dalpha + 0.3 * a.sin()).abs() < 1e-3, "dcd at {a}");
        }
    }

    #[test]
    fn spline_interpolates_knots_and_is_c1_at_the_wrap() {
        // Non-uniform knots with arbitrary values.
        let knots: Vec<f64> = [0.0, 20.0, 35.0, 90.0, 180.0, 200.0, 300.0]
            .iter()
            .map(|d: &f64| d.to_radians())
            .collect();
        let values = vec![1.0, -0.5, 0.3, 2.0, 0.0, 0.7, -1.2];
        let s = PeriodicSpline::new(knots.clone(), values.clone());
        for (k, v) in knots.iter().zip(&values) {
            assert!((s.eval(*k).0 - v).abs() < 1e-12);
        }
        let eps = 1e-7;
        for k in &knots {
            let (l, dl) = s.eval(k - eps);
            let (r, dr) = s.eval(k + eps);
            assert!((l - r).abs() < 1e-5 && (dl - dr).abs() < 1e-5, "C1 at {k}");
        }
        let (a, da) = s.eval(TAU - 1e-9);
        let (b, db) = s.eval(0.0);
        assert!((a - b).abs() < 1e-6 && (da - db).abs() < 1e-5);
    }

    #[test]
    fn closing_row_is_accepted_when_equal_and_rejected_when_not() {
        let mut text = table_text(8, |_| [1.0, 0.2, 0.0]);
        text.push_str("360,1.0,0.2,0.0\n");
        assert!(AeroTable::parse(&text, Path::new("a.csv")).is_ok());
        let mut bad = table_text(8, |_| [1.0, 0.2, 0.0]);
        bad.push_str("360,1.5,0.2,0.0\n");
        let e = AeroTable::parse(&bad, Path::new("a.csv")).unwrap_err();
        assert_eq!(e.line, Some(11));
        assert!(e.to_string().starts_with("a.csv:11:"), "{e}");
    }

    #[test]
    fn malformed_tables_name_file_and_line() {
        let cases = [
            ("alpha_deg,CD,CL\n0,1,0\n", 1, "missing 'CM'"),
            (
                "alpha_deg,CD,CL,CM\n0,1,0,0\n90,1,x,0\n",
                3,
                "'x' is not a number",
            ),
            (
                "alpha_deg,CD,CL,CM\n0,1,0,0\n90,1,0\n",
                3,
                "expected 4 fields",
            ),
            (
                "alpha_deg,CD,CL,CM\n0,1,0,0\n90,1,0,0\n45,1,0,0\n",
                4,
                "increase strictly",
            ),
            (
                "alpha_deg,CD,CL,CM\n0,1,0,0\n10,1,0,0\n20,1,0,0\n30,1,0,0\n",
                5,
                "full turn",
            ),
            (
                "alpha_deg,CD,CL,CM\n0,1,0,0\n90,1,0,0\n180,1,nan,0\n",
                4,
                "not finite",
            ),
        ];
        for (text, line, msg) in cases {
            let e = AeroTable::parse(text, Path::new("t.csv")).unwrap_err();
            assert_eq!(e.line, Some(line), "{e}");
            assert!(e.message.contains(msg), "{e}");
        }
        let e = AeroTable::parse("# only comments\n", Path::new("t.csv")).unwrap_err();
        assert!(e.message.contains("no header"));
        let e = AeroTable::from_file(Path::new("/nonexistent/table.csv")).unwrap_err();
        assert!(e.to_string().contains("/nonexistent/table.csv"));
    }

    #[test]
    fn reynolds_axis_interpolates_linearly_in_log_re_and_clamps() {
        let mut text = String::from("Re,alpha_deg,CD,CL,CM\n");
        for (re, cd) in [(1e4, 1.0), (1e5, 2.0)] {
            for i in 0..8 {
                text.push_str(&format!("{re},{},{cd},0,0\n", 45 * i));
            }
        }
        let t = AeroTable::parse(&text, Path::new("re.csv")).unwrap();
        assert!(t.has_reynolds_axis());
        let mid = t.eval(0.3, 10f64.powf(4.5));
        assert!((mid.cd - 1.5).abs() < 1e-12);
        let expected_slope = 1.0 / (10f64.ln()) / 10f64.powf(4.5);
        assert!((mid.dcd_dre - expected_slope).abs() < 1e-12 * expected_slope.abs() + 1e-18);
        assert_eq!(t.eval(0.3, 1e3).cd, 1.0);
        assert_eq!(t.eval(0.3, 1e6).cd, 2.0);
        assert_eq!(t.eval(0.3, 1e6).dcd_dre, 0.0);
    }
}
