//! What every plot of this crate shares: the bundled font and writing one figure as PNG and SVG.

use std::path::Path;
use std::sync::Once;

use plotters::coord::Shift;
use plotters::prelude::*;

/// Font family name under which the bundled font is registered.
pub const FONT: &str = "sans-serif";

/// Distinct colours on white, in matplotlib's tab10 order (blue, orange, green, red, purple,
/// brown, pink, grey, olive, cyan).
pub const TAB10: [RGBColor; 10] = [
    RGBColor(31, 119, 180),
    RGBColor(255, 127, 14),
    RGBColor(44, 160, 44),
    RGBColor(214, 39, 40),
    RGBColor(148, 103, 189),
    RGBColor(140, 86, 75),
    RGBColor(227, 119, 194),
    RGBColor(127, 127, 127),
    RGBColor(188, 189, 34),
    RGBColor(23, 190, 207),
];

/// Registers Ubuntu Light, shipped inside the epaint_default_fonts crate: no system fonts needed.
pub fn register_font() {
    static ONCE: Once = Once::new();
    ONCE.call_once(|| {
        let _ = plotters::style::register_font(
            FONT,
            FontStyle::Normal,
            epaint_default_fonts::UBUNTU_LIGHT,
        );
    });
}

/// A figure that can be drawn on any plotters backend.
pub trait Figure {
    fn draw<DB: DrawingBackend>(&self, root: &DrawingArea<DB, Shift>) -> Result<(), String>
    where
        DB::ErrorType: 'static;
}

/// Writes the figure to `png` and `svg` at `size` pixels.
pub fn write_figure(
    fig: &impl Figure,
    size: (u32, u32),
    png: &Path,
    svg: &Path,
) -> Result<(), String> {
    register_font();
    {
        let root = BitMapBackend::new(png, size).into_drawing_area();
        fig.draw(&root)?;
        root.present()
            .map_err(|e| format!("{}: {e}", png.display()))?;
    }
    let root = SVGBackend::new(svg, size).into_drawing_area();
    fig.draw(&root)?;
    root.present()
        .map_err(|e| format!("{}: {e}", svg.display()))
}

/// The framed series legend used by every plot of this crate.
pub fn draw_legend<'a, DB: DrawingBackend + 'a, CT: plotters::coord::CoordTranslate>(
    chart: &mut ChartContext<'a, DB, CT>,
    position: SeriesLabelPosition,
) -> Result<(), String>
where
    DB::ErrorType: 'static,
{
    chart
        .configure_series_labels()
        .background_style(WHITE.mix(0.85))
        .border_style(BLACK)
        .label_font((FONT, 14))
        .position(position)
        .draw()
        .map_err(plot_error)
}

/// A plotters error as a message.
pub fn plot_error<E: std::fmt::Display>(e: E) -> String {
    format!("plot: {e}")
}

/// A vertical colour bar on `area`: `colour(v)` from `lo` (bottom) to `hi` (top), ticks in the
/// units of `label` (e.g. "least damping ratio ζ_min [-]").
pub fn draw_colour_bar<DB: DrawingBackend>(
    area: &DrawingArea<DB, Shift>,
    (lo, hi): (f64, f64),
    colour: impl Fn(f64) -> RGBColor,
    label: &str,
) -> Result<(), String>
where
    DB::ErrorType: 'static,
{
    let mut bar = ChartBuilder::on(area)
        .margin_top(40)
        .margin_bottom(52)
        .margin_right(8)
        .y_label_area_size(70)
        .build_cartesian_2d(0.0..1.0, lo..hi)
        .map_err(plot_error)?;
    bar.configure_mesh()
        .disable_mesh()
        .disable_x_axis()
        .y_desc(label)
        .y_labels(9)
        .y_label_formatter(&|v| format!("{v:+.3}"))
        .label_style((FONT, 13))
        .draw()
        .map_err(plot_error)?;
    const SLICES: usize = 200;
    let step = (hi - lo) / SLICES as f64;
    bar.draw_series((0..SLICES).map(|i| {
        let v0 = lo + step * i as f64;
        Rectangle::new(
            [(0.0, v0), (1.0, v0 + step)],
            colour(v0 + 0.5 * step).filled(),
        )
    }))
    .map_err(plot_error)?;
    Ok(())
}
