//! Fig. 6 under the 3-D view: the vehicle's position, its input (the
//! acceleration `u`) and the load's swing over time, one colour per policy
//! (the lab's palette), one line style per component; a vertical line marks
//! the playback time.

use super::cargo_runs::CargoRuns;
use super::decimate;
use super::palette::policy_color;
use crate::system::cargo::{INPUT_DIM, POSITION, SWING};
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

    fn components(self) -> &'static [&'static str] {
        match self {
            Self::Position | Self::Input => &["x", "y", "z"],
            Self::Swing => &["ψ", "φ"],
        }
    }
}

fn quantity_plot_ui(ui: &mut egui::Ui, runs: &CargoRuns, q: Quantity, t_s: f64, size: egui::Vec2) {
    let weak = ui.visuals().weak_text_color();
    ui.vertical(|ui| {
        ui.set_width(size.x);
        ui.small(q.title());
        Plot::new(format!("fig6 {}", q.title()))
            .width(size.x)
            .height(size.y)
            .link_axis(egui::Id::unique("fig6 link"), [true, false])
            .link_cursor(egui::Id::unique("fig6 link"), [true, false])
            .legend(Legend::default().position(egui_plot::Corner::RightTop))
            .x_axis_label("t (s)")
            .show(ui, |plot| {
                for run in &runs.runs {
                    let Some(trajectory) = run.trajectory() else {
                        continue;
                    };
                    let colour = policy_color(run.kind);
                    for (k, _) in q.components().iter().enumerate() {
                        let points: Vec<[f64; 2]> = trajectory
                            .rows
                            .iter()
                            .filter_map(|r| {
                                let y = match q {
                                    Quantity::Position => r.x[POSITION.start + k],
                                    Quantity::Input => r.u.as_ref()?[k.min(INPUT_DIM - 1)],
                                    Quantity::Swing => r.x[SWING.start + k].to_degrees(),
                                };
                                Some([r.t_s, y])
                            })
                            .collect();
                        plot.line(
                            Line::new(
                                run.kind.label(),
                                PlotPoints::from(decimate::for_width(points, size.x)),
                            )
                            .color(colour)
                            .style(component_style(k))
                            .width(1.5),
                        );
                    }
                }
                plot.vline(VLine::new("", t_s).color(weak));
            });
    });
}

/// The three Fig. 6 plots side by side (stacked when narrow).
pub fn fig6_ui(ui: &mut egui::Ui, runs: &CargoRuns, t_s: f64, height: f32) {
    let all = [Quantity::Position, Quantity::Input, Quantity::Swing];
    let spacing = ui.spacing().item_spacing.x;
    let width = ui.available_width();
    if width >= 900.0 {
        let w = (width - 2.0 * spacing) / 3.0 - 2.0;
        ui.horizontal(|ui| {
            for q in all {
                quantity_plot_ui(ui, runs, q, t_s, egui::vec2(w, height));
            }
        });
    } else {
        for q in all {
            quantity_plot_ui(ui, runs, q, t_s, egui::vec2(width, height));
        }
    }
}
