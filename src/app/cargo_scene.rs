//! The Cargo delivery panel's 3-D view: the quadrotor, its cable and the
//! swinging load (Sec. 4.2's state: vehicle position `p`, load angles
//! `eta = (psi, phi)`), the trail of each policy's trajectory in its palette
//! colour, the goal at the origin and a ground grid at the goal's height.
//!
//! The load's position comes from the core's model
//! ([`crate::system::cargo::CargoSystem::load_offset_m`]).

use super::cargo_runs::CargoRuns;
use super::palette::policy_color;
use super::scene3d::{ground_grid_ui, line_3d, polyline_3d, OrbitCamera, Projector};
use crate::task::rollout::{RolloutEnd, Trajectory};
use crate::task::Task;
use egui::{Color32, Painter, Stroke};

/// The row of `trajectory` shown at time `t_s` (the last row before it).
pub fn row_at(trajectory: &Trajectory, t_s: f64) -> usize {
    let last = trajectory.rows.len().saturating_sub(1);
    trajectory
        .rows
        .partition_point(|r| r.t_s <= t_s + 1e-9)
        .saturating_sub(1)
        .min(last)
}

/// The quadrotor: four arms and rotors, drawn level (the model moves the
/// vehicle's centre only).
fn vehicle_ui(painter: &Painter, proj: &Projector, p: [f64; 3], colour: Color32) {
    let arm = 0.18;
    let stroke = Stroke::new(3.0, colour);
    let rotor_px = (proj.px_per_m(p) * 0.07).clamp(2.0, 30.0);
    for k in 0..4 {
        let a = std::f64::consts::FRAC_PI_4 + f64::from(k) * std::f64::consts::FRAC_PI_2;
        let tip = [p[0] + arm * a.cos(), p[1] + arm * a.sin(), p[2]];
        line_3d(painter, proj, p, tip, stroke);
        if let Some(s) = proj.project(tip) {
            painter.circle_stroke(s, rotor_px, Stroke::new(1.5, colour));
        }
    }
}

/// Draws the scene at playback time `t_s`.
pub fn cargo_scene_ui(
    painter: &Painter,
    visuals: &egui::Visuals,
    camera: &OrbitCamera,
    runs: Option<&CargoRuns>,
    start_m: [f64; 3],
    t_s: f64,
) {
    let rect = painter.clip_rect();
    painter.rect_filled(rect, 0.0, visuals.extreme_bg_color);
    let proj = camera.projector(rect);
    let grid = visuals.weak_text_color().gamma_multiply(0.5);
    ground_grid_ui(painter, &proj, 3.0, 0.5, grid);

    // The goal: the origin, with a ring on the ground for visibility.
    let text = visuals.strong_text_color();
    let ring: Vec<[f64; 3]> = (0..=40)
        .map(|i| {
            let a = std::f64::consts::TAU * f64::from(i) / 40.0;
            [0.15 * a.cos(), 0.15 * a.sin(), 0.0]
        })
        .collect();
    polyline_3d(painter, &proj, ring.into_iter(), Stroke::new(2.0, text));
    if let Some(s) = proj.project([0.0; 3]) {
        painter.circle_filled(s, 3.0, text);
        painter.text(
            s + egui::vec2(6.0, 4.0),
            egui::Align2::LEFT_TOP,
            "goal",
            egui::FontId::proportional(13.0),
            text,
        );
    }
    // The start.
    if let Some(s) = proj.project(start_m) {
        painter.circle_stroke(s, 5.0, Stroke::new(1.5, text));
        painter.text(
            s + egui::vec2(6.0, -4.0),
            egui::Align2::LEFT_BOTTOM,
            "start",
            egui::FontId::proportional(13.0),
            text,
        );
    }
    let Some(runs) = runs else { return };
    let system = runs.task.system();
    for (index, run) in runs.runs.iter().enumerate() {
        let (Some(trajectory), Some(curves)) = (run.trajectory(), run.curves(system)) else {
            continue;
        };
        let colour = policy_color(run.kind);
        let now = row_at(trajectory, t_s);
        let (vehicle, load) = (&curves.vehicle_m, &curves.load_m);
        // The whole plan faintly, the part flown so far strongly.
        polyline_3d(
            painter,
            &proj,
            vehicle.iter().copied(),
            Stroke::new(1.0, colour.gamma_multiply(0.35)),
        );
        polyline_3d(
            painter,
            &proj,
            vehicle[..=now].iter().copied(),
            Stroke::new(2.0, colour),
        );
        polyline_3d(
            painter,
            &proj,
            load[..=now].iter().copied(),
            Stroke::new(1.0, colour.gamma_multiply(0.7)),
        );
        let (p, load) = (vehicle[now], load[now]);
        // A drop line to the ground, for depth.
        line_3d(painter, &proj, p, [p[0], p[1], 0.0], Stroke::new(1.0, grid));
        line_3d(painter, &proj, p, load, Stroke::new(1.5, text));
        vehicle_ui(painter, &proj, p, colour);
        if let Some(s) = proj.project(load) {
            let r = (proj.px_per_m(load) * 0.05).clamp(3.0, 20.0);
            painter.circle(s, r, colour, Stroke::new(1.0, text));
        }
        if now + 1 == trajectory.rows.len() {
            success_marker_ui(painter, &proj, p, trajectory.end, run.kind, index);
        }
    }
    painter.text(
        rect.left_bottom() + egui::vec2(8.0, -8.0),
        egui::Align2::LEFT_BOTTOM,
        "drag to orbit, scroll to zoom, shift-drag to move the start; grid: z = 0 (the goal's height), 0.5 m squares",
        egui::FontId::proportional(12.0),
        visuals.weak_text_color(),
    );
}

/// The success marker at a plan's end, once the playback reaches it: a
/// ring where the goal set was reached, a cross where not, and a label
/// (offset per run so that labels do not overlap).
fn success_marker_ui(
    painter: &Painter,
    proj: &Projector,
    p: [f64; 3],
    end: Option<RolloutEnd>,
    kind: crate::policy::PolicyKind,
    index: usize,
) {
    let (Some(end), Some(s)) = (end, proj.project(p)) else {
        return;
    };
    let colour = policy_color(kind);
    let stroke = Stroke::new(2.5, colour);
    let label = match end {
        RolloutEnd::Goal => "goal reached",
        RolloutEnd::TimeCap => "goal not reached (time cap)",
        RolloutEnd::Diverged => "diverged",
    };
    if end == RolloutEnd::Goal {
        painter.circle_stroke(s, 12.0, stroke);
    } else {
        let (a, b) = (egui::vec2(9.0, 9.0), egui::vec2(-9.0, 9.0));
        painter.line_segment([s - a, s + a], stroke);
        painter.line_segment([s - b, s + b], stroke);
    }
    painter.text(
        s + egui::vec2(14.0, -14.0 - 15.0 * index as f32),
        egui::Align2::LEFT_BOTTOM,
        format!("{}: {label}", kind.label()),
        egui::FontId::proportional(12.0),
        colour,
    );
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::task::rollout::TrajectoryRow;

    #[test]
    fn the_row_shown_is_the_last_one_at_or_before_t() {
        let rows = (0..5)
            .map(|i| TrajectoryRow {
                t_s: 0.02 * f64::from(i),
                x: vec![0.0; 10],
                u: None,
            })
            .collect();
        let trajectory = Trajectory {
            rows,
            end: None,
            samples: 0,
        };
        assert_eq!(row_at(&trajectory, 0.0), 0);
        assert_eq!(row_at(&trajectory, 0.03), 1);
        assert_eq!(row_at(&trajectory, 0.04), 2);
        assert_eq!(row_at(&trajectory, 10.0), 4);
    }
}
