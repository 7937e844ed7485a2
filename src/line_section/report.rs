//! The engineering results of a recorded line-section run (columns `component.variable`, from
//! libcosim, fmpy.ssp or the monolithic LineSection FMU): per span the galloping ellipse at
//! mid-span and the dynamic tension range, per support the insulator swing and the longitudinal
//! and transverse load ranges, over the last part of the run.

use std::fmt::Write as _;
use std::path::Path;

use icedsection_analysis::plotting::{
    draw_legend, plot_error as err, write_figure, Figure, FONT, TAB10,
};
use plotters::coord::Shift;
use plotters::prelude::*;
use plotters::style::text_anchor::{HPos, Pos, VPos};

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

impl Ellipse {
    /// `n` points (h, v) of the ellipse about its centre, uniform in phase: the curve the
    /// report draws for the orbit (the ellipse of the orbit's covariance).
    pub fn outline(&self, n: usize) -> Vec<[f64; 2]> {
        let (c, s) = (self.tilt.cos(), self.tilt.sin());
        (0..n)
            .map(|i| {
                let t = std::f64::consts::TAU * i as f64 / n as f64;
                let (p, q) = (self.major * t.cos(), self.minor * t.sin());
                [p * c - q * s, p * s + q * c]
            })
            .collect()
    }
}

/// The largest of 1, 2, 5 × 10^k not above `x` (> 0): the drawing's exaggeration and the length
/// of its scale bar.
pub fn nice_floor(x: f64) -> f64 {
    let p = 10f64.powf(x.log10().floor());
    let m = x / p;
    // Guard the rounding of x / p for x a power of ten times 1, 2 or 5.
    p * [5.0, 2.0, 1.0]
        .into_iter()
        .find(|&k| m >= k * (1.0 - 1e-12))
        .unwrap_or(1.0)
}

/// Mid-span sag of a span at rest, normal to the chord [m]: its `sag`, else q L² / (8 T) with
/// q = m g cos(chord angle), the parabola of CableSpan's static shape ([Irvine1981]).
fn sag(span: &super::case::Component) -> f64 {
    let given = span.params_real("sag");
    if given > 0.0 {
        return given;
    }
    let (l, a) = (span.params_real("L"), span.params_real("chord_angle"));
    let q = span.params_real("m") * span.params_real("g") * a.cos();
    q * l * l / (8.0 * span.params_real("T"))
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
            last,
        };
        write_figure(
            &fig,
            (1400, 1250),
            &dir.join("line_section.png"),
            &dir.join("line_section.svg"),
        )?;
    }
    Ok(text)
}

/// One colour per span or support: tab10's first seven.
const COLOURS: [RGBColor; 7] = {
    let t = TAB10;
    [t[0], t[1], t[2], t[3], t[4], t[5], t[6]]
};

fn colour(i: usize) -> RGBColor {
    COLOURS[i % COLOURS.len()]
}

/// The report's figure: the span layout (towers, the conductor at rest) with each span's
/// mid-span orbit and its ellipse drawn at mid-span, exaggerated by one stated factor with the
/// same scale across and up; under it the insulator swings, the span tensions and the support
/// loads against time, the reported window shaded.
struct ReportFigure<'a> {
    case: &'a Case,
    run: &'a Run,
    spans: &'a [SpanResult],
    supports: &'a [SupportResult],
    i0: usize,
    last: f64,
}

/// Seconds of the run's end the swing and load panels show: a dozen galloping cycles.
const SHOWN: f64 = 40.0;

/// One time-history panel: `series` (label, colour, thick, values), in `unit` per SI unit, from
/// row `from` on.
struct Panel<'a> {
    title: String,
    from: usize,
    /// Draw each series as its envelope, the smallest and largest value of every block of this
    /// many seconds, instead of every sample (a whole run of cycles stays readable).
    envelope: Option<f64>,
    y_desc: &'a str,
    unit: f64,
    series: Vec<(String, RGBColor, bool, &'a [f64])>,
}

impl ReportFigure<'_> {
    fn layout<DB: DrawingBackend>(&self, area: &DrawingArea<DB, Shift>) -> Result<(), String>
    where
        DB::ErrorType: 'static,
    {
        // The attachment points (x along the line, z up), the spans' rest mid-points.
        let mut points = vec![[0.0, self.case.spans[0].params_real("z_A")]];
        for s in &self.case.spans {
            let (l, a) = (s.params_real("L"), s.params_real("chord_angle"));
            let p = points[points.len() - 1];
            points.push([p[0] + l * a.cos(), p[1] + l * a.sin()]);
        }
        let x_max = points[points.len() - 1][0];
        let z_hi = points.iter().map(|p| p[1]).fold(0.0, f64::max);
        let z_top = 2.0 * z_hi;
        let pad = 0.07 * x_max;
        let mids: Vec<[f64; 2]> = (0..self.spans.len())
            .map(|j| {
                let (a, b) = (points[j], points[j + 1]);
                let (d, angle) = (
                    sag(&self.case.spans[j]),
                    self.case.spans[j].params_real("chord_angle"),
                );
                [
                    0.5 * (a[0] + b[0]) + d * angle.sin(),
                    0.5 * (a[1] + b[1]) - d * angle.cos(),
                ]
            })
            .collect();
        // The exaggeration: the largest orbit at most 80 % of the height shown, and none reaching
        // the ground.
        let largest = self
            .spans
            .iter()
            .map(|r| r.ellipse.vertical_pp.max(r.ellipse.horizontal_pp))
            .fold(0.0, f64::max);
        let lowest = mids.iter().map(|m| m[1]).fold(f64::INFINITY, f64::min);
        let scale = if largest > 0.0 {
            nice_floor((0.8 * z_top / largest).min(1.9 * lowest / largest))
        } else {
            1.0
        };
        let mut chart = ChartBuilder::on(area)
            .caption(
                format!(
                    "Line section and mid-span galloping orbits over the last {:.0} % of the run, drawn x{} (same scale across and up)",
                    100.0 * self.last,
                    scale
                ),
                (FONT, 20),
            )
            .margin(10)
            .x_label_area_size(35)
            .y_label_area_size(55)
            .build_cartesian_2d(-pad..x_max + pad, 0.0..z_top)
            .map_err(err)?;
        chart
            .configure_mesh()
            .x_desc("along the line [m]")
            .y_desc("height above ground [m]")
            .label_style((FONT, 14))
            .draw()
            .map_err(err)?;
        // Metres of horizontal motion in the x axis' units, for the same pixels per metre as up.
        let (w_px, h_px) = chart.plotting_area().dim_in_pixel();
        let across = (f64::from(h_px) / z_top) * ((x_max + 2.0 * pad) / f64::from(w_px));
        let grey = RGBColor(120, 120, 120);
        // Towers: a suspension tower's crossarm is its string's length above the clamp.
        for (k, s) in self.supports.iter().enumerate() {
            let p = points[k];
            let top = p[1]
                + if s.swing.is_some() {
                    self.case.supports[k].params_real("l")
                } else {
                    0.0
                };
            chart
                .draw_series(std::iter::once(PathElement::new(
                    [(p[0], 0.0), (p[0], top)],
                    grey.stroke_width(3),
                )))
                .map_err(err)?;
            let label = match s.swing {
                Some((_, _, m)) => format!("{}: swing {:.1} deg", s.name, m.to_degrees()),
                None => format!("{} (dead end)", s.name),
            };
            chart
                .draw_series(std::iter::once(Text::new(
                    label,
                    (p[0], top + 0.02 * z_top),
                    TextStyle::from((FONT, 14).into_font())
                        .pos(Pos::new(HPos::Center, VPos::Bottom)),
                )))
                .map_err(err)?;
        }
        // The conductor at rest: the parabola of each span's sag normal to its chord.
        let n = 40;
        let mut rest = Vec::new();
        for (j, s) in self.case.spans.iter().enumerate() {
            let (a, b) = (points[j], points[j + 1]);
            let (d, angle) = (sag(s), s.params_real("chord_angle"));
            rest.extend((0..=n).map(|i| {
                let xi = i as f64 / n as f64;
                let down = 4.0 * d * xi * (1.0 - xi);
                (
                    a[0] + xi * (b[0] - a[0]) + down * angle.sin(),
                    a[1] + xi * (b[1] - a[1]) - down * angle.cos(),
                )
            }));
        }
        chart
            .draw_series(LineSeries::new(rest, &BLACK))
            .map_err(err)?
            .label("conductor at rest")
            .legend(|(x, y)| PathElement::new([(x, y), (x + 20, y)], BLACK));
        for (j, r) in self.spans.iter().enumerate() {
            let h = station_column(self.run, &r.name, "out_of_plane")?;
            let v = station_column(self.run, &r.name, "in_plane")?;
            let (m, c) = (mids[j], r.ellipse.centre);
            let at = |dh: f64, dv: f64| (m[0] + scale * across * dh, m[1] + scale * dv);
            let col = colour(j);
            chart
                .draw_series(LineSeries::new(
                    h[self.i0..]
                        .iter()
                        .zip(&v[self.i0..])
                        .map(|(a, b)| at(a - c[0], b - c[1])),
                    col.mix(0.25),
                ))
                .map_err(err)?;
            let mut ring: Vec<(f64, f64)> = r
                .ellipse
                .outline(72)
                .iter()
                .map(|p| at(p[0], p[1]))
                .collect();
            ring.push(ring[0]);
            chart
                .draw_series(LineSeries::new(ring, col.stroke_width(3)))
                .map_err(err)?
                .label(format!(
                    "{}: {:.2} m horizontal x {:.2} m vertical p-p, tilt {:.0} deg, dT {:.1} kN",
                    r.name,
                    r.ellipse.horizontal_pp,
                    r.ellipse.vertical_pp,
                    r.ellipse.tilt.to_degrees(),
                    (r.tension.1 - r.tension.0) / 1e3
                ))
                .legend(move |(x, y)| PathElement::new([(x, y), (x + 20, y)], col.stroke_width(3)));
        }
        // Scale bar: a length of motion, drawn exaggerated like the orbits.
        if largest > 0.0 {
            let bar = nice_floor(0.5 * largest);
            let x = -0.5 * pad;
            let z0 = 0.55 * z_top;
            chart
                .draw_series(std::iter::once(PathElement::new(
                    [(x, z0), (x, z0 + scale * bar)],
                    BLACK.stroke_width(3),
                )))
                .map_err(err)?;
            chart
                .draw_series(std::iter::once(Text::new(
                    format!("{bar} m of motion"),
                    (x + 0.15 * pad, z0 + 0.5 * scale * bar),
                    (FONT, 14),
                )))
                .map_err(err)?;
        }
        draw_legend(&mut chart, SeriesLabelPosition::UpperMiddle)
    }

    fn panel<DB: DrawingBackend>(
        &self,
        area: &DrawingArea<DB, Shift>,
        p: &Panel,
    ) -> Result<(), String>
    where
        DB::ErrorType: 'static,
    {
        if p.series.is_empty() {
            // E.g. no suspension point: no swing to draw.
            area.titled(&format!("{}: none", p.title), (FONT, 18))
                .map_err(err)?;
            return Ok(());
        }
        let t = &self.run.need("time")?[p.from..];
        let mut all = Vec::new();
        for s in &p.series {
            all.extend(s.3[p.from..].iter().map(|v| v * p.unit));
        }
        let (lo, hi) = range(&all);
        let margin = 0.08 * (hi - lo).max(1e-9);
        let y = lo - margin..hi + 3.0 * margin;
        let mut chart = ChartBuilder::on(area)
            .caption(&p.title, (FONT, 18))
            .margin(8)
            .x_label_area_size(30)
            .y_label_area_size(55)
            .build_cartesian_2d(t[0]..t[t.len() - 1], y.clone())
            .map_err(err)?;
        chart
            .configure_mesh()
            .x_desc("t [s]")
            .y_desc(p.y_desc)
            .label_style((FONT, 13))
            .draw()
            .map_err(err)?;
        if self.i0 > p.from {
            chart
                .draw_series(std::iter::once(Rectangle::new(
                    [(t[self.i0 - p.from], y.start), (t[t.len() - 1], y.end)],
                    RGBColor(120, 120, 120).mix(0.12).filled(),
                )))
                .map_err(err)?;
        }
        for (label, col, thick, values) in &p.series {
            let style = col.stroke_width(if *thick { 2 } else { 1 });
            let values = &values[p.from..];
            let lines = match p.envelope {
                Some(block) => {
                    let e = envelope(t, values, block);
                    vec![
                        e.iter().map(|b| (b.0, b.1 * p.unit)).collect(),
                        e.iter().map(|b| (b.0, b.2 * p.unit)).collect::<Vec<_>>(),
                    ]
                }
                None => vec![t
                    .iter()
                    .zip(values)
                    .map(|(a, b)| (*a, b * p.unit))
                    .collect()],
            };
            for (i, line) in lines.into_iter().enumerate() {
                let drawn = chart
                    .draw_series(LineSeries::new(line, style))
                    .map_err(err)?;
                if i == 0 {
                    drawn
                        .label(label.as_str())
                        .legend(move |(x, y)| PathElement::new([(x, y), (x + 20, y)], style));
                }
            }
        }
        draw_legend(&mut chart, SeriesLabelPosition::UpperRight)
    }
}

/// (block start, smallest, largest value) of `x` over consecutive blocks of `block` seconds of
/// the times `t`.
pub fn envelope(t: &[f64], x: &[f64], block: f64) -> Vec<(f64, f64, f64)> {
    let mut out: Vec<(f64, f64, f64)> = Vec::new();
    for (&ti, &xi) in t.iter().zip(x) {
        let start = t[0] + ((ti - t[0]) / block).floor() * block;
        match out.last_mut() {
            Some(b) if b.0 == start => {
                b.1 = b.1.min(xi);
                b.2 = b.2.max(xi);
            }
            _ => out.push((start, xi, xi)),
        }
    }
    out
}

impl Figure for ReportFigure<'_> {
    fn draw<DB: DrawingBackend>(&self, root: &DrawingArea<DB, Shift>) -> Result<(), String>
    where
        DB::ErrorType: 'static,
    {
        root.fill(&WHITE).map_err(err)?;
        let (top, bottom) = root.split_vertically(520);
        self.layout(&top)?;
        let cells = bottom.split_evenly((2, 2));
        let suspension: Vec<(usize, &SupportResult)> = self
            .supports
            .iter()
            .enumerate()
            .filter(|(_, s)| s.swing.is_some())
            .collect();
        let mut swing = Vec::new();
        for &(k, s) in &suspension {
            for (d, v) in [(true, "phi_y"), (false, "phi_x")] {
                let name = format!("{}.{v}", s.name);
                let label = format!("{} {}", s.name, if d { "across" } else { "along" });
                swing.push((label, colour(k), d, self.run.need(&name)?));
            }
        }
        let mut tension = Vec::new();
        for (j, r) in self.spans.iter().enumerate() {
            let values = self.run.need(&format!("{}.T_total", r.name))?;
            tension.push((r.name.clone(), colour(j), true, values));
        }
        let loads = |d: usize, only_suspension: bool| -> Result<Vec<_>, String> {
            let mut out = Vec::new();
            for (k, s) in self.supports.iter().enumerate() {
                if only_suspension && s.swing.is_none() {
                    continue;
                }
                out.push((
                    s.name.clone(),
                    colour(k),
                    true,
                    self.run.need(&s.load_columns[d])?,
                ));
            }
            Ok(out)
        };
        let time = self.run.need("time")?;
        let end = time[time.len() - 1];
        // At least two rows: a time axis needs a range.
        let from = time
            .iter()
            .position(|&x| x >= end - SHOWN)
            .unwrap_or(0)
            .max(self.i0)
            .min(time.len() - 2);
        let last = format!("last {:.0} s", end - time[from]);
        let panels = [
            Panel {
                title: format!("Insulator swing, {last} (across: thick, along the line: thin)"),
                from,
                envelope: None,
                y_desc: "swing [deg]",
                unit: 1.0_f64.to_degrees(),
                series: swing,
            },
            Panel {
                title: "Conductor tension T_total per span, min and max per 2 s (shaded: reported)"
                    .into(),
                from: 0,
                envelope: Some(2.0),
                y_desc: "tension [kN]",
                unit: 1e-3,
                series: tension,
            },
            Panel {
                title: format!("Longitudinal load on the suspension towers, {last}"),
                from,
                envelope: None,
                y_desc: "F_X [kN]",
                unit: 1e-3,
                series: loads(0, true)?,
            },
            Panel {
                title: format!("Transverse load on the supports, {last}"),
                from,
                envelope: None,
                y_desc: "F_Y [kN]",
                unit: 1e-3,
                series: loads(1, false)?,
            },
        ];
        for (cell, p) in cells.iter().zip(&panels) {
            self.panel(cell, p)?;
        }
        Ok(())
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    /// The drawn ellipse is the orbit's: its outline, taken as an orbit, has the same semi-axes
    /// and tilt (the covariance of a uniform-phase ellipse, independent of `ellipse`'s formula:
    /// a² / 2 along each axis), and it passes through the ends of its axes.
    #[test]
    fn the_drawn_outline_is_the_ellipse_of_its_axes() {
        for tilt in [0.3_f64, 1.5, -1.2] {
            let e = Ellipse {
                horizontal_pp: 0.0,
                vertical_pp: 0.0,
                major: 2.5,
                minor: 0.4,
                tilt,
                centre: [0.0, 0.0],
            };
            let ring = e.outline(360);
            let (h, v): (Vec<f64>, Vec<f64>) = ring.iter().map(|p| (p[0], p[1])).unzip();
            let back = ellipse(&h, &v);
            assert!((back.major - 2.5).abs() < 1e-9, "{back:?}");
            assert!((back.minor - 0.4).abs() < 1e-9, "{back:?}");
            assert!((back.tilt - tilt).abs() < 1e-9, "{back:?}");
            // Point 0 is the end of the major axis, point 90 (a quarter turn) of the minor.
            assert!((ring[0][0] - 2.5 * tilt.cos()).abs() < 1e-12);
            assert!((ring[0][1] - 2.5 * tilt.sin()).abs() < 1e-12);
            assert!((ring[90][0] + 0.4 * tilt.sin()).abs() < 1e-12);
            assert!((ring[90][1] - 0.4 * tilt.cos()).abs() < 1e-12);
        }
    }

    #[test]
    fn the_exaggeration_is_the_largest_round_number_not_above() {
        for (x, want) in [
            (3.7, 2.0),
            (5.0, 5.0),
            (9.99, 5.0),
            (10.0, 10.0),
            (1.0, 1.0),
            (0.049, 0.02),
            (0.2, 0.2),
            (123.0, 100.0),
            (4.1e4, 2e4),
        ] {
            let got = nice_floor(x);
            assert!((got - want).abs() < 1e-12 * want, "{x}: {got}, want {want}");
        }
    }

    /// The envelope's blocks: a sine of period 1 s over 2 s blocks reaches ±1 in every block
    /// and the block starts are whole multiples of the block from the first time.
    #[test]
    fn the_envelope_holds_each_blocks_extremes() {
        let t: Vec<f64> = (0..=1000).map(|i| 10.0 + 0.01 * i as f64).collect();
        let x: Vec<f64> = t
            .iter()
            .map(|t| (std::f64::consts::TAU * t).sin())
            .collect();
        let e = envelope(&t, &x, 2.0);
        assert_eq!(e.len(), 6, "{e:?}"); // 10-12, …, 18-20 and the last sample at 20
        for (i, b) in e[..5].iter().enumerate() {
            assert!((b.0 - (10.0 + 2.0 * i as f64)).abs() < 1e-12, "{b:?}");
            assert!(
                (b.1 + 1.0).abs() < 1e-3 && (b.2 - 1.0).abs() < 1e-3,
                "{b:?}"
            );
        }
        assert_eq!(e[5].1, e[5].2);
    }
}
