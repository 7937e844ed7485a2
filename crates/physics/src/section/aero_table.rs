//! Aerodynamic coefficient tables C_D(α, Re, ϕ), C_L(α, Re, ϕ), C_M(α, Re, ϕ) (seed Eqs. 11–13).
//!
//! File format (CSV, `#` starts a comment line, one header line, an optional UTF-8 byte-order
//! mark before it):
//!
//! ```text
//! # provenance ...
//! alpha_deg, CD, CL, CM            (optionally `Re` and/or `phi_deg` columns anywhere)
//! 0.0, 1.10, 0.00, 0.000
//! ...
//! ```
//!
//! Angles are in degrees and must cover a full turn (a closing row at first + 360° is accepted when
//! it repeats the first row). With a `Re` column, the rows of each Reynolds number form one full-turn
//! block; with a `phi_deg` column (cable–wind angle ϕ, 0°–180°, 90° = wind normal to the cable)
//! the rows of each ϕ form one block, which may itself consist of Re blocks (every combination of
//! the two columns is allowed; each (ϕ, Re) pair is one contiguous full-turn block, and each ϕ
//! block may have its own set of Reynolds numbers). Galloping depends on dC/dα, so each
//! coefficient is interpolated in α with a periodic cubic spline (C²), between Reynolds-number
//! blocks linearly in ln Re and between ϕ blocks linearly in ϕ (both clamped outside the range).
//!
//! Rules that keep every evaluation finite (checked at parse time, the error names file, line and
//! rule): |alpha_deg| ≤ [`MAX_ALPHA_DEG`]; consecutive knots, including the wrap from the last
//! back to the first + 360°, at least [`MIN_KNOT_SPACING`] rad apart *after* conversion to radians
//! (so the spline's divided differences (C_{i+1} − C_i)/h stay bounded); |C| ≤ [`MAX_COEFFICIENT`]
//! (with the bounded spacing, the spline's values, slopes and the loads q·D·C stay finite);
//! adjacent Reynolds numbers at least a factor 1 + [`MIN_RE_RATIO`] apart (so ln Re steps are
//! resolved). The parser runs in time linear in the file size (a hash map finds earlier blocks).

use std::collections::HashMap;
use std::f64::consts::TAU;
use std::fmt;
use std::path::{Path, PathBuf};
use std::sync::Arc;

use super::geometry::LeadingEdge;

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

/// Coefficients and their derivatives at one (α, Re, ϕ).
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
    /// dC/dϕ per radian: the slope of the linear interpolation between the `phi_deg` blocks
    /// (zero without that axis or outside its range; at a block the slope of the interval above).
    pub dcd_dphi: f64,
    pub dcl_dphi: f64,
    pub dcm_dphi: f64,
}

/// Periodic cubic spline over one full turn (period 2π) in α [rad].
#[derive(Debug, Clone, PartialEq)]
pub struct PeriodicSpline {
    /// Knots in [α0, α0 + 2π), strictly increasing.
    knots: Vec<f64>,
    values: Vec<f64>,
    /// Second derivatives at the knots.
    curvature: Vec<f64>,
    /// The knot spacing when the knots are evenly spaced (a table's usual 1° or 5° grid), which
    /// finds the interval of an angle without a search; NaN otherwise.
    even_step: f64,
    /// 1 / even_step (a first guess of the interval, corrected exactly, without a division).
    inverse_step: f64,
    /// Each interval's cubic in u = (α − k_i)/h_i ∈ [0, 1), coefficients of 1, u, u², u³, and
    /// 1/h_i: the values alone without a division ([`PeriodicSpline::value_at`]).
    cubics: Vec<[f64; 5]>,
}

/// The knot interval [x0, x1) holding an angle (wrapped into the period): its knots i and j,
/// width h and the angle's barycentric weights s = (x1 − α)/h, t = (α − x0)/h — what every
/// spline on the same knots needs at that angle.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct KnotInterval {
    i: usize,
    j: usize,
    h: f64,
    s: f64,
    t: f64,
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
        let step = (knots[n - 1] - knots[0]) / (n - 1) as f64;
        let even = (1..n).all(|i| (knots[i] - knots[i - 1] - step).abs() <= 1e-9 * step);
        // The interval's spline s y0 + t y1 + (h²/6)((s³ − s) m0 + (t³ − t) m1), s = 1 − u, t = u,
        // expanded in powers of u.
        let cubics = (0..n)
            .map(|i| {
                let (j, hi) = ((i + 1) % n, h(i));
                let (y0, y1, m0, m1) = (values[i], values[j], curvature[i], curvature[j]);
                let c = hi * hi / 6.0;
                [
                    y0,
                    (y1 - y0) - c * (2.0 * m0 + m1),
                    3.0 * c * m0,
                    c * (m1 - m0),
                    1.0 / hi,
                ]
            })
            .collect();
        Self {
            knots,
            values,
            curvature,
            even_step: if even { step } else { f64::NAN },
            inverse_step: if even { 1.0 / step } else { f64::NAN },
            cubics,
        }
    }

    /// Value and first derivative at α [rad] (any real α; wrapped into the period).
    pub fn eval(&self, alpha: f64) -> (f64, f64) {
        self.eval_at(self.locate(alpha))
    }

    /// α [rad] wrapped into the period and the interval [k_i, k_{i+1}) containing it (the last
    /// one wraps to k_0 + 2π): the binary search's interval, found directly on an even grid.
    #[inline(always)]
    pub fn locate(&self, alpha: f64) -> KnotInterval {
        let n = self.knots.len();
        let a0 = self.knots[0];
        let (i, a) = self.position(alpha);
        let (x0, x1) = if i + 1 < n {
            (self.knots[i], self.knots[i + 1])
        } else {
            (self.knots[i], a0 + TAU)
        };
        let h = x1 - x0;
        KnotInterval {
            i,
            j: if i + 1 < n { i + 1 } else { 0 },
            h,
            s: (x1 - a) / h,
            t: (a - x0) / h,
        }
    }

    /// The value alone at α in interval i ([`PeriodicSpline::position`]) of this spline or of one
    /// on the same knots: equal to [`PeriodicSpline::eval_at`]'s to rounding, from the
    /// interval's cubic (three multiply-adds, no division).
    #[inline(always)]
    pub fn value_at(&self, (i, a): (usize, f64)) -> f64 {
        let [c0, c1, c2, c3, inverse_width] = self.cubics[i];
        let u = (a - self.knots[i]) * inverse_width;
        c0 + u * (c1 + u * (c2 + u * c3))
    }

    /// α [rad] wrapped into the period and the index i of the interval [k_i, k_{i+1}) holding it,
    /// as (i, wrapped α).
    #[inline(always)]
    pub fn position(&self, alpha: f64) -> (usize, f64) {
        let n = self.knots.len();
        let a0 = self.knots[0];
        let r = alpha - a0;
        // rem_euclid returns an angle already in the period unchanged.
        let a = a0
            + if (0.0..TAU).contains(&r) {
                r
            } else {
                r.rem_euclid(TAU)
            };
        let p = if self.even_step.is_nan() {
            self.knots.partition_point(|&k| k <= a)
        } else {
            // The number of knots at or below a, from the grid and then exactly.
            let mut p = (((a - a0) * self.inverse_step) as usize + 1).min(n);
            while p < n && self.knots[p] <= a {
                p += 1;
            }
            while p > 0 && self.knots[p - 1] > a {
                p -= 1;
            }
            p
        };
        (p.saturating_sub(1), a)
    }

    /// Value and first derivative in a located interval (of this spline or of one on the same
    /// knots).
    #[inline(always)]
    pub fn eval_at(&self, at: KnotInterval) -> (f64, f64) {
        let KnotInterval { i, j, h, s, t } = at;
        let (y0, y1) = (self.values[i], self.values[j]);
        let (m0, m1) = (self.curvature[i], self.curvature[j]);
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

/// Smallest allowed distance between consecutive angle knots, in radians (≈ 5.7e-5°): far above
/// the spacing of doubles near 2π (≈ 8.9e-16), so knots never coincide after conversion to
/// radians and the spline's slopes are bounded by 2·[`MAX_COEFFICIENT`] / MIN_KNOT_SPACING.
pub const MIN_KNOT_SPACING: f64 = 1e-6;
/// Largest allowed |C_D|, |C_L|, |C_M| (measured coefficients are O(1)).
pub const MAX_COEFFICIENT: f64 = 1e3;
/// Largest allowed |alpha_deg|.
pub const MAX_ALPHA_DEG: f64 = 720.0;
/// Adjacent Reynolds numbers of a ϕ block must satisfy Re_{k+1} ≥ (1 + MIN_RE_RATIO) Re_k.
pub const MIN_RE_RATIO: f64 = 1e-6;

/// The three coefficient curves at one Reynolds number, on the same knots (one table row each).
#[derive(Debug, Clone, PartialEq)]
struct CoeffCurves {
    reynolds: f64,
    cd: PeriodicSpline,
    cl: PeriodicSpline,
    cm: PeriodicSpline,
}

impl CoeffCurves {
    /// C_D, C_L, C_M alone at α ([`PeriodicSpline::value_at`]).
    #[inline(always)]
    fn values(&self, alpha: f64) -> [f64; 3] {
        let at = self.cd.position(alpha);
        [
            self.cd.value_at(at),
            self.cl.value_at(at),
            self.cm.value_at(at),
        ]
    }

    #[inline(always)]
    fn eval(&self, alpha: f64) -> [(f64, f64); 3] {
        let at = self.cd.locate(alpha);
        [
            self.cd.eval_at(at),
            self.cl.eval_at(at),
            self.cm.eval_at(at),
        ]
    }
}

/// The curves at one cable–wind angle ϕ: one or more Reynolds-number blocks.
#[derive(Debug, Clone, PartialEq)]
struct PhiBlock {
    /// ϕ [rad] (NaN without a ϕ axis).
    phi: f64,
    /// Sorted by Reynolds number; a single entry (Re = NaN) without a Re axis.
    curves: Vec<CoeffCurves>,
}

impl PhiBlock {
    /// Values and α-slopes at (α, Re), and dC/dRe.
    #[inline(always)]
    fn eval(&self, alpha: f64, re: f64) -> ([(f64, f64); 3], [f64; 3]) {
        let n = self.curves.len();
        if n == 1 {
            return (self.curves[0].eval(alpha), [0.0; 3]);
        }
        let ln_re = re.max(f64::MIN_POSITIVE).ln();
        let first = &self.curves[0];
        let last = &self.curves[n - 1];
        if ln_re <= first.reynolds.ln() {
            return (first.eval(alpha), [0.0; 3]);
        }
        if ln_re >= last.reynolds.ln() {
            return (last.eval(alpha), [0.0; 3]);
        }
        let k = self.curves.partition_point(|c| c.reynolds.ln() <= ln_re) - 1;
        let (lo, hi) = (&self.curves[k], &self.curves[k + 1]);
        let (l0, l1) = (lo.reynolds.ln(), hi.reynolds.ln());
        let w = (ln_re - l0) / (l1 - l0);
        let (a, b) = (lo.eval(alpha), hi.eval(alpha));
        // dC/dRe = dC/dlnRe / Re
        let d_re = std::array::from_fn(|i| (b[i].0 - a[i].0) / (l1 - l0) / re);
        (mix(a, b, w), d_re)
    }
}

/// (1 − w)·a + w·b for values and slopes.
fn mix(a: [(f64, f64); 3], b: [(f64, f64); 3], w: f64) -> [(f64, f64); 3] {
    std::array::from_fn(|i| {
        (
            (1.0 - w) * a[i].0 + w * b[i].0,
            (1.0 - w) * a[i].1 + w * b[i].1,
        )
    })
}

/// A parsed coefficient table, optionally with the section's leading edge R_δ(α), δ(α) (from a
/// section geometry: the reference point of the loads as a function of the angle of attack, like
/// the coefficients).
#[derive(Debug, Clone, PartialEq)]
pub struct AeroTable {
    source: PathBuf,
    /// Sorted by ϕ; a single entry (ϕ = NaN) without a ϕ axis.
    blocks: Vec<PhiBlock>,
    leading_edge: Option<Arc<LeadingEdge>>,
}

/// One data row as read from the file.
struct Row {
    line: usize,
    alpha_deg: f64,
    reynolds: f64,
    /// ϕ [rad], NaN without a `phi_deg` column.
    phi: f64,
    c: [f64; 3],
}

/// Column indices from the header.
#[derive(Clone, Copy)]
struct Columns {
    /// alpha, CD, CL, CM.
    main: [usize; 4],
    re: Option<usize>,
    phi: Option<usize>,
    width: usize,
}

/// A block key: the bits of (ϕ, Re), NaN for a missing axis (one canonical NaN), −0 as +0.
fn block_key(phi: f64, re: f64) -> (u64, u64) {
    let bits = |v: f64| {
        if v.is_nan() {
            f64::NAN.to_bits()
        } else {
            (v + 0.0).to_bits()
        }
    };
    (bits(phi), bits(re))
}

impl AeroTable {
    /// Reads and validates a table file.
    pub fn from_file(path: &Path) -> Result<Self, TableError> {
        // Regular files only, size-limited (a FIFO would block, /dev/zero fill the memory).
        let text =
            icedsection_numerics::files::read_regular_file(path).map_err(|e| TableError {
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
        let text = text.strip_prefix('\u{feff}').unwrap_or(text);
        let mut header: Option<(usize, Columns)> = None;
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
                    let cols = parse_header(&fields).map_err(|m| err(Some(line_no), m))?;
                    header = Some((line_no, cols));
                }
                Some((_, cols)) => {
                    rows.push(parse_row(&fields, &cols).map_err(|m| err(Some(line_no), m))?);
                    rows.last_mut().expect("pushed").line = line_no;
                }
            }
        }
        let Some((header_line, cols)) = header else {
            return Err(err(None, "no header line (alpha_deg, CD, CL, CM)".into()));
        };
        if rows.is_empty() {
            return Err(err(
                Some(header_line),
                "no data rows after the header".into(),
            ));
        }

        // Group into blocks of equal (ϕ, Re), in file order; blocks must not interleave. The map
        // from a block's key to its first line keeps this linear in the number of rows.
        let mut blocks: Vec<Vec<Row>> = Vec::new();
        let mut started: HashMap<(u64, u64), usize> = HashMap::new();
        for row in rows {
            let key = block_key(row.phi, row.reynolds);
            match blocks.last_mut() {
                Some(b) if block_key(b[0].phi, b[0].reynolds) == key => b.push(row),
                _ => {
                    if let Some(first_line) = started.insert(key, row.line) {
                        return Err(err(
                            Some(row.line),
                            format!(
                                "rows for {} must be contiguous (block started on line {first_line})",
                                block_name(&cols, row.phi, row.reynolds)
                            ),
                        ));
                    }
                    blocks.push(vec![row]);
                }
            }
        }
        // (ϕ, Re, first line, curves), sorted by ϕ then Re.
        let mut curves = blocks
            .into_iter()
            .map(|b| {
                let (phi, line) = (b[0].phi, b[0].line);
                build_curves(b, &err).map(|c| (phi, line, c))
            })
            .collect::<Result<Vec<_>, _>>()?;
        curves.sort_by(|a, b| {
            a.0.total_cmp(&b.0)
                .then(a.2.reynolds.total_cmp(&b.2.reynolds))
        });
        let mut phi_blocks: Vec<PhiBlock> = Vec::new();
        let mut last_line = 0;
        for (phi, line, c) in curves {
            match phi_blocks.last_mut() {
                Some(b) if block_key(b.phi, 0.0) == block_key(phi, 0.0) => {
                    let prev = b.curves.last().expect("non-empty").reynolds;
                    if c.reynolds < prev * (1.0 + MIN_RE_RATIO) {
                        return Err(err(
                            Some(line.max(last_line)),
                            format!(
                                "Reynolds numbers {prev} and {} are closer than a factor 1 + \
                                 {MIN_RE_RATIO}",
                                c.reynolds
                            ),
                        ));
                    }
                    b.curves.push(c);
                }
                _ => phi_blocks.push(PhiBlock {
                    phi,
                    curves: vec![c],
                }),
            }
            last_line = line;
        }
        Ok(Self {
            source: source.to_path_buf(),
            blocks: phi_blocks,
            leading_edge: None,
        })
    }

    /// The table with the reference point at this leading edge instead of the constant R_δ, δ.
    pub fn with_leading_edge(self, leading_edge: Arc<LeadingEdge>) -> Self {
        Self {
            leading_edge: Some(leading_edge),
            ..self
        }
    }

    /// The leading edge R_δ(α), δ(α), when the table carries one.
    pub fn leading_edge(&self) -> Option<&LeadingEdge> {
        self.leading_edge.as_deref()
    }

    /// The file the table was read from.
    pub fn source(&self) -> &Path {
        &self.source
    }

    /// True when the table has a Reynolds-number axis with more than one block.
    pub fn has_reynolds_axis(&self) -> bool {
        self.blocks.iter().any(|b| b.curves.len() > 1)
    }

    /// True when the table has a cable–wind-angle axis with more than one block.
    pub fn has_phi_axis(&self) -> bool {
        self.blocks.len() > 1
    }

    /// Coefficients at angle of attack α [rad], Reynolds number `re` and cable–wind angle ϕ [rad]
    /// (ϕ is ignored by a table without a `phi_deg` axis).
    /// C_D, C_L, C_M alone at (α, Re, ϕ): [`AeroTable::eval`]'s values to rounding, cheaper
    /// for a table of one curve set (no Reynolds-number or ϕ axis), which needs neither the
    /// slopes nor the interpolation between blocks.
    #[inline(always)]
    pub fn coefficients(&self, alpha: f64, re: f64, phi: f64) -> [f64; 3] {
        match self.blocks.as_slice() {
            [block] if block.curves.len() == 1 => block.curves[0].values(alpha),
            _ => {
                let c = self.eval(alpha, re, phi);
                [c.cd, c.cl, c.cm]
            }
        }
    }

    pub fn eval(&self, alpha: f64, re: f64, phi: f64) -> CoeffSample {
        let n = self.blocks.len();
        let (first, last) = (&self.blocks[0], &self.blocks[n - 1]);
        if n == 1 || phi.is_nan() || phi <= first.phi {
            return sample(first.eval(alpha, re), [0.0; 3]);
        }
        if phi >= last.phi {
            return sample(last.eval(alpha, re), [0.0; 3]);
        }
        let k = self.blocks.partition_point(|b| b.phi <= phi) - 1;
        let (lo, hi) = (&self.blocks[k], &self.blocks[k + 1]);
        let w = (phi - lo.phi) / (hi.phi - lo.phi);
        let (a, da) = lo.eval(alpha, re);
        let (b, db) = hi.eval(alpha, re);
        let d_phi = std::array::from_fn(|i| (b[i].0 - a[i].0) / (hi.phi - lo.phi));
        sample(
            (
                mix(a, b, w),
                std::array::from_fn(|i| (1.0 - w) * da[i] + w * db[i]),
            ),
            d_phi,
        )
    }
}

fn sample((c, d_re): ([(f64, f64); 3], [f64; 3]), d_phi: [f64; 3]) -> CoeffSample {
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
        dcd_dphi: d_phi[0],
        dcl_dphi: d_phi[1],
        dcm_dphi: d_phi[2],
    }
}

/// "Re = …", "phi_deg = …" or both, for messages.
fn block_name(cols: &Columns, phi: f64, re: f64) -> String {
    match (cols.phi, cols.re) {
        (Some(_), Some(_)) => format!("phi_deg = {}, Re = {re}", phi.to_degrees()),
        (Some(_), None) => format!("phi_deg = {}", phi.to_degrees()),
        _ => format!("Re = {re}"),
    }
}

/// Header → column indices.
fn parse_header(fields: &[&str]) -> Result<Columns, String> {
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
                fields.join(",").escape_debug()
            )
        })
    };
    Ok(Columns {
        main: [
            need(&["alpha_deg", "alpha"])?,
            need(&["CD", "C_D"])?,
            need(&["CL", "C_L"])?,
            need(&["CM", "C_M"])?,
        ],
        re: find(&["Re", "Reynolds"]),
        phi: find(&["phi_deg", "phi"]),
        width: fields.len(),
    })
}

/// One data row (its `line` is set by the caller); errors are messages without the location.
fn parse_row(fields: &[&str], cols: &Columns) -> Result<Row, String> {
    if fields.len() != cols.width {
        return Err(format!(
            "expected {} fields, found {}",
            cols.width,
            fields.len()
        ));
    }
    let num = |col: usize| -> Result<f64, String> {
        let text = fields[col];
        let v: f64 = text
            .parse()
            .map_err(|_| format!("'{}' is not a number", text.escape_debug()))?;
        if v.is_finite() {
            Ok(v)
        } else {
            Err(format!("'{text}' is not finite"))
        }
    };
    let bounded = |col: usize, name: &str, max: f64| -> Result<f64, String> {
        let v = num(col)?;
        if v.abs() <= max {
            Ok(v)
        } else {
            Err(format!("{name} = {v} exceeds the bound |{name}| <= {max}"))
        }
    };
    let reynolds = match cols.re {
        Some(c) => {
            let re = num(c)?;
            if re <= 0.0 {
                return Err(format!("Reynolds number {re} must be positive"));
            }
            re
        }
        None => f64::NAN,
    };
    let phi = match cols.phi {
        Some(c) => {
            let phi = num(c)?;
            if !(0.0..=180.0).contains(&phi) {
                return Err(format!("phi_deg = {phi} must lie in [0, 180]"));
            }
            phi.to_radians()
        }
        None => f64::NAN,
    };
    let [a, cd, cl, cm] = cols.main;
    Ok(Row {
        line: 0,
        alpha_deg: bounded(a, "alpha_deg", MAX_ALPHA_DEG)?,
        reynolds,
        phi,
        c: [
            bounded(cd, "CD", MAX_COEFFICIENT)?,
            bounded(cl, "CL", MAX_COEFFICIENT)?,
            bounded(cm, "CM", MAX_COEFFICIENT)?,
        ],
    })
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
    let n = knots.len();
    for i in 0..n {
        let (h, line) = if i + 1 < n {
            (knots[i + 1] - knots[i], rows[i + 1].line)
        } else {
            (knots[0] + TAU - knots[n - 1], rows[n - 1].line)
        };
        if h < MIN_KNOT_SPACING {
            return Err(err(
                Some(line),
                format!(
                    "alpha_deg knots {}° and {}° are {h:e} rad apart in radians, less than the \
                     minimum knot spacing {MIN_KNOT_SPACING:e} rad",
                    rows[i].alpha_deg,
                    rows[(i + 1) % n].alpha_deg
                ),
            ));
        }
    }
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
    use std::f64::consts::FRAC_PI_2;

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
            let s = t.eval(a, 1e5, FRAC_PI_2);
            assert!((s.cd - (1.0 + 0.3 * a.cos())).abs() < 2e-5, "cd at {a}");
            assert!((s.cl - 0.5 * (2.0 * a).sin()).abs() < 2e-5, "cl at {a}");
            assert!((s.dcl_dalpha - (2.0 * a).cos()).abs() < 2e-3, "dcl at {a}");
            assert!((s.dcd_dalpha + 0.3 * a.sin()).abs() < 1e-3, "dcd at {a}");
        }
    }

    #[test]
    fn values_alone_equal_the_full_evaluation_to_rounding() {
        // An even grid (the O(1) lookup) and uneven knots (the search), angles in and outside
        // the period, and a table with a Reynolds-number axis (the general path).
        let even = AeroTable::parse(
            &table_text(36, |a| {
                [1.0 + 0.3 * a.cos(), (2.0 * a).sin(), 0.1 * a.sin()]
            }),
            Path::new("even.csv"),
        )
        .unwrap();
        let uneven = "alpha_deg,CD,CL,CM\n0,1,0,0\n20,1.2,-0.5,0.01\n35,0.9,0.3,0\n90,1.4,2,0.1\n\
                      180,1,0,0\n200,1.1,0.7,-0.02\n300,1.3,-1.2,0.03\n";
        let uneven = AeroTable::parse(uneven, Path::new("uneven.csv")).unwrap();
        let reynolds = "Re,alpha_deg,CD,CL,CM\n1e4,0,1,0,0\n1e4,90,1.2,0.5,0\n1e4,180,1.1,-0.5,0\n\
                        1e4,270,1,0.2,0\n1e5,0,0.8,0,0\n1e5,90,1.0,0.4,0.01\n1e5,180,0.9,-0.4,0\n\
                        1e5,270,0.8,0.1,0\n";
        let reynolds = AeroTable::parse(reynolds, Path::new("re.csv")).unwrap();
        for t in [&even, &uneven, &reynolds] {
            for k in 0..2000 {
                let a = -9.0 + 18.0 * k as f64 / 2000.0;
                let (re, phi) = (3e4, FRAC_PI_2);
                let full = t.eval(a, re, phi);
                let values = t.coefficients(a, re, phi);
                for (v, f) in values.iter().zip([full.cd, full.cl, full.cm]) {
                    assert!(
                        (v - f).abs() <= 1e-14 * (1.0 + f.abs()),
                        "{v} vs {f} at {a}"
                    );
                }
            }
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
        let mid = t.eval(0.3, 10f64.powf(4.5), FRAC_PI_2);
        assert!((mid.cd - 1.5).abs() < 1e-12);
        let expected_slope = 1.0 / (10f64.ln()) / 10f64.powf(4.5);
        assert!((mid.dcd_dre - expected_slope).abs() < 1e-12 * expected_slope.abs() + 1e-18);
        assert_eq!(t.eval(0.3, 1e3, FRAC_PI_2).cd, 1.0);
        assert_eq!(t.eval(0.3, 1e6, FRAC_PI_2).cd, 2.0);
        assert_eq!(t.eval(0.3, 1e6, FRAC_PI_2).dcd_dre, 0.0);
    }

    #[test]
    fn byte_order_mark_before_the_header_is_accepted() {
        let text = table_text(8, |_| [1.0, 0.2, 0.0]);
        let with_bom = format!("\u{feff}{text}");
        let a = AeroTable::parse(&text, Path::new("a.csv")).unwrap();
        let b = AeroTable::parse(&with_bom, Path::new("a.csv")).unwrap();
        assert_eq!(a.eval(0.3, 1e4, 1.0), b.eval(0.3, 1e4, 1.0));
        // Without a header after the mark, the message shows the mark escaped, not invisibly.
        let e = AeroTable::parse("\u{feff}\u{feff}alpha_deg,CD,CL,CM\n", Path::new("a.csv"))
            .unwrap_err();
        assert!(e.message.contains("\\u{feff}"), "{e}");
    }

    #[test]
    fn knots_that_collapse_in_radians_are_rejected_with_the_rule() {
        // 0° and 4.9e-324° differ in degrees but not in radians.
        let mut text = String::from("alpha_deg,CD,CL,CM\n0,1,0,0\n4.9e-324,1,0.1,0\n");
        for a in [90, 180, 270] {
            text.push_str(&format!("{a},1,0,0\n"));
        }
        let e = AeroTable::parse(&text, Path::new("k.csv")).unwrap_err();
        assert_eq!(e.line, Some(3), "{e}");
        assert!(e.message.contains("minimum knot spacing"), "{e}");
        assert!(e.to_string().starts_with("k.csv:3:"), "{e}");
        // 1e-13° apart.
        let text =
            "alpha_deg,CD,CL,CM\n0,1,0,0\n90,1,0,0\n90.0000000000001,1,0,0\n180,1,0,0\n270,1,0,0\n";
        let e = AeroTable::parse(text, Path::new("k.csv")).unwrap_err();
        assert_eq!(e.line, Some(4), "{e}");
        assert!(e.message.contains("minimum knot spacing"), "{e}");
        // Just above the minimum spacing is accepted and stays finite.
        let d = (2.0 * MIN_KNOT_SPACING).to_degrees();
        let text =
            format!("alpha_deg,CD,CL,CM\n0,1,0,0\n{d},1,5,0\n90,1,0,0\n180,1,0,0\n270,1,0,0\n");
        let t = AeroTable::parse(&text, Path::new("k.csv")).unwrap();
        let s = t.eval(0.5 * MIN_KNOT_SPACING, 1e4, FRAC_PI_2);
        assert!(s.cl.is_finite() && s.dcl_dalpha.is_finite());
    }

    #[test]
    fn huge_coefficients_and_angles_are_rejected_with_the_bound() {
        for (field, text) in [
            ("CD", "alpha_deg,CD,CL,CM\n0,1e300,0,0\n"),
            ("CL", "alpha_deg,CD,CL,CM\n0,1,-1.7e308,0\n"),
            ("CM", "alpha_deg,CD,CL,CM\n0,1,0,1001\n"),
            ("alpha_deg", "alpha_deg,CD,CL,CM\n1e300,1,0,0\n"),
        ] {
            let e = AeroTable::parse(text, Path::new("h.csv")).unwrap_err();
            assert_eq!(e.line, Some(2), "{e}");
            assert!(e.message.contains(&format!("|{field}| <=")), "{e}");
        }
        let text = table_text(8, |_| [MAX_COEFFICIENT, -MAX_COEFFICIENT, 0.0]);
        assert!(AeroTable::parse(&text, Path::new("h.csv")).is_ok());
    }

    #[test]
    fn interleaved_blocks_are_rejected_naming_the_first_line() {
        let mut text = String::from("Re,alpha_deg,CD,CL,CM\n");
        for (re, a0) in [(1e4, 0), (1e5, 0), (1e4, 200)] {
            for i in 0..4 {
                text.push_str(&format!("{re},{},1,0,0\n", a0 + 45 * i));
            }
        }
        let e = AeroTable::parse(&text, Path::new("i.csv")).unwrap_err();
        assert_eq!(e.line, Some(10), "{e}");
        assert!(e
            .message
            .contains("Re = 10000 must be contiguous (block started on line 2)"));
        let e = AeroTable::parse(
            "Re,alpha_deg,CD,CL,CM\n1e5,0,1,0,0\n1e5,90,1,0,0\n1e5,180,1,0,0\n1e5,270,1,0,0\n\
             100000.00000000001,0,1,0,0\n100000.00000000001,90,1,0,0\n\
             100000.00000000001,180,1,0,0\n100000.00000000001,270,1,0,0\n",
            Path::new("i.csv"),
        )
        .unwrap_err();
        assert_eq!(e.line, Some(6), "{e}");
        assert!(e.message.contains("closer than a factor"), "{e}");
    }

    /// Rows of a full-turn block at (ϕ, Re) with C_D = cd, C_L = cl·sin α.
    fn block(phi_deg: f64, re: f64, cd: f64, cl: f64) -> String {
        (0..8)
            .map(|i| {
                let a = 45.0 * i as f64;
                format!("{phi_deg},{re},{a},{cd},{},0\n", cl * a.to_radians().sin())
            })
            .collect()
    }

    #[test]
    fn phi_axis_interpolates_linearly_in_phi_each_block_in_re_and_clamps() {
        // ϕ = 30°: one Re block; ϕ = 90°: two Re blocks (interpolated in ln Re).
        let text = format!(
            "phi_deg,Re,alpha_deg,CD,CL,CM\n{}{}{}",
            block(90.0, 1e4, 1.0, 1.0),
            block(30.0, 5e4, 3.0, 2.0),
            block(90.0, 1e6, 2.0, 1.0),
        );
        let t = AeroTable::parse(&text, Path::new("phi.csv")).unwrap();
        assert!(t.has_phi_axis() && t.has_reynolds_axis());
        let at = |phi_deg: f64, re: f64| t.eval(0.0, re, f64::to_radians(phi_deg));
        // At ϕ = 90°, Re = 1e5: halfway in ln Re → 1.5; at ϕ = 30° no Re dependence → 3.
        assert!((at(90.0, 1e5).cd - 1.5).abs() < 1e-12);
        assert!((at(30.0, 1e5).cd - 3.0).abs() < 1e-12);
        // ϕ = 60°: halfway → 2.25, dC_D/dRe half of the 90° block's.
        let s = at(60.0, 1e5);
        assert!((s.cd - 2.25).abs() < 1e-12, "{}", s.cd);
        let d90 = 1.0 / 100f64.ln() / 1e5;
        assert!((s.dcd_dre - 0.5 * d90).abs() < 1e-12 * d90);
        // dC_L/dα at α = 0: the spline's slope of C_L = cl sin α, mixed by the same weight.
        let (s30, s90) = (at(30.0, 1e5).dcl_dalpha, at(90.0, 1e5).dcl_dalpha);
        assert!((s.dcl_dalpha - 0.5 * (s30 + s90)).abs() < 1e-12);
        // Clamped outside [30°, 90°].
        assert_eq!(at(10.0, 1e5), at(30.0, 1e5));
        assert_eq!(at(150.0, 1e5), at(90.0, 1e5));
        // A table without ϕ axis ignores ϕ.
        let plain =
            AeroTable::parse(&table_text(8, |_| [1.0, 0.0, 0.0]), Path::new("p.csv")).unwrap();
        assert!(!plain.has_phi_axis());
        assert_eq!(plain.eval(0.3, 1e5, 0.1), plain.eval(0.3, 1e5, FRAC_PI_2));
    }

    #[test]
    fn phi_out_of_range_and_interleaved_phi_blocks_are_rejected() {
        let e = AeroTable::parse(
            "phi_deg,alpha_deg,CD,CL,CM\n181,0,1,0,0\n",
            Path::new("phi.csv"),
        )
        .unwrap_err();
        assert!(
            e.message.contains("phi_deg = 181 must lie in [0, 180]"),
            "{e}"
        );
        let text = format!(
            "phi_deg,Re,alpha_deg,CD,CL,CM\n{}{}{}",
            block(90.0, 1e4, 1.0, 1.0),
            block(30.0, 1e4, 3.0, 2.0),
            block(90.0, 1e4, 2.0, 1.0),
        );
        let e = AeroTable::parse(&text, Path::new("phi.csv")).unwrap_err();
        assert_eq!(e.line, Some(18), "{e}");
        assert!(
            e.message
                .contains("phi_deg = 90, Re = 10000 must be contiguous"),
            "{e}"
        );
    }
}

/// Property-based tests of the parser: valid tables interpolate their knots; mutated ones never
/// panic and either parse to a table with finite evaluations or fail naming the file.
#[cfg(test)]
mod properties {
    use super::*;
    use proptest::prelude::*;

    /// A valid table: `blocks` of (ϕ, Re) with `n` knots at random increasing angles.
    fn valid_table() -> impl Strategy<Value = (String, Vec<(f64, f64, f64, f64)>)> {
        let knots = prop::collection::vec((0.2f64..1.0, -3.0f64..3.0, -3.0f64..3.0), 4..24);
        (
            -180.0f64..180.0,
            prop::collection::vec(knots, 1..4),
            any::<bool>(),
        )
            .prop_map(|(start, blocks, with_phi)| {
                let mut text = String::from("\u{feff}# generated\nphi_deg,Re,alpha_deg,CD,CL,CM\n");
                let mut knots_out = Vec::new();
                for (b, rows) in blocks.iter().enumerate() {
                    let (phi, re) = if with_phi {
                        (30.0 * (b + 1) as f64, 1e5)
                    } else {
                        (90.0, 1e4 * 10f64.powi(b as i32))
                    };
                    let total: f64 = rows.iter().map(|r| r.0).sum();
                    let mut a = start;
                    for (w, cd, cl) in rows {
                        text.push_str(&format!("{phi},{re},{a},{cd},{cl},0.01\n"));
                        knots_out.push((phi, re, a, *cd));
                        a += 360.0 * w / total;
                    }
                }
                (text, knots_out)
            })
    }

    proptest! {
        #![proptest_config(ProptestConfig { cases: 200, ..ProptestConfig::default() })]

        #[test]
        fn valid_tables_parse_and_interpolate_their_knots((text, knots) in valid_table()) {
            match AeroTable::parse(&text, Path::new("gen.csv")) {
                Ok(t) => {
                    for (phi, re, a, cd) in knots {
                        let s = t.eval(a.to_radians(), re, phi.to_radians());
                        prop_assert!((s.cd - cd).abs() < 1e-9, "C_D({a}) = {} != {cd}", s.cd);
                        prop_assert!((s.cm - 0.01).abs() < 1e-9);
                    }
                }
                // The random spacing may leave a wrap gap over 1.5 × the largest spacing.
                Err(e) => prop_assert!(e.message.contains("cover a full turn"), "{}", e),
            }
        }

        #[test]
        fn mutated_tables_never_panic_and_evaluate_finitely_or_name_the_file(
            (text, _) in valid_table(),
            mutations in prop::collection::vec((0usize..7, any::<prop::sample::Index>(), any::<u8>()), 1..4),
            probes in prop::collection::vec((-10.0f64..10.0, 0.0f64..1e7, -1.0f64..4.0), 8),
        ) {
            let mut bytes = text.into_bytes();
            for (kind, at, byte) in mutations {
                let i = at.index(bytes.len().max(1)).min(bytes.len().saturating_sub(1));
                let insert = |bytes: &mut Vec<u8>, s: &str| {
                    bytes.splice(i..i, s.bytes());
                };
                match kind {
                    0 => bytes[i] ^= byte,
                    1 => bytes.truncate(i),
                    2 => insert(&mut bytes, "1e308"),
                    3 => insert(&mut bytes, "NaN"),
                    4 => insert(&mut bytes, "4.9e-324"),
                    5 => {
                        // Duplicate the line containing i (a duplicate knot).
                        let s = bytes[..i].iter().rposition(|&b| b == b'\n').map_or(0, |p| p + 1);
                        let e = bytes[i..].iter().position(|&b| b == b'\n').map_or(bytes.len(), |p| i + p + 1);
                        let line = bytes[s..e].to_vec();
                        bytes.splice(s..s, line);
                    }
                    _ => insert(&mut bytes, "-0.0000000000001"),
                }
            }
            let text = String::from_utf8_lossy(&bytes);
            match AeroTable::parse(&text, Path::new("mutated.csv")) {
                Ok(t) => {
                    for (a, re, phi) in &probes {
                        let s = t.eval(*a, *re, *phi);
                        let all = [s.cd, s.cl, s.cm, s.dcd_dalpha, s.dcl_dalpha, s.dcm_dalpha,
                                   s.dcd_dre, s.dcl_dre, s.dcm_dre];
                        prop_assert!(all.iter().all(|v| v.is_finite()), "{s:?} at {a}, {re}, {phi}");
                    }
                }
                Err(e) => prop_assert!(e.to_string().starts_with("mutated.csv"), "{}", e),
            }
        }
    }

    /// Issue 13, defect 7, on the CLI path too: special files are refused before they are read
    /// (a FIFO would block, /dev/zero would fill the memory).
    #[test]
    fn special_files_are_refused_naming_them() {
        for special in ["/dev/zero", "/tmp"] {
            let e = AeroTable::from_file(std::path::Path::new(special))
                .unwrap_err()
                .to_string();
            assert!(
                e.contains("is not a regular file") && e.contains(special),
                "{e}"
            );
            assert!(e.contains("coefficient table"), "{e}");
        }
    }
}
