//! The figures' charts, drawn with plotters as SVG: heatmaps with colour bars, line charts with
//! legends, and the multi-panel figure frame. They take curves and cells; what is plotted, and
//! from which sweeps, is decided in `mod.rs`.

use super::{dedup, step, Curve, Res, PROPULSION, SPEED_PER_DYN};
use crate::experiments::colour;
use crate::experiments::sweep::CellResult;
use plotters::prelude::*;
use std::path::Path;

pub(super) type Area<'a> = DrawingArea<SVGBackend<'a>, plotters::coord::Shift>;

/// One line of a line chart.
pub(super) struct Series {
    pub name: String,
    pub colour: RGBColor,
    pub width: u32,
    pub points: Curve,
}

/// A marked point of a line chart: a confirmed maximum.
pub(super) struct Mark {
    pub point: (f64, f64),
    pub colour: RGBColor,
}

/// The strategies' colours in the line charts: bending, lateral force, lateral shift.
pub(super) const STRATEGY_COLOURS: [RGBColor; 3] = [RGBColor(31, 95, 191), RGBColor(211, 84, 0), RGBColor(22, 160, 133)];

pub(super) fn e<E: std::fmt::Debug>(err: E) -> String {
    format!("{err:?}")
}

pub(super) const W: u32 = 1500;
pub(super) const LIMB_COLOURS: [RGBColor; 4] = [RGBColor(211, 84, 0), RGBColor(22, 160, 133), RGBColor(142, 68, 173), RGBColor(44, 111, 187)];
pub(super) const AXIAL_COLOURS: [RGBColor; 8] = [
    RGBColor(68, 1, 84),
    RGBColor(70, 50, 126),
    RGBColor(54, 92, 141),
    RGBColor(39, 127, 142),
    RGBColor(31, 161, 135),
    RGBColor(74, 193, 109),
    RGBColor(160, 218, 57),
    RGBColor(225, 221, 20),
];

/// The heatmaps' colours come from `experiments::colour`, the table the page uses too.
pub(super) fn viridis(x: f64) -> RGBColor {
    let [r, g, b] = colour::sequential(x);
    RGBColor(r, g, b)
}

pub(super) fn diverging(x: f64) -> RGBColor {
    let [r, g, b] = colour::diverging(x);
    RGBColor(r, g, b)
}

/// How a heatmap colours curvature: viridis from 0 to a maximum where every turn is a left
/// turn (the paper's figures), or diverging around 0 up to a limit on either side where the
/// net turn can go either way (antagonistic configurations).
#[derive(Clone, Copy)]
pub(super) enum Scale {
    Sequential(f64),
    Diverging(f64),
}

impl Scale {
    fn range(self) -> (f64, f64) {
        match self {
            Scale::Sequential(k) => (0.0, k),
            Scale::Diverging(k) => (-k, k),
        }
    }
    fn colour(self, k: f64) -> RGBColor {
        match self {
            Scale::Sequential(m) => viridis(k / m),
            Scale::Diverging(m) => diverging(k / m),
        }
    }
    /// The colour at a fraction of the bar, bottom (0) to top (1).
    fn bar(self, f: f64) -> RGBColor {
        match self {
            Scale::Sequential(_) => viridis(f),
            Scale::Diverging(_) => diverging(2.0 * f - 1.0),
        }
    }
    /// The mark of stable but unsteady cells: white stands out on viridis, not on the
    /// diverging map's white centre.
    fn unsteady(self) -> RGBColor {
        match self {
            Scale::Sequential(_) => WHITE,
            Scale::Diverging(_) => BLACK,
        }
    }
    fn desc(self) -> &'static str {
        match self {
            Scale::Sequential(_) => "curvature (1/cm)",
            Scale::Diverging(_) => "curvature (1/cm): + left, - right",
        }
    }
}

/// Draw a figure of `rows` x `cols` panels with a title and a caption.
pub(super) type PanelFn<'f> = dyn FnMut(usize, &Area) -> Res<()> + 'f;

pub(super) fn figure(path: &Path, height: u32, title: &str, caption: &str, (rows, cols): (usize, usize), draw: &mut PanelFn) -> Res<()> {
    let root = SVGBackend::new(path, (W, height)).into_drawing_area();
    root.fill(&WHITE).map_err(e)?;
    let (top, rest) = root.split_vertically(44);
    top.draw_text(title, &("sans-serif", 24).into_font().style(FontStyle::Bold).color(&BLACK), (16, 10)).map_err(e)?;
    let (body, bottom) = rest.split_vertically(height - 44 - 48);
    for (i, line) in caption.lines().enumerate() {
        bottom.draw_text(line, &("sans-serif", 15).into_font().color(&RGBColor(60, 60, 60)), (16, 6 + 20 * i as i32)).map_err(e)?;
    }
    for (i, area) in body.split_evenly((rows, cols)).iter().enumerate() {
        draw(i, area)?;
    }
    root.present().map_err(e)
}

pub(super) fn panel_letter(i: usize) -> char {
    (b'A' + i as u8) as char
}

/// A heatmap's y axis: its description, its largest value, and where a cell sits on it.
pub(super) struct YAxis<'a> {
    pub desc: &'a str,
    pub max: f64,
    pub of: &'a dyn Fn(&CellResult) -> f64,
}

/// A heatmap of curvature over (speed, y) with unstable cells hatched grey, and a colour bar on
/// the right; `lines` are drawn over the cells in black, as (speed, y) points.
pub(super) fn heatmap(area: &Area, title: &str, cells: &[CellResult], axis: YAxis, scale: Scale, lines: &[Curve]) -> Res<()> {
    let YAxis { desc: y_desc, max: y_max, of: y } = axis;
    let (w, _) = area.dim_in_pixel();
    let (plot, bar) = area.split_horizontally(w - 90);
    let xs: Vec<f64> = dedup(cells.iter().map(|c| c.cell.controls.propulsion));
    let ys: Vec<f64> = dedup(cells.iter().map(y));
    let dx = step(&xs) * SPEED_PER_DYN;
    let dy = step(&ys);
    let x_max = PROPULSION.1 * SPEED_PER_DYN + dx / 2.0;
    let mut chart = ChartBuilder::on(&plot)
        .caption(title, ("sans-serif", 20))
        .margin(12)
        .x_label_area_size(44)
        .y_label_area_size(58)
        .build_cartesian_2d(0.0..x_max, -dy / 2.0..y_max + dy / 2.0)
        .map_err(e)?;
    chart
        .configure_mesh()
        .disable_mesh()
        .x_desc("speed (cm/s), 0.0297 x propulsion")
        .y_desc(y_desc)
        .label_style(("sans-serif", 15))
        .axis_desc_style(("sans-serif", 16))
        .draw()
        .map_err(e)?;
    let grey = RGBColor(215, 215, 215);
    chart
        .draw_series(cells.iter().map(|c| {
            let (cx, cy) = (c.cell.controls.propulsion * SPEED_PER_DYN, y(c));
            let corners = [(cx - dx / 2.0, cy - dy / 2.0), (cx + dx / 2.0, cy + dy / 2.0)];
            let colour = match (c.stable, c.curvature) {
                (true, Some(k)) => scale.colour(k),
                _ => grey,
            };
            Rectangle::new(corners, colour.filled())
        }))
        .map_err(e)?;
    // Stable but irregular cells (not steady) get a dot: they count in no envelope.
    chart
        .draw_series(
            cells
                .iter()
                .filter(|c| c.stable && c.steady_curvature().is_none())
                .map(|c| Circle::new((c.cell.controls.propulsion * SPEED_PER_DYN, y(c)), 2, scale.unsteady().filled())),
        )
        .map_err(e)?;
    // Hatch the unstable cells so they stay distinct in grey-scale and on a projector.
    chart
        .draw_series(cells.iter().filter(|c| !c.stable).map(|c| {
            let (cx, cy) = (c.cell.controls.propulsion * SPEED_PER_DYN, y(c));
            PathElement::new(vec![(cx - dx / 2.0, cy - dy / 2.0), (cx + dx / 2.0, cy + dy / 2.0)], RGBColor(150, 150, 150).stroke_width(1))
        }))
        .map_err(e)?;
    for line in lines {
        chart.draw_series(LineSeries::new(line.iter().copied(), BLACK.stroke_width(2))).map_err(e)?;
        chart.draw_series(line.iter().map(|p| Circle::new(*p, 3, BLACK.filled()))).map_err(e)?;
    }
    colour_bar(&bar, scale)
}

pub(super) fn colour_bar(area: &Area, scale: Scale) -> Res<()> {
    let (lo, hi) = scale.range();
    let mut chart = ChartBuilder::on(area)
        .margin_top(40)
        .margin_bottom(56)
        .margin_right(8)
        .y_label_area_size(0)
        .right_y_label_area_size(52)
        .build_cartesian_2d(0.0..1.0, lo..hi)
        .map_err(e)?
        .set_secondary_coord(0.0..1.0, lo..hi);
    let n = 64;
    chart
        .draw_series((0..n).map(|i| {
            let (a, b) = (lo + (hi - lo) * i as f64 / n as f64, lo + (hi - lo) * (i + 1) as f64 / n as f64);
            Rectangle::new([(0.0, a), (1.0, b)], scale.bar((i as f64 + 0.5) / n as f64).filled())
        }))
        .map_err(e)?;
    chart.configure_secondary_axes().y_desc(scale.desc()).label_style(("sans-serif", 13)).axis_desc_style(("sans-serif", 14)).draw().map_err(e)
}

pub(super) type Chart<'a, 'b> = ChartContext<'a, SVGBackend<'b>, Cartesian2d<plotters::coord::types::RangedCoordf64, plotters::coord::types::RangedCoordf64>>;

/// A panel with a title, axes with their descriptions and a light grid.
pub(super) fn panel<'a, 'b>(
    area: &'a Area<'b>,
    title: &str,
    x: std::ops::Range<f64>,
    y: std::ops::Range<f64>,
    x_desc: &str,
    y_desc: &str,
) -> Res<Chart<'a, 'b>> {
    let mut chart =
        ChartBuilder::on(area).caption(title, ("sans-serif", 20)).margin(12).x_label_area_size(44).y_label_area_size(58).build_cartesian_2d(x, y).map_err(e)?;
    chart
        .configure_mesh()
        .x_desc(x_desc)
        .y_desc(y_desc)
        .label_style(("sans-serif", 15))
        .axis_desc_style(("sans-serif", 16))
        .light_line_style(RGBColor(238, 238, 238))
        .draw()
        .map_err(e)?;
    Ok(chart)
}

pub(super) fn legend<'a, 'b: 'a>(chart: &mut Chart<'a, 'b>, position: SeriesLabelPosition) -> Res<()> {
    chart
        .configure_series_labels()
        .position(position)
        .background_style(WHITE.mix(0.85))
        .border_style(RGBColor(180, 180, 180))
        .label_font(("sans-serif", 14))
        .draw()
        .map_err(e)
}

/// Lines of (x, y) points over speed with a legend entry each, on one chart, and marked points
/// (triangles outlined in black) with one legend entry for all of them.
pub(super) fn lines(area: &Area, title: &str, x_desc: &str, y_desc: &str, y_max: f64, series: &[Series], marks: &[Mark]) -> Res<()> {
    let mut chart = panel(area, title, 0.0..42.0, 0.0..y_max, x_desc, y_desc)?;
    for line in series {
        let style = line.colour.stroke_width(line.width);
        chart
            .draw_series(LineSeries::new(line.points.iter().copied(), style))
            .map_err(e)?
            .label(line.name.as_str())
            .legend(move |(x, y)| PathElement::new(vec![(x, y), (x + 18, y)], style));
        chart.draw_series(line.points.iter().map(|p| Circle::new(*p, 3, line.colour.filled()))).map_err(e)?;
    }
    if !marks.is_empty() {
        // plotters fills every TriangleMarker: the black outline is a path around it.
        let outline = || vec![(0, -10), (-9, 6), (9, 6), (0, -10)];
        chart.draw_series(marks.iter().map(|m| TriangleMarker::new(m.point, 10, m.colour.filled()))).map_err(e)?;
        chart
            .draw_series(marks.iter().map(|m| EmptyElement::at(m.point) + PathElement::new(outline(), BLACK.stroke_width(1))))
            .map_err(e)?
            .label("confirmed maximum")
            .legend(move |(x, y)| EmptyElement::at((x + 9, y)) + PathElement::new(outline(), BLACK.stroke_width(1)));
    }
    legend(&mut chart, SeriesLabelPosition::UpperRight)
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn the_diverging_scale_is_white_at_zero_and_mirrors_its_ends() {
        let s = Scale::Diverging(0.2);
        assert_eq!(s.colour(0.0), RGBColor(247, 247, 247));
        assert_eq!((s.colour(0.2), s.colour(-0.2)), (RGBColor(103, 0, 31), RGBColor(5, 48, 97)));
        assert_eq!(s.colour(1.0), s.colour(0.2), "beyond the limit the end colour");
        assert_eq!(s.bar(0.5), s.colour(0.0));
        assert_eq!(s.range(), (-0.2, 0.2));
    }
}
