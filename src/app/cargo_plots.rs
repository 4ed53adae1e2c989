//! Fig. 6 under the 3-D view: the vehicle's position, its input (the
//! acceleration `u`) and the load's swing over time, one colour per policy
//! (the lab's palette), one line style per component; a vertical line marks
//! the playback time. The plots open on the longest run that reached the
//! goal ([`opening_span_s`]); a run past it (a baseline run to the planner's
//! cap) is named under them.

use super::cargo_runs::CargoRuns;
use super::palette::policy_color;
use crate::policy::PolicyKind;
use crate::task::Task;
use egui_plot::{Legend, Line, LineStyle, Plot, PlotPoints, VLine};

/// The line styles of the components x, y, z (or psi, phi).
fn component_style(k: usize) -> LineStyle {
    match k {
        0 => LineStyle::Solid,
        1 => LineStyle::dashed_loose(),
        _ => LineStyle::dotted_dense(),
    }
}

/// Which quantity a plot shows.
#[derive(Clone, Copy)]
enum Quantity {
    Position,
    Input,
    Swing,
}

impl Quantity {
    fn title(self) -> &'static str {
        match self {
            Self::Position => "(a) position p (m): x solid, y dashed, z dotted",
            Self::Input => "input u (m/s²): x solid, y dashed, z dotted",
            Self::Swing => "(b) load swing (°): ψ solid, φ dashed",
        }
    }

    /// Its first series of [`super::run_curves::SERIES`].
    fn first_series(self) -> usize {
        match self {
            Self::Position => 0,
            Self::Input => 3,
            Self::Swing => 6,
        }
    }

    fn components(self) -> &'static [&'static str] {
        match self {
            Self::Position | Self::Input => &["x", "y", "z"],
            Self::Swing => &["ψ", "φ"],
        }
    }
}

/// The time span the plots open on, in s, from each run's policy, duration
/// and whether it reached the goal: the longest that reached it, so that a
/// baseline run on to the planner's 100 s cap does not squeeze the others
/// into a tenth of the width (`None`, all the data, while none has); and
/// the note naming the runs that go on past it.
fn opening_span_s(runs: &[(PolicyKind, f64, bool)]) -> (Option<f64>, Option<String>) {
    let span_s = runs
        .iter()
        .filter(|&&(_, _, completed)| completed)
        .map(|&(_, duration_s, _)| duration_s)
        .reduce(f64::max);
    let note = span_s.and_then(|span_s| {
        let past: Vec<String> = runs
            .iter()
            .filter(|&&(_, duration_s, _)| duration_s > span_s)
            .map(|(kind, duration_s, _)| format!("{} (to {duration_s:.1} s)", kind.label()))
            .collect();
        (!past.is_empty()).then(|| {
            format!(
                "The plots open on {span_s:.1} s, the longest run that reached the goal; {} {} \
                 on past the right edge: drag a plot to see it, double-click to come back.",
                past.join(", "),
                if past.len() == 1 { "goes" } else { "go" }
            )
        })
    });
    (span_s, note)
}

/// One Fig. 6 plot, `size` big, opening on `span_s` (see
/// [`opening_span_s`]) and reset to it when that changed since it was last
/// drawn. Scrolled out of view, it only takes its space.
fn quantity_plot_ui(
    ui: &mut egui::Ui,
    runs: &CargoRuns,
    q: Quantity,
    t_s: f64,
    size: egui::Vec2,
    span_s: Option<f64>,
) {
    let weak = ui.visuals().weak_text_color();
    ui.vertical(|ui| {
        ui.set_width(size.x);
        ui.small(q.title());
        if !ui.is_rect_visible(egui::Rect::from_min_size(ui.cursor().min, size)) {
            ui.allocate_exact_size(size, egui::Sense::hover());
            return;
        }
        let opened_on = egui::Id::unique(("fig6 opening span", q.first_series()));
        let changed = ui.data(|d| d.get_temp::<Option<f64>>(opened_on)) != Some(span_s);
        ui.data_mut(|d| d.insert_temp(opened_on, span_s));
        let mut curves: Vec<_> = runs
            .runs
            .iter()
            .filter_map(|run| Some((run.kind, run.curves(runs.task.system())?)))
            .collect();
        let thinned: Vec<_> = curves
            .iter_mut()
            .map(|(kind, curves)| (*kind, curves.thinned(size.x)))
            .collect();
        let mut plot = Plot::new(format!("fig6 {}", q.title()));
        if let Some(span_s) = span_s {
            plot = plot.default_x_bounds(0.0, span_s.max(0.1));
        }
        if changed {
            plot = plot.reset();
        }
        plot.width(size.x)
            .height(size.y)
            .link_axis(egui::Id::unique("fig6 link"), [true, false])
            .link_cursor(egui::Id::unique("fig6 link"), [true, false])
            .legend(Legend::default().position(egui_plot::Corner::RightTop))
            .x_axis_label("t (s)")
            .show(ui, |plot| {
                for (kind, series) in &thinned {
                    for k in 0..q.components().len() {
                        let points = PlotPoints::Borrowed(series[q.first_series() + k]);
                        plot.line(
                            Line::new(kind.label(), points)
                                .color(policy_color(*kind))
                                .style(component_style(k))
                                .width(1.5),
                        );
                    }
                }
                plot.vline(VLine::new("", t_s).color(weak));
            });
    });
}

/// The three Fig. 6 plots side by side (stacked when narrow), and which
/// runs go on past the span they open on.
pub fn fig6_ui(ui: &mut egui::Ui, runs: &CargoRuns, t_s: f64, height: f32) {
    let all = [Quantity::Position, Quantity::Input, Quantity::Swing];
    let shown: Vec<(PolicyKind, f64, bool)> = runs
        .runs
        .iter()
        .filter_map(|run| {
            let t = run.trajectory()?;
            Some((run.kind, t.duration_s(), t.completed()))
        })
        .collect();
    let (span_s, note) = opening_span_s(&shown);
    let spacing = ui.spacing().item_spacing.x;
    let width = ui.available_width();
    if width >= 900.0 {
        let w = (width - 2.0 * spacing) / 3.0 - 2.0;
        ui.horizontal(|ui| {
            for q in all {
                quantity_plot_ui(ui, runs, q, t_s, egui::vec2(w, height), span_s);
            }
        });
    } else {
        for q in all {
            quantity_plot_ui(ui, runs, q, t_s, egui::vec2(width, height), span_s);
        }
    }
    if let Some(note) = note {
        ui.weak(note);
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn the_plots_open_on_the_longest_run_that_reached_the_goal() {
        use PolicyKind::{ConvexSum, Discrete, Manhattan};
        // None reached it yet: all the data, no note.
        assert_eq!(opening_span_s(&[]), (None, None));
        assert_eq!(opening_span_s(&[(Discrete, 40.0, false)]), (None, None));
        // All reached it: the longest, no note.
        assert_eq!(
            opening_span_s(&[(Manhattan, 9.9, true), (ConvexSum, 12.8, true)]),
            (Some(12.8), None)
        );
        // Discrete at the cap: cut off, and named.
        let (span, note) = opening_span_s(&[
            (Manhattan, 9.9, true),
            (Discrete, 100.0, false),
            (ConvexSum, 12.8, true),
        ]);
        assert_eq!(span, Some(12.8));
        let note = note.unwrap();
        assert!(
            note.starts_with("The plots open on 12.8 s, the longest run that reached the goal; Discrete (to 100.0 s) goes on"),
            "{note}"
        );
        // A run still planning past the span is named too.
        let (_, note) = opening_span_s(&[
            (Manhattan, 9.9, true),
            (Discrete, 30.0, false),
            (ConvexSum, 12.0, false),
        ]);
        assert!(note
            .unwrap()
            .contains("Discrete (to 30.0 s), Convex Sum (to 12.0 s) go on"));
    }
}
