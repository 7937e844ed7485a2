//! The engineering results of a recorded line-section run (columns `component.variable`, from
//! libcosim, fmpy.ssp or the monolithic LineSection FMU): per span the galloping ellipse at
//! mid-span and the dynamic tension range, per support the insulator swing and the longitudinal
//! and transverse load ranges, over the last part of the run.

use std::fmt::Write as _;
use std::path::Path;

use icedsection_analysis::plotting::{draw_legend, plot_error as err, write_figure, Figure, FONT};
use plotters::coord::Shift;
use plotters::prelude::*;

use super::case::Case;
use super::ssp::station_output;

/// A recorded run: the time column and every other column by its header name.
#[derive(Debug, Clone)]
pub struct Run {
    pub names: Vec<String>,
    /// columns[i] is the column named names[i].
    pub columns: Vec<Vec<f64>>,
}

impl Run {
    /// Reads a CSV with one header line of names (one of them `time`) and numeric rows.
    pub fn read(path: &Path) -> Result<Run, String> {
        let text = std::fs::read_to_string(path)
            .map_err(|e| format!("cannot read {}: {e}", path.display()))?;
        Run::parse(&text).map_err(|e| format!("{}: {e}", path.display()))
    }

    pub fn parse(text: &str) -> Result<Run, String> {
        let mut lines = text.lines().filter(|l| !l.trim().is_empty());
        let header = lines.next().ok_or("empty file")?;
        let names: Vec<String> = header
            .split(',')
            .map(|s| s.trim().trim_matches('"').to_string())
            .collect();
        if !names.iter().any(|n| n == "time") {
            return Err("no `time` column".into());
        }
        let mut columns = vec![Vec::new(); names.len()];
        for (i, line) in lines.enumerate() {
            let values: Vec<&str> = line.split(',').collect();
            if values.len() != names.len() {
                return Err(format!(
                    "row {}: {} values, the header has {}",
                    i + 2,
                    values.len(),
                    names.len()
                ));
            }
            for (c, v) in columns.iter_mut().zip(values) {
                c.push(
                    v.trim()
                        .parse()
                        .map_err(|_| format!("row {}: '{v}' is not a number", i + 2))?,
                );
            }
        }
        if columns[0].len() < 2 {
            return Err("fewer than two rows".into());
        }
        Ok(Run { names, columns })
    }

    pub fn column(&self, name: &str) -> Option<&[f64]> {
        let i = self.names.iter().position(|n| n == name)?;
        Some(&self.columns[i])
    }

    fn need(&self, name: &str) -> Result<&[f64], String> {
        self.column(name)
            .ok_or_else(|| format!("the run has no column '{name}'"))
    }

    /// The rows from which on the run's last fraction `last` lies.
    fn window_start(&self, last: f64) -> usize {
        let t = self.column("time").expect("checked in parse");
        let t_from = t[t.len() - 1] - last * (t[t.len() - 1] - t[0]);
        t.iter().position(|&x| x >= t_from).unwrap_or(0)
    }
}

/// Smallest and largest value.
pub fn range(x: &[f64]) -> (f64, f64) {
    x.iter()
        .fold((f64::INFINITY, f64::NEG_INFINITY), |(lo, hi), &v| {
            (lo.min(v), hi.max(v))
        })
}

/// The ellipse a mid-span point traces: horizontal h (out of plane) and vertical v (in plane).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Ellipse {
    /// Peak-to-peak of h and of v [m].
    pub horizontal_pp: f64,
    pub vertical_pp: f64,
    /// Semi-axes of the ellipse with the same covariance, major first: √(2 λ) for the
    /// covariance's eigenvalues λ (a point going round an ellipse of semi-axis a uniformly in
    /// phase has variance a²/2 along it) [m].
    pub major: f64,
    pub minor: f64,
    /// Angle of the major axis from the horizontal, towards up, in (−90°, 90°] [rad].
    pub tilt: f64,
    /// Centre (mean of h and v) [m].
    pub centre: [f64; 2],
}

/// The galloping ellipse of the samples (h, v): peak-to-peak values, and the principal axes of
/// their covariance (the tilt of the major axis: ½ atan2(2 c_hv, c_hh − c_vv)).
pub fn ellipse(h: &[f64], v: &[f64]) -> Ellipse {
    let n = h.len() as f64;
    let mean = |x: &[f64]| x.iter().sum::<f64>() / n;
    let (mh, mv) = (mean(h), mean(v));
    let (mut chh, mut cvv, mut chv) = (0.0, 0.0, 0.0);
    for (a, b) in h.iter().zip(v) {
        let (a, b) = (a - mh, b - mv);
        chh += a * a / n;
        cvv += b * b / n;
        chv += a * b / n;
    }
    let tilt = 0.5 * (2.0 * chv).atan2(chh - cvv);
    let half_sum = 0.5 * (chh + cvv);
    let radius = (0.25 * (chh - cvv).powi(2) + chv * chv).sqrt();
    let (hr, vr) = (range(h), range(v));
    Ellipse {
        horizontal_pp: hr.1 - hr.0,
        vertical_pp: vr.1 - vr.0,
        major: (2.0 * (half_sum + radius)).sqrt(),
        minor: (2.0 * (half_sum - radius).max(0.0)).sqrt(),
        tilt,
        centre: [mh, mv],
    }
}

/// One span's results.
#[derive(Debug, Clone)]
pub struct SpanResult {
    pub name: String,
    pub ellipse: Ellipse,
    /// T_total's smallest and largest value [N].
    pub tension: (f64, f64),
}

impl SpanResult {
    /// p-p horizontal and vertical [m], semi-axes [m], tilt [deg], T min, max, range [N].
    pub fn row(&self) -> [f64; 8] {
        let (e, t) = (&self.ellipse, self.tension);
        [
            e.horizontal_pp,
            e.vertical_pp,
            e.major,
            e.minor,
            e.tilt.to_degrees(),
            t.0,
            t.1,
            t.1 - t.0,
        ]
    }
}

/// (min, max) of φ_x, of φ_y, and the largest swing from vertical [rad].
pub type Swing = ((f64, f64), (f64, f64), f64);

/// One support's results: the swing (suspension points) and the loads along X and Y.
#[derive(Debug, Clone)]
pub struct SupportResult {
    pub name: String,
    /// (min, max) of φ_x and φ_y and the largest swing from vertical, acos(cos φ_x cos φ_y)
    /// [rad]; None for a dead end.
    pub swing: Option<Swing>,
    /// (min, max) of the longitudinal (X) and transverse (Y) load on the support [N].
    pub longitudinal: (f64, f64),
    pub transverse: (f64, f64),
    /// The column names of the loads.
    pub load_columns: [String; 2],
}

/// The column of a span's mid-span station output of `kind` in the run: the new name, else the
/// FMUs' old one.
fn station_column<'a>(run: &'a Run, span: &str, kind: &str) -> Result<&'a [f64], String> {
    let model = icedsection_models::registry::find("span")?;
    let name = format!("{span}.{}", station_output(&model, kind, 2));
    let new = format!("{span}.{kind}_2");
    run.column(&new).map_or_else(|| run.need(&name), Ok)
}

/// The load columns of support k: a suspension point's own crossarm force, a dead end's the
/// end force of its span.
fn load_columns(case: &Case, k: usize) -> [String; 2] {
    let n = case.n_spans();
    if k == 0 {
        ["span1.F_A_X".into(), "span1.F_A_Y".into()]
    } else if k == n {
        [format!("span{n}.F_B_X"), format!("span{n}.F_B_Y")]
    } else {
        [format!("support{k}.F_x"), format!("support{k}.F_y")]
    }
}

/// The per-span and per-support results over the run's last fraction `last`.
pub fn analyse(
    case: &Case,
    run: &Run,
    last: f64,
) -> Result<(Vec<SpanResult>, Vec<SupportResult>), String> {
    if !(last > 0.0 && last <= 1.0) {
        return Err(format!("--last = {last} is invalid: must be in (0, 1]"));
    }
    let i0 = run.window_start(last);
    let mut spans = Vec::new();
    for span in &case.spans {
        let h = &station_column(run, &span.name, "out_of_plane")?[i0..];
        let v = &station_column(run, &span.name, "in_plane")?[i0..];
        let t = &run.need(&format!("{}.T_total", span.name))?[i0..];
        spans.push(SpanResult {
            name: span.name.clone(),
            ellipse: ellipse(h, v),
            tension: range(t),
        });
    }
    let mut supports = Vec::new();
    for (k, support) in case.supports.iter().enumerate() {
        let swing = if support.model == "suspension" {
            let px = &run.need(&format!("{}.phi_x", support.name))?[i0..];
            let py = &run.need(&format!("{}.phi_y", support.name))?[i0..];
            let total = px
                .iter()
                .zip(py)
                .map(|(a, b)| (a.cos() * b.cos()).clamp(-1.0, 1.0).acos())
                .fold(0.0, f64::max);
            Some((range(px), range(py), total))
        } else {
            None
        };
        let columns = load_columns(case, k);
        let fx = &run.need(&columns[0])?[i0..];
        let fy = &run.need(&columns[1])?[i0..];
        supports.push(SupportResult {
            name: support.name.clone(),
            swing,
            longitudinal: range(fx),
            transverse: range(fy),
            load_columns: columns,
        });
    }
    Ok((spans, supports))
}

/// The text summary.
pub fn summary(spans: &[SpanResult], supports: &[SupportResult], last: f64) -> String {
    let mut s = format!(
        "Line section: {} spans, results over the last {:.0} % of the run\n\
         span     h p-p [m]  v p-p [m]  major [m]  minor [m]  tilt [deg]  T min [kN]  T max [kN]  dT [kN]\n",
        spans.len(),
        100.0 * last
    );
    for r in spans {
        let v = r.row();
        let _ = writeln!(
            s,
            "{:8} {:9.4}  {:9.4}  {:9.4}  {:9.4}  {:10.2}  {:10.3}  {:10.3}  {:7.3}",
            r.name,
            v[0],
            v[1],
            v[2],
            v[3],
            v[4],
            v[5] / 1e3,
            v[6] / 1e3,
            v[7] / 1e3
        );
    }
    s.push_str(
        "support   phi_x [deg]       phi_y [deg]       max|phi| [deg]  F_X [kN] (min..max)   F_Y [kN] (min..max)\n",
    );
    for r in supports {
        let swing = match r.swing {
            Some((x, y, m)) => format!(
                "{:7.3}..{:<7.3}  {:7.3}..{:<7.3}  {:14.3}",
                x.0.to_degrees(),
                x.1.to_degrees(),
                y.0.to_degrees(),
                y.1.to_degrees(),
                m.to_degrees()
            ),
            None => format!("{:50}", "(dead end)"),
        };
        let _ = writeln!(
            s,
            "{:9} {swing}  {:8.3}..{:<8.3}   {:8.3}..{:<8.3}",
            r.name,
            r.longitudinal.0 / 1e3,
            r.longitudinal.1 / 1e3,
            r.transverse.0 / 1e3,
            r.transverse.1 / 1e3
        );
    }
    s
}

fn write_csvs(dir: &Path, spans: &[SpanResult], supports: &[SupportResult]) -> Result<(), String> {
    let mut a = String::from(
        "span,horizontal_pp_m,vertical_pp_m,major_semi_axis_m,minor_semi_axis_m,tilt_deg,\
         T_min_N,T_max_N,T_range_N\n",
    );
    for r in spans {
        let row: Vec<String> = r.row().iter().map(f64::to_string).collect();
        let _ = writeln!(a, "{},{}", r.name, row.join(","));
    }
    let mut b = String::from(
        "support,phi_x_min_deg,phi_x_max_deg,phi_y_min_deg,phi_y_max_deg,phi_max_deg,\
         F_X_min_N,F_X_max_N,F_X_range_N,F_Y_min_N,F_Y_max_N,F_Y_range_N\n",
    );
    for r in supports {
        let swing = match r.swing {
            Some((x, y, m)) => [x.0, x.1, y.0, y.1, m]
                .map(|v| v.to_degrees().to_string())
                .join(","),
            None => ",,,,".into(),
        };
        let (l, t) = (r.longitudinal, r.transverse);
        let _ = writeln!(
            b,
            "{},{swing},{},{},{},{},{},{}",
            r.name,
            l.0,
            l.1,
            l.1 - l.0,
            t.0,
            t.1,
            t.1 - t.0
        );
    }
    for (file, text) in [("spans.csv", a), ("supports.csv", b)] {
        let path = dir.join(file);
        std::fs::write(&path, text).map_err(|e| format!("cannot write {}: {e}", path.display()))?;
    }
    Ok(())
}

/// Analyses `results`, writes spans.csv, supports.csv, summary.txt and (with `plot`) the
/// layout and load figures into `dir`; returns the summary.
pub fn run(
    case: &Case,
    results: &Path,
    dir: &Path,
    last: f64,
    plot: bool,
) -> Result<String, String> {
    let recorded = Run::read(results)?;
    let (spans, supports) = analyse(case, &recorded, last)?;
    std::fs::create_dir_all(dir).map_err(|e| format!("cannot create {}: {e}", dir.display()))?;
    write_csvs(dir, &spans, &supports)?;
    let text = summary(&spans, &supports, last);
    let path = dir.join("summary.txt");
    std::fs::write(&path, &text).map_err(|e| format!("cannot write {}: {e}", path.display()))?;
    if plot {
        let fig = ReportFigure {
            case,
            run: &recorded,
            spans: &spans,
            supports: &supports,
            i0: recorded.window_start(last),
        };
        write_figure(
            &fig,
            (1200, 900),
            &dir.join("line_section.png"),
            &dir.join("line_section.svg"),
        )?;
    }
    Ok(text)
}

/// The span layout with each span's ellipse drawn at its mid-span, exaggerated to be seen, over
/// the load time histories of every support.
struct ReportFigure<'a> {
    case: &'a Case,
    run: &'a Run,
    spans: &'a [SpanResult],
    supports: &'a [SupportResult],
    i0: usize,
}

impl Figure for ReportFigure<'_> {
    fn draw<DB: DrawingBackend>(&self, root: &DrawingArea<DB, Shift>) -> Result<(), String>
    where
        DB::ErrorType: 'static,
    {
        root.fill(&WHITE).map_err(err)?;
        let (top, bottom) = root.split_vertically(450);
        // Layout: the chords (x along the line, z up) and the ellipses, scaled by one factor.
        let mut points = vec![[0.0, self.case.spans[0].params_real("z_A")]];
        for s in &self.case.spans {
            let (l, a) = (s.params_real("L"), s.params_real("chord_angle"));
            let p = points[points.len() - 1];
            points.push([p[0] + l * a.cos(), p[1] + l * a.sin()]);
        }
        let x_max = points[points.len() - 1][0];
        let (z_lo, z_hi) = range(&points.iter().map(|p| p[1]).collect::<Vec<_>>());
        let largest = self
            .spans
            .iter()
            .map(|r| r.ellipse.major)
            .fold(0.0, f64::max);
        // The largest ellipse a tenth of the line's length across.
        let scale = if largest > 0.0 {
            0.05 * x_max / largest
        } else {
            1.0
        };
        let pad = 0.08 * x_max;
        let mut chart = ChartBuilder::on(&top)
            .caption(
                format!("Span layout and mid-span galloping ellipses (x{scale:.0})"),
                (FONT, 20),
            )
            .margin(10)
            .x_label_area_size(35)
            .y_label_area_size(55)
            .build_cartesian_2d(
                -pad..x_max + pad,
                (z_lo - 2.0 * pad).min(0.0)..z_hi + 2.0 * pad,
            )
            .map_err(err)?;
        chart
            .configure_mesh()
            .x_desc("along the line [m]")
            .y_desc("height [m]")
            .label_style((FONT, 14))
            .draw()
            .map_err(err)?;
        chart
            .draw_series(LineSeries::new(points.iter().map(|p| (p[0], p[1])), &BLACK))
            .map_err(err)?
            .label("chords")
            .legend(|(x, y)| PathElement::new([(x, y), (x + 20, y)], BLACK));
        chart
            .draw_series(
                points
                    .iter()
                    .map(|p| Circle::new((p[0], p[1]), 4, BLACK.filled())),
            )
            .map_err(err)?;
        for (j, r) in self.spans.iter().enumerate() {
            let h = station_column(self.run, &r.name, "out_of_plane")?;
            let v = station_column(self.run, &r.name, "in_plane")?;
            let mid = [
                0.5 * (points[j][0] + points[j + 1][0]),
                0.5 * (points[j][1] + points[j + 1][1]),
            ];
            let c = r.ellipse.centre;
            let path: Vec<(f64, f64)> = h[self.i0..]
                .iter()
                .zip(&v[self.i0..])
                .map(|(a, b)| (mid[0] + scale * (a - c[0]), mid[1] + scale * (b - c[1])))
                .collect();
            chart
                .draw_series(LineSeries::new(path, Palette99::pick(j).stroke_width(2)))
                .map_err(err)?
                .label(format!(
                    "{}: {:.2} m x {:.2} m, tilt {:.0} deg",
                    r.name,
                    r.ellipse.horizontal_pp,
                    r.ellipse.vertical_pp,
                    r.ellipse.tilt.to_degrees()
                ))
                .legend(move |(x, y)| {
                    PathElement::new([(x, y), (x + 20, y)], Palette99::pick(j).stroke_width(2))
                });
        }
        draw_legend(&mut chart, SeriesLabelPosition::UpperRight)?;

        // Load histories: longitudinal (solid) and transverse (dashed-looking thin) per support.
        let t = self.run.need("time")?;
        let mut all = Vec::new();
        for r in self.supports {
            for c in &r.load_columns {
                all.extend_from_slice(self.run.need(c)?);
            }
        }
        let (lo, hi) = range(&all);
        let margin = 0.05 * (hi - lo).max(1.0);
        let mut chart = ChartBuilder::on(&bottom)
            .caption("Loads on the supports", (FONT, 20))
            .margin(10)
            .x_label_area_size(35)
            .y_label_area_size(55)
            .build_cartesian_2d(
                t[0]..t[t.len() - 1],
                (lo - margin) / 1e3..(hi + margin) / 1e3,
            )
            .map_err(err)?;
        chart
            .configure_mesh()
            .x_desc("t [s]")
            .y_desc("force [kN]")
            .label_style((FONT, 14))
            .draw()
            .map_err(err)?;
        for (k, r) in self.supports.iter().enumerate() {
            for (d, c) in r.load_columns.iter().enumerate() {
                let f = self.run.need(c)?;
                let style = Palette99::pick(k).stroke_width(if d == 0 { 2 } else { 1 });
                chart
                    .draw_series(LineSeries::new(
                        t.iter().zip(f).map(|(a, b)| (*a, b / 1e3)),
                        style,
                    ))
                    .map_err(err)?
                    .label(format!(
                        "{} {}",
                        r.name,
                        if d == 0 { "longitudinal" } else { "transverse" }
                    ))
                    .legend(move |(x, y)| PathElement::new([(x, y), (x + 20, y)], style));
            }
        }
        draw_legend(&mut chart, SeriesLabelPosition::UpperRight)?;
        Ok(())
    }
}
