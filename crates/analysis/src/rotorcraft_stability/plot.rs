//! Plots of the tether studies (PNG and SVG, plotters): root loci in the s-plane (Re s, Im s in
//! units of 1/τ, like the seed's Figs. 5–7; one colour per series, the first point of each
//! series ringed) and the Fig. 4 boundary (Γ − 1 against n for several m).

use std::path::Path;

use nalgebra::Complex;
use plotters::coord::Shift;
use plotters::prelude::*;

use crate::plotting::{draw_legend, plot_error as err, write_figure, Figure, FONT, TAB10};

/// One series of roots: a label and the roots of every configuration in order.
pub struct RootSeries {
    pub label: String,
    pub roots: Vec<Complex<f64>>,
    /// Roots of the first configuration (ringed to show the direction of the locus).
    pub first: Vec<Complex<f64>>,
}

/// tab10's blue, red, green, purple, orange, cyan and brown, then black.
const PALETTE: [RGBColor; 8] = {
    let t = TAB10;
    [t[0], t[3], t[2], t[4], t[1], t[9], t[5], RGBColor(0, 0, 0)]
};

/// Root loci in the s-plane; `x_range`/`y_range` = None: from the data.
pub fn write_root_loci(
    png: &Path,
    svg: &Path,
    title: &str,
    series: &[RootSeries],
) -> Result<(), String> {
    struct Loci<'a>(&'a str, &'a [RootSeries]);
    impl Figure for Loci<'_> {
        fn draw<DB: DrawingBackend>(&self, root: &DrawingArea<DB, Shift>) -> Result<(), String>
        where
            DB::ErrorType: 'static,
        {
            draw_loci(root, self.0, self.1)
        }
    }
    write_figure(&Loci(title, series), (1000, 760), png, svg)
}

fn draw_loci<DB: DrawingBackend>(
    root: &DrawingArea<DB, Shift>,
    title: &str,
    series: &[RootSeries],
) -> Result<(), String>
where
    DB::ErrorType: 'static,
{
    root.fill(&WHITE).map_err(err)?;
    let all = series.iter().flat_map(|s| s.roots.iter());
    let (mut x0, mut x1, mut y1) = (0.0f64, 0.0f64, 0.0f64);
    for r in all.filter(|r| r.re.is_finite() && r.im.is_finite()) {
        x0 = x0.min(r.re);
        x1 = x1.max(r.re);
        y1 = y1.max(r.im.abs());
    }
    let pad = |a: f64, b: f64| 0.05 * (b - a).max(1e-6);
    let (px, py) = (pad(x0, x1), pad(-y1, y1));
    let mut chart = ChartBuilder::on(root)
        .caption(title, (FONT, 20))
        .margin(12)
        .x_label_area_size(45)
        .y_label_area_size(70)
        .build_cartesian_2d((x0 - px)..(x1 + px), (-y1 - py)..(y1 + py))
        .map_err(err)?;
    chart
        .configure_mesh()
        .x_desc("Re s  [1/τ]")
        .y_desc("Im s  [1/τ]")
        .label_style((FONT, 14))
        .draw()
        .map_err(err)?;
    let grey = RGBColor(120, 120, 120);
    chart
        .draw_series(LineSeries::new(
            [(0.0, -y1 - py), (0.0, y1 + py)],
            grey.stroke_width(1),
        ))
        .map_err(err)?;
    chart
        .draw_series(LineSeries::new(
            [(x0 - px, 0.0), (x1 + px, 0.0)],
            grey.stroke_width(1),
        ))
        .map_err(err)?;
    for (i, s) in series.iter().enumerate() {
        let c = PALETTE[i % PALETTE.len()];
        chart
            .draw_series(
                s.roots
                    .iter()
                    .map(|r| Circle::new((r.re, r.im), 2, c.filled())),
            )
            .map_err(err)?
            .label(s.label.clone())
            .legend(move |(x, y)| Circle::new((x + 10, y), 4, c.filled()));
        chart
            .draw_series(
                s.first
                    .iter()
                    .map(|r| Circle::new((r.re, r.im), 6, c.stroke_width(2))),
            )
            .map_err(err)?;
    }
    draw_legend(&mut chart, SeriesLabelPosition::UpperLeft)
}

/// Fig. 4: curves (m, [(n, Γ−1)]) on a log Γ − 1 axis clipped to [0.01, 100], and the
/// machine's Γ − 1 as a dashed line.
pub fn write_fig4(
    png: &Path,
    svg: &Path,
    curves: &[(f64, Vec<(f64, f64)>)],
    gamma: f64,
) -> Result<(), String> {
    struct Fig4<'a>(&'a [(f64, Vec<(f64, f64)>)], f64);
    impl Figure for Fig4<'_> {
        fn draw<DB: DrawingBackend>(&self, root: &DrawingArea<DB, Shift>) -> Result<(), String>
        where
            DB::ErrorType: 'static,
        {
            draw_fig4(root, self.0, self.1)
        }
    }
    write_figure(&Fig4(curves, gamma), (900, 650), png, svg)
}

fn draw_fig4<DB: DrawingBackend>(
    root: &DrawingArea<DB, Shift>,
    curves: &[(f64, Vec<(f64, f64)>)],
    gamma: f64,
) -> Result<(), String>
where
    DB::ErrorType: 'static,
{
    root.fill(&WHITE).map_err(err)?;
    let mut chart = ChartBuilder::on(root)
        .caption(
            "Fig. 4: minimum Γ − 1 = n/((1 − n)(1 − m)) (Eq. 39; stable above each curve)",
            (FONT, 18),
        )
        .margin(12)
        .x_label_area_size(45)
        .y_label_area_size(70)
        .build_cartesian_2d(0.0..1.0, (0.01f64..100.0).log_scale())
        .map_err(err)?;
    chart
        .configure_mesh()
        .x_desc("n = l_c / l_c*")
        .y_desc("Γ − 1")
        .label_style((FONT, 14))
        .draw()
        .map_err(err)?;
    for (i, (m, pts)) in curves.iter().enumerate() {
        let c = PALETTE[i % PALETTE.len()];
        let pts: Vec<(f64, f64)> = pts
            .iter()
            .copied()
            .filter(|&(_, g)| (0.01..=100.0).contains(&g))
            .collect();
        chart
            .draw_series(LineSeries::new(pts, c.stroke_width(2)))
            .map_err(err)?
            .label(format!("m = h_p/h_p* = {m}"))
            .legend(move |(x, y)| PathElement::new([(x, y), (x + 20, y)], c.stroke_width(2)));
    }
    let g = gamma - 1.0;
    if (0.01..=100.0).contains(&g) {
        let grey = RGBColor(90, 90, 90);
        chart
            .draw_series(DashedLineSeries::new(
                [(0.0, g), (1.0, g)],
                8,
                5,
                grey.stroke_width(2),
            ))
            .map_err(err)?
            .label(format!("Γ − 1 = {g} (--gamma {gamma})"))
            .legend(move |(x, y)| PathElement::new([(x, y), (x + 20, y)], grey.stroke_width(2)));
    }
    draw_legend(&mut chart, SeriesLabelPosition::UpperLeft)
}
