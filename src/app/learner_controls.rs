//! The Learner panel's settings and their controls: the seed, the policy and
//! every parameter of Algorithm 1 (Sec. 3.3) and of the cargo task (Sec.
//! 4.2): gamma, n_s, the stop rules, the reward weights with presets, the
//! sampling box, the model's constants and the goal set.

use super::fields::{f64_field_ui, sci_field_ui, u64_field_ui, usize_field_ui};
use crate::learn::{FitRule, LearnParams};
use crate::policy::PolicyKind;
use crate::system::cargo::SwingStep;
use crate::task::cargo::{CargoTaskParams, RewardWeights};
use serde::{Deserialize, Serialize};

/// The most states per iteration the panel accepts: a browser tab holds
/// them all in memory (the CLI accepts up to [`crate::learn::MAX_STATES`]).
pub const PANEL_MAX_STATES: usize = 100_000;

/// The most iterations per frame the speed control offers.
pub const MAX_ITERATIONS_PER_FRAME: usize = 100;

/// What defines a learning run; persisted between starts.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
#[serde(default)]
pub struct LearnerSettings {
    /// The seed of the state sets (and of HOO's draws).
    pub seed: u64,
    /// The policy of lines 6-8.
    pub policy: PolicyKind,
    /// Algorithm 1's settings.
    pub learn: LearnParams,
    /// The cargo task (model, reward, goal set, sampling box).
    pub task: CargoTaskParams,
    /// Speed: at most this many iterations per frame (within the frame budget).
    pub iterations_per_frame: usize,
    /// Plot the learning curve and theta on a log scale of their magnitude.
    pub log_scale: bool,
}

impl Default for LearnerSettings {
    fn default() -> Self {
        Self {
            seed: 1,
            policy: PolicyKind::ConvexSum,
            learn: LearnParams::default(),
            task: CargoTaskParams::default(),
            iterations_per_frame: 5,
            log_scale: true,
        }
    }
}

impl LearnerSettings {
    /// What the panel refuses beyond the core's `validate()`.
    pub fn panel_check(&self) -> Result<(), String> {
        if self.learn.n_s > PANEL_MAX_STATES {
            return Err(format!(
                "n_s = {} is more than the {PANEL_MAX_STATES} states this panel holds in memory \
                 (the CLI `cafvi learn` takes more)",
                self.learn.n_s
            ));
        }
        if self.iterations_per_frame == 0 || self.iterations_per_frame > MAX_ITERATIONS_PER_FRAME {
            return Err(format!(
                "iterations per frame must be in [1, {MAX_ITERATIONS_PER_FRAME}], got {}",
                self.iterations_per_frame
            ));
        }
        Ok(())
    }

    /// Everything a learner is refused for: [`Self::panel_check`], then the
    /// core's checks of Algorithm 1's settings and of the task.
    pub fn check(&self) -> Result<(), String> {
        self.panel_check()?;
        let task = crate::task::cargo::CargoTask::new(self.task.clone()).map_err(|e| e.0)?;
        self.learn
            .validate(crate::task::Task::basis(&task).dim())
            .map_err(|e| e.0)
    }

    /// The part of the settings that defines the learner (not speed or plot).
    pub fn run_key(&self) -> (u64, PolicyKind, LearnParams, CargoTaskParams) {
        (
            self.seed,
            self.policy,
            self.learn.clone(),
            self.task.clone(),
        )
    }
}

/// The reward presets (Sec. 4.2's terms; SPEC section 3's configurations).
/// A preset's name and its weights.
type Preset = (&'static str, fn() -> RewardWeights);

const PRESETS: [Preset; 3] = [
    ("ours (default)", RewardWeights::reproduction),
    ("SPEC config B", RewardWeights::config_b),
    ("paper's terms only", RewardWeights::paper_terms),
];

/// The controls; returns nothing, the panel compares settings each frame.
pub fn learner_controls_ui(ui: &mut egui::Ui, s: &mut LearnerSettings) {
    ui.heading("Learning run");
    u64_field_ui(ui, "seed", &mut s.seed);
    egui::ComboBox::from_label("policy")
        .selected_text(s.policy.label())
        .show_ui(ui, |ui| {
            for kind in PolicyKind::ALL {
                ui.selectable_value(&mut s.policy, kind, kind.label());
            }
        });
    if !s.policy.is_axial() {
        ui.small(format!(
            "{} takes far more samples per decision than the axial policies: one iteration \
             spans many frames (its progress is shown).",
            s.policy.label()
        ));
    }
    ui.add(
        egui::Slider::new(&mut s.iterations_per_frame, 1..=MAX_ITERATIONS_PER_FRAME)
            .logarithmic(true)
            .text("speed (iterations / frame)"),
    );
    ui.checkbox(&mut s.log_scale, "log scale (magnitudes)");

    ui.separator();
    ui.heading("Algorithm 1");
    f64_field_ui(ui, "γ (discount)", &mut s.learn.gamma, 0.001);
    usize_field_ui(ui, "n_s (states / iteration)", &mut s.learn.n_s, 10.0);
    usize_field_ui(ui, "max iterations", &mut s.learn.max_iterations, 1.0);
    sci_field_ui(ui, "ε (relative stop)", &mut s.learn.eps_relative);
    ui.checkbox(
        &mut s.learn.resample_states,
        "fresh state set every iteration",
    );

    egui::CollapsingHeader::new("Reward weights")
        .default_open(true)
        .show(ui, |ui| {
            ui.horizontal_wrapped(|ui| {
                ui.label("preset");
                for (name, preset) in PRESETS {
                    let weights = preset();
                    if ui
                        .selectable_label(s.task.reward == weights, name)
                        .clicked()
                    {
                        s.task.reward = weights;
                    }
                }
            });
            let r = &mut s.task.reward;
            f64_field_ui(ui, "c1 |p|²", &mut r.position, 0.01);
            f64_field_ui(ui, "c2 |η|²", &mut r.swing, 0.01);
            f64_field_ui(ui, "c3 min(z,0)²", &mut r.negative_z, 0.01);
            f64_field_ui(ui, "c4 goal bonus", &mut r.goal_bonus, 0.01);
            f64_field_ui(ui, "cv |v|² (beyond paper)", &mut r.velocity, 0.001);
            f64_field_ui(ui, "cw |dη/dt|² (beyond paper)", &mut r.swing_rate, 0.001);
        });

    // Teacher mode keeps the paper's main parameters only.
    super::teacher::advanced_ui(ui, |ui| {
        egui::CollapsingHeader::new("Sampling box (half-widths)")
            .default_open(true)
            .show(ui, |ui| {
                let b = &mut s.task.sampling;
                f64_field_ui(ui, "p (m)", &mut b.position_m, 0.01);
                f64_field_ui(ui, "v (m/s)", &mut b.velocity_m_s, 0.01);
                f64_field_ui(ui, "η (rad)", &mut b.swing_rad, 0.001);
                f64_field_ui(ui, "dη/dt (rad/s)", &mut b.swing_rate_rad_s, 0.01);
            });

        egui::CollapsingHeader::new("Load model").show(ui, |ui| {
            let m = &mut s.task.model;
            f64_field_ui(ui, "cable length L (m)", &mut m.cable_length_m, 0.01);
            f64_field_ui(ui, "gravity g (m/s²)", &mut m.gravity_m_s2, 0.01);
            f64_field_ui(ui, "dt (s)", &mut m.dt_s, 0.001);
            f64_field_ui(ui, "input bound (m/s²)", &mut m.input_bound_m_s2, 0.01);
            ui.horizontal(|ui| {
                ui.label("swing step");
                ui.selectable_value(&mut m.swing_step, SwingStep::SemiImplicit, "semi-implicit");
                ui.selectable_value(&mut m.swing_step, SwingStep::PrintedEq16, "printed eq. 16");
            });
        });

        egui::CollapsingHeader::new("Goal set").show(ui, |ui| {
            let g = &mut s.task.goal;
            f64_field_ui(ui, "|p| ≤ (m)", &mut g.position_m, 0.001);
            f64_field_ui(ui, "|v| ≤ (m/s)", &mut g.velocity_m_s, 0.001);
            f64_field_ui(ui, "|η| ≤ (rad)", &mut g.swing_rad, 0.001);
            f64_field_ui(ui, "|dη/dt| ≤ (rad/s)", &mut g.swing_rate_rad_s, 0.001);
        });

        egui::CollapsingHeader::new("Beyond the paper").show(ui, |ui| {
            let l = &mut s.learn;
            f64_field_ui(ui, "near-goal share", &mut l.near_goal_fraction, 0.01);
            f64_field_ui(ui, "near-goal scale", &mut l.near_goal_scale, 0.01);
            sci_field_ui(ui, "divergence ratio", &mut l.divergence_ratio);
            let mut constrained = matches!(l.fit, FitRule::SignConstrained { .. });
            if ui
                .checkbox(&mut constrained, "sign-constrained fit (θ ≤ −margin)")
                .changed()
            {
                l.fit = if constrained {
                    FitRule::SignConstrained { margin: 1e-3 }
                } else {
                    FitRule::LeastSquares
                };
            }
            if let FitRule::SignConstrained { margin } = &mut l.fit {
                sci_field_ui(ui, "margin", margin);
            }
        });
    });
    super::teacher::hidden_note_ui(ui);

    if ui.button("Default settings").clicked() {
        *s = LearnerSettings::default();
    }
}
