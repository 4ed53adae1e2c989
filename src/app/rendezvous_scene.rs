//! The Rendezvous panel's views: a top view (x, y) and a 3-D view of every
//! vehicle (with its cable and load: the swing indicator), every robot, the
//! trails of each policy's plan in its palette colour and the meeting point.
//! The load's position comes from the core's model
//! ([`crate::system::cargo::CargoSystem::load_offset_m`]).

use super::cargo_scene::row_at;
use super::palette::policy_color;
use super::rendezvous_panel::Plan;
use super::scene3d::{ground_grid_ui, line_3d, polyline_3d, OrbitCamera};
use crate::task::rendezvous::RendezvousTask;
use crate::task::Task;
use egui::Stroke;
use egui_plot::{Line, LineStyle, MarkerShape, Plot, PlotPoints, Points};

/// Vehicle `i`'s load position in state `x`.
fn load_position(task: &RendezvousTask, x: &[f64], i: usize) -> [f64; 3] {
    let layout = task.layout();
    let a = layout.vehicle(i);
    let r = task.system().vehicle_model().load_offset_m(&x[a..a + 10]);
    let p = layout.position_of(x, i);
    [p[0] + r[0], p[1] + r[1], p[2] + r[2]]
}

/// The top view at playback time `t_s`.
pub fn top_view_ui(ui: &mut egui::Ui, task: &RendezvousTask, plans: &[Plan], t_s: f64) {
    let layout = task.layout();
    Plot::new("rendezvous_top")
        .height(320.0)
        .data_aspect(1.0)
        .x_axis_label("x (m)")
        .y_axis_label("y (m)")
        .show(ui, |plot| {
            for plan in plans {
                let trajectory = plan.rollout.trajectory();
                let colour = policy_color(plan.kind);
                let now = row_at(trajectory, t_s);
                let rows = &trajectory.rows[..=now];
                for a in 0..layout.agents() {
                    let trail: PlotPoints = rows
                        .iter()
                        .map(|r| {
                            let p = layout.position_of(&r.x, a);
                            [p[0], p[1]]
                        })
                        .collect();
                    let style = if a < layout.vehicles {
                        LineStyle::Solid
                    } else {
                        LineStyle::dashed_dense()
                    };
                    plot.line(
                        Line::new(format!("{} agent {a}", plan.kind.label()), trail)
                            .color(colour)
                            .style(style),
                    );
                    let p = layout.position_of(&rows[now].x, a);
                    let shape = if a < layout.vehicles {
                        MarkerShape::Circle
                    } else {
                        MarkerShape::Square
                    };
                    plot.points(
                        Points::new("", vec![[p[0], p[1]]])
                            .shape(shape)
                            .radius(5.0)
                            .color(colour),
                    );
                }
                if trajectory.completed() {
                    let last = &trajectory.rows[trajectory.rows.len() - 1].x;
                    let c = task.centroid_m(last);
                    plot.points(
                        Points::new(
                            format!("{} meeting point", plan.kind.label()),
                            vec![[c[0], c[1]]],
                        )
                        .shape(MarkerShape::Asterisk)
                        .radius(9.0)
                        .color(colour),
                    );
                }
            }
        });
}

/// The 3-D view at playback time `t_s`.
pub fn rendezvous_scene_ui(
    ui: &mut egui::Ui,
    task: &RendezvousTask,
    plans: &[Plan],
    t_s: f64,
    camera: &mut OrbitCamera,
) {
    let size = egui::vec2(ui.available_width(), 320.0);
    let (response, painter) = ui.allocate_painter(size, egui::Sense::drag());
    camera.handle_input(ui, &response);
    let proj = camera.projector(response.rect);
    ground_grid_ui(&painter, &proj, 3.0, 0.5, ui.visuals().weak_text_color());
    let layout = task.layout();
    for plan in plans {
        let trajectory = plan.rollout.trajectory();
        let colour = policy_color(plan.kind);
        let now = row_at(trajectory, t_s);
        let rows = &trajectory.rows[..=now];
        for a in 0..layout.agents() {
            let trail = rows.iter().map(|r| layout.position_of(&r.x, a));
            polyline_3d(&painter, &proj, trail, Stroke::new(1.5, colour));
            let x = &rows[now].x;
            let p = layout.position_of(x, a);
            let Some(s) = proj.project(p) else { continue };
            if a < layout.vehicles {
                // The vehicle, its cable and its load: the swing indicator.
                painter.circle_filled(s, 5.0, colour);
                let load = load_position(task, x, a);
                line_3d(
                    &painter,
                    &proj,
                    p,
                    load,
                    Stroke::new(1.5, ui.visuals().text_color()),
                );
                if let Some(l) = proj.project(load) {
                    painter.circle_filled(l, 4.0, ui.visuals().text_color());
                }
            } else {
                painter.rect_filled(
                    egui::Rect::from_center_size(s, egui::vec2(12.0, 12.0)),
                    1.0,
                    colour,
                );
            }
        }
        if trajectory.completed() && now + 1 == trajectory.rows.len() {
            let c = task.centroid_m(&rows[now].x);
            if let Some(s) = proj.project(c) {
                painter.circle_stroke(s, 14.0, Stroke::new(2.0, colour));
            }
        }
    }
}
