//! The Learner panel's plots: the learning curve (Fig. 5b: the mean new
//! estimate `v_s` of Algorithm 1's line 10 over iterations, logarithmic in
//! the paper) with the fit residual of line 12, and theta's components over
//! iterations.
//!
//! On the log scale a value is drawn as `log10 |value|`; theta's components
//! that are >= 0 (not viable) are drawn dashed, so the sign stays visible.

use super::decimate;
use egui_plot::{Legend, Line, LineStyle, Plot, PlotPoints};

/// The colours of theta's four components (Okabe-Ito, as the policies).
const THETA_COLOURS: [egui::Color32; 4] = [
    super::palette::BLUE,
    super::palette::VERMILLION,
    super::palette::BLUISH_GREEN,
    super::palette::REDDISH_PURPLE,
];

/// `log10 |v|`, or `v` itself on a linear scale; `None` where the log is undefined.
fn scaled(v: f64, log: bool) -> Option<f64> {
    if !v.is_finite() {
        None
    } else if log {
        (v != 0.0).then(|| v.abs().log10())
    } else {
        Some(v)
    }
}

/// Formats a tick of a log10 axis as the magnitude it stands for, with
/// three significant figures.
fn log_tick(value: f64) -> String {
    let m = 10f64.powf(value);
    if !(1e-3..1e5).contains(&m) {
        format!("{m:.0e}")
    } else {
        let decimals = (2.0 - m.log10().floor()).max(0.0) as usize;
        format!("{m:.decimals$}")
    }
}

/// Splits a series into pieces of one sign, each `(non_negative, points)`.
fn sign_pieces(ys: impl Iterator<Item = (usize, f64)>, log: bool) -> Vec<(bool, Vec<[f64; 2]>)> {
    let mut pieces: Vec<(bool, Vec<[f64; 2]>)> = Vec::new();
    for (i, y) in ys {
        let Some(s) = scaled(y, log) else { continue };
        let sign = y >= 0.0;
        let point = [i as f64, s];
        match pieces.last_mut() {
            Some((last_sign, points)) if *last_sign == sign => points.push(point),
            Some((_, points)) => {
                let joint = *points.last().expect("a piece is never empty");
                pieces.push((sign, vec![joint, point]));
            }
            None => pieces.push((sign, vec![point])),
        }
    }
    pieces
}

fn plot(id: &str, log: bool, y_label: &str, height: f32) -> Plot<'static> {
    let plot = Plot::new(id.to_owned())
        .height(height)
        .legend(Legend::default().position(egui_plot::Corner::RightTop))
        .x_axis_label("iteration")
        .y_axis_label(y_label.to_owned());
    if log {
        plot.y_axis_formatter(|mark, _| log_tick(mark.value))
    } else {
        plot
    }
}

/// The learning curve and the fit residual over iterations (iteration 1 first).
pub fn learning_curve_ui(
    ui: &mut egui::Ui,
    curve: &[f64],
    residuals: &[f64],
    log: bool,
    height: f32,
) {
    ui.label(if log {
        "Learning curve (Fig. 5b): |mean v_s| per iteration, log scale; and the fit residual (RMS)"
    } else {
        "Learning curve (Fig. 5b): mean v_s per iteration; and the fit residual (RMS)"
    });
    let text = ui.visuals().text_color();
    let width = ui.available_width();
    plot(
        "learner curve",
        log,
        if log { "magnitude (log)" } else { "value" },
        height,
    )
    .show(ui, |plot| {
        let points = |ys: &[f64]| -> Vec<[f64; 2]> {
            let all: Vec<[f64; 2]> = ys
                .iter()
                .enumerate()
                .filter_map(|(i, &y)| Some([(i + 1) as f64, scaled(y, log)?]))
                .collect();
            decimate::for_width(&all, width)
        };
        plot.line(
            Line::new("mean v_s", PlotPoints::from(points(curve)))
                .color(super::palette::BLUE)
                .width(2.0),
        );
        plot.line(
            Line::new("fit residual", PlotPoints::from(points(residuals)))
                .color(text)
                .style(LineStyle::dashed_loose()),
        );
    });
}

/// theta's components over iterations (theta_0 = 0 at iteration 0).
pub fn theta_plot_ui(
    ui: &mut egui::Ui,
    history: &[Vec<f64>],
    names: &[&str],
    log: bool,
    height: f32,
) {
    ui.label(if log {
        "θ over iterations: log₁₀|θ_i|; dashed where θ_i ≥ 0 (not viable)"
    } else {
        "θ over iterations; viable when every component is below 0"
    });
    let weak = ui.visuals().weak_text_color();
    let width = ui.available_width();
    plot(
        "learner theta",
        log,
        if log { "|θ_i| (log)" } else { "θ_i" },
        height,
    )
    .show(ui, |plot| {
        if !log {
            plot.hline(egui_plot::HLine::new("θ = 0", 0.0).color(weak));
        }
        for (k, name) in names.iter().enumerate() {
            let colour = THETA_COLOURS[k % THETA_COLOURS.len()];
            let label = format!("θ · {name}");
            let ys = history.iter().enumerate().map(|(i, t)| (i, t[k]));
            for (non_negative, points) in sign_pieces(ys, log) {
                let points = decimate::for_width(&points, width);
                let mut line = Line::new(label.clone(), PlotPoints::from(points))
                    .color(colour)
                    .width(2.0);
                if non_negative {
                    line = line.style(LineStyle::dashed_dense());
                }
                plot.line(line);
            }
        }
    });
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn sign_pieces_split_where_the_sign_changes_and_join_up() {
        let ys = [(0, -1.0), (1, -2.0), (2, 3.0), (3, 4.0), (4, -5.0)];
        let pieces = sign_pieces(ys.into_iter(), false);
        assert_eq!(pieces.len(), 3);
        assert!(!pieces[0].0 && pieces[1].0 && !pieces[2].0);
        assert_eq!(
            pieces[1].1[0],
            [1.0, -2.0],
            "a piece starts where the last ended"
        );
        assert_eq!(pieces[2].1, vec![[3.0, 4.0], [4.0, -5.0]]);
    }

    #[test]
    fn the_log_scale_drops_zeros_and_keeps_magnitudes() {
        assert_eq!(scaled(0.0, true), None);
        assert_eq!(scaled(-100.0, true), Some(2.0));
        assert_eq!(scaled(f64::NAN, false), None);
        assert_eq!(log_tick(2.0), "100");
        assert_eq!(log_tick(-1.0), "0.100");
        assert_eq!(log_tick(6.0), "1e6");
    }
}
