//! The Learner panel: CAFVI, Algorithm 1 (Sec. 3.3), on the cargo delivery
//! task (Sec. 4.2), one iteration at a time. Run, pause, single step and
//! reset; the learning curve (the mean new estimate `v_s` of line 10, as in
//! Fig. 5b, on a log scale) and theta's components over the iterations; and
//! the viability verdict of Theorem 3.2 / Sec. 3.4 (every theta component
//! negative) shown large, with divergence reported.
//!
//! The learner is the core's [`Learner`]; this panel only advances it
//! within a per-frame time budget ([`TimedLearner`]), so the browser stays
//! smooth even when one Discrete or HOOT iteration takes many frames.

use super::export::{png_button_ui, table_buttons_ui};
use super::fields::refusal_ui;
use super::frame_stats::work_budget;
use super::learned_theta::{LearnedTheta, SharedTheta};
use super::learner_controls::{learner_controls_ui, LearnerSettings};
use super::learner_plots::{learning_curve_ui, theta_plot_ui};
use super::timed_learner::TimedLearner;
use super::{Nav, Panel, RunCommand};
use crate::learn::{LearnStatus, Learner};
use crate::table::{number, Table};
use crate::task::cargo::CargoTask;
use crate::task::Task;
use web_time::Duration;

/// The label of the iteration count: `"Iteration 12 / 300"` (tests read it).
pub fn iteration_label(iteration: usize, max: usize) -> String {
    format!("Iteration {iteration} / {max}")
}

/// The Learner panel.
pub struct LearnerPanel {
    settings: LearnerSettings,
    /// Where the current theta is handed to the Cargo delivery panel.
    shared: SharedTheta,
    learner: Option<TimedLearner<CargoTask>>,
    /// The settings the learner was built from.
    built_from: Option<LearnerSettings>,
    /// Why the settings cannot be learned with.
    error: Option<String>,
    running: bool,
    /// One iteration asked for by Step, under way.
    stepping: bool,
    /// The fit residual per iteration.
    residuals: Vec<f64>,
}

impl LearnerPanel {
    /// A panel that publishes its theta into `shared`.
    pub fn new(shared: SharedTheta) -> Self {
        Self {
            settings: LearnerSettings::default(),
            shared,
            learner: None,
            built_from: None,
            error: None,
            running: false,
            stepping: false,
            residuals: Vec::new(),
        }
    }

    /// Rebuilds the learner (theta = 0, iteration 0) when the settings that
    /// define it changed since it was built.
    fn sync(&mut self) {
        let stale = match &self.built_from {
            Some(built) => built.run_key() != self.settings.run_key(),
            None => true,
        };
        if stale {
            self.reset();
        }
    }

    /// A fresh learner at iteration 0 from the current settings.
    fn reset(&mut self) {
        self.running = false;
        self.stepping = false;
        self.residuals.clear();
        self.built_from = Some(self.settings.clone());
        let built = self.settings.panel_check().and_then(|()| {
            let task = CargoTask::new(self.settings.task.clone()).map_err(|e| e.0)?;
            let policy = crate::policy::Policy::new(self.settings.policy);
            Learner::new(
                task,
                policy,
                self.settings.learn.clone(),
                self.settings.seed,
            )
            .map_err(|e| e.0)
        });
        match built {
            Ok(learner) => {
                self.learner = Some(TimedLearner::new(learner));
                self.error = None;
            }
            Err(reason) => {
                self.learner = None;
                self.error = Some(reason);
            }
        }
        self.publish();
    }

    /// Works within `budget` towards at most `max_iterations` iterations;
    /// returns how many were completed.
    fn work(&mut self, budget: Duration, max_iterations: usize) -> usize {
        let Some(timed) = &mut self.learner else {
            return 0;
        };
        let steps = timed.work(budget, max_iterations);
        self.residuals.extend(steps.iter().map(|s| s.residual));
        steps.len()
    }

    /// Hands the current theta to the Cargo delivery panel.
    fn publish(&self) {
        let value = self
            .learner
            .as_ref()
            .map(|t| &t.learner)
            .map(|l| LearnedTheta {
                theta: l.theta().to_vec(),
                policy: self.settings.policy,
                seed: self.settings.seed,
                iteration: l.iteration(),
                status: l.status().clone(),
                viable: l.viable(),
                task: self.settings.task.clone(),
            });
        self.shared.borrow_mut().learned = value;
    }

    fn finished(&self) -> bool {
        self.learner
            .as_ref()
            .is_none_or(|t| t.learner.is_finished())
    }

    fn buttons_ui(&mut self, ui: &mut egui::Ui) {
        let can_step = !self.finished();
        ui.horizontal(|ui| {
            if self.running {
                if ui.button("Pause").clicked() {
                    self.running = false;
                }
            } else if ui.add_enabled(can_step, egui::Button::new("Run")).clicked() {
                self.running = true;
            }
            let step = egui::Button::new("Step");
            if ui
                .add_enabled(can_step && !self.running && !self.stepping, step)
                .clicked()
            {
                self.stepping = true;
            }
            if ui.button("Reset").clicked() {
                self.reset();
            }
        });
    }

    fn status_ui(&self, ui: &mut egui::Ui, timed: &TimedLearner<CargoTask>) {
        let learner = &timed.learner;
        let max = learner.params().max_iterations;
        ui.horizontal(|ui| {
            ui.label(egui::RichText::new(iteration_label(learner.iteration(), max)).strong());
            ui.separator();
            ui.label(match learner.status() {
                LearnStatus::Running if self.running || self.stepping => {
                    let progress = learner.iteration_progress();
                    if progress > 0.0 {
                        format!("running (next iteration {:.1}% done)", 100.0 * progress)
                    } else {
                        "running".to_owned()
                    }
                }
                LearnStatus::Running => "paused".to_owned(),
                LearnStatus::Converged => "stopped: converged (|Δθ| < ε|θ|)".to_owned(),
                LearnStatus::MaxIterations => "stopped: iteration cap reached".to_owned(),
                LearnStatus::Diverged(_) => "stopped: diverged".to_owned(),
            });
            if learner.iteration() > 0 {
                ui.separator();
                ui.label(format!(
                    "{:.1} ms / iteration (mean), {:.1} ms slowest, {:.2} s computing",
                    1e3 * timed.mean_iteration_s(),
                    1e3 * timed.slowest_iteration_s,
                    timed.compute_s
                ));
            }
        });
    }

    fn theta_ui(ui: &mut egui::Ui, learner: &Learner<CargoTask>) {
        let names = learner.task().basis().names();
        ui.horizontal_wrapped(|ui| {
            ui.label("θ =");
            for (name, t) in names.iter().zip(learner.theta()) {
                let text = format!("{t:.4} · {name}");
                if *t < 0.0 {
                    ui.label(text);
                } else {
                    ui.colored_label(ui.visuals().warn_fg_color, format!("{text} (≥ 0)"));
                }
            }
        });
    }
}

/// The learning curve as a table: per iteration, the mean new estimate
/// `v_s` (Fig. 5b) and the fit residual (RMS).
pub fn curve_table(curve: &[f64], residuals: &[f64]) -> Table {
    let mut table = Table::new(&["iteration", "mean_v_s", "fit_residual_rms"]);
    for (i, v) in curve.iter().enumerate() {
        let residual = residuals
            .get(i)
            .map_or(serde_json::Value::Null, |&r| number(r));
        table.push(vec![(i + 1).into(), number(*v), residual]);
    }
    table
}

/// theta after every iteration (row 0: theta_0 = 0), one column per feature.
pub fn theta_table<S: AsRef<str>>(history: &[Vec<f64>], names: &[S]) -> Table {
    let mut columns = vec!["iteration".to_owned()];
    columns.extend(names.iter().map(|n| format!("theta {}", n.as_ref())));
    let mut table = Table::new(&columns);
    for (i, theta) in history.iter().enumerate() {
        let mut row = vec![i.into()];
        row.extend(theta.iter().map(|&t| number(t)));
        table.push(row);
    }
    table
}

/// The verdict of Theorem 3.2 (Sec. 3.4: "when the learning fails to
/// succeed, the controller is not viable"), large.
pub fn verdict_ui(ui: &mut egui::Ui, learner: &Learner<CargoTask>) {
    let size = 26.0;
    if let LearnStatus::Diverged(reason) = learner.status() {
        ui.label(
            egui::RichText::new("DIVERGED — not viable")
                .size(size)
                .strong()
                .color(ui.visuals().error_fg_color),
        );
        ui.colored_label(
            ui.visuals().error_fg_color,
            format!("{reason}. This θ must not be planned with."),
        );
    } else if learner.viable() {
        ui.label(
            egui::RichText::new("VIABLE: every θ component < 0")
                .size(size)
                .strong()
                .color(super::palette::BLUISH_GREEN),
        );
    } else {
        let text = if learner.iteration() == 0 {
            "NOT VIABLE (yet): θ = 0"
        } else {
            "NOT VIABLE: some θ component ≥ 0"
        };
        ui.label(
            egui::RichText::new(text)
                .size(size)
                .strong()
                .color(ui.visuals().warn_fg_color),
        );
    }
}

impl Panel for LearnerPanel {
    fn name(&self) -> &'static str {
        "Learner"
    }

    fn id(&self) -> &'static str {
        "learner"
    }

    fn logic(&mut self, ctx: &egui::Context) {
        self.sync();
        if !self.running && !self.stepping {
            return;
        }
        let wanted = if self.running {
            self.settings.iterations_per_frame.max(1)
        } else {
            1
        };
        let completed = self.work(work_budget(ctx), wanted);
        if completed > 0 {
            self.stepping = false;
            self.publish();
        }
        if self.finished() {
            self.running = false;
            self.stepping = false;
        }
        ctx.request_repaint();
    }

    fn controls_ui(&mut self, ui: &mut egui::Ui) {
        learner_controls_ui(ui, &mut self.settings);
    }

    fn content_ui(&mut self, ui: &mut egui::Ui, nav: &mut Nav<'_>) {
        ui.heading("CAFVI, Algorithm 1, on the cargo delivery task");
        ui.label(
            "Each iteration samples n_s states, chooses each state's input with the policy from \
             samples of Q (lines 6-8: a few per input axis for the axial policies, thousands for \
             Discrete and HOOT), makes one transition (line 9) and fits θ by least squares to \
             v = ρ + γ θ^T F(x') (lines 10-12). Changing a setting starts again from θ = 0.",
        );
        self.sync();
        self.buttons_ui(ui);
        if let Some(reason) = &self.error {
            refusal_ui(ui, reason);
        }
        let Some(timed) = &self.learner else {
            return;
        };
        self.status_ui(ui, timed);
        let learner = &timed.learner;
        verdict_ui(ui, learner);
        Self::theta_ui(ui, learner);
        ui.horizontal(|ui| {
            if learner.iteration() > 0 && !matches!(learner.status(), LearnStatus::Diverged(_)) {
                if ui.button("Plan with this θ in Cargo delivery »").clicked() {
                    self.publish();
                    self.shared.borrow_mut().plan_requested = true;
                    nav.request("Cargo delivery");
                }
                if !learner.viable() {
                    ui.colored_label(
                        ui.visuals().warn_fg_color,
                        "the plan will be labelled as made with a non-viable controller",
                    );
                }
            }
        });
        ui.separator();
        let log = self.settings.log_scale;
        let height = ((ui.available_height() - 70.0) / 2.0).max(140.0);
        let names = learner.task().basis().names();
        let curve_rect = ui
            .scope(|ui| learning_curve_ui(ui, learner.curve(), &self.residuals, log, height))
            .response
            .rect;
        ui.horizontal(|ui| {
            ui.weak("Export the learning curve:");
            table_buttons_ui(ui, "learning-curve", || {
                curve_table(learner.curve(), &self.residuals)
            });
            png_button_ui(ui, "learning-curve", curve_rect);
        });
        let theta_rect = ui
            .scope(|ui| theta_plot_ui(ui, learner.theta_history(), &names, log, height))
            .response
            .rect;
        ui.horizontal(|ui| {
            ui.weak("Export θ over iterations:");
            table_buttons_ui(ui, "theta", || theta_table(learner.theta_history(), &names));
            png_button_ui(ui, "theta", theta_rect);
        });
    }

    fn save_settings(&self) -> Option<serde_json::Value> {
        serde_json::to_value(&self.settings).ok()
    }

    fn load_settings(&mut self, settings: serde_json::Value) -> Result<(), String> {
        self.settings = serde_json::from_value(settings).map_err(|e| e.to_string())?;
        self.built_from = None;
        Ok(())
    }

    fn default_settings(&self) -> Option<serde_json::Value> {
        serde_json::to_value(LearnerSettings::default()).ok()
    }

    fn settings_problem(&self) -> Option<String> {
        self.settings.check().err()
    }

    fn run_command(&mut self, command: RunCommand) -> bool {
        self.sync();
        match command {
            RunCommand::PauseResume => self.running = !self.running && !self.finished(),
            RunCommand::Step => {
                // As the Step button: the iteration is worked in `logic`,
                // over frames where it takes longer than one.
                if !self.running && !self.finished() {
                    self.stepping = true;
                }
            }
            RunCommand::Reset => self.reset(),
        }
        true
    }
}
