//! The Robustness panel (beyond the paper): the cargo controller's success
//! rate, time and largest swing against process-noise level, gust strength
//! and plant cable length, per policy, as curves
//! ([`crate::experiment::robustness`], the same experiment as
//! `cafvi robustness`). The experiment runs within a per-frame budget;
//! the curves fill in as units finish.

use super::fields::{refusal_ui, u64_field_ui, usize_field_ui};
use super::frame_stats::work_budget;
use super::palette::{policy_checkboxes_ui, policy_color, policy_marker};
use super::robustness_job::RobustnessJob;
use super::{Nav, Panel};
use crate::experiment::robustness::{RobustnessParams, RobustnessReport, Sweep};
use crate::policy::PolicyKind;
use egui_plot::{Legend, Line, Plot, PlotPoints, Points};
use serde::{Deserialize, Serialize};

/// Which measure the curves show.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Serialize, Deserialize)]
#[serde(rename_all = "kebab-case")]
pub enum Measure {
    /// Trials that reached the goal set, %.
    Success,
    /// Mean time to the goal over the successful trials, s.
    Time,
    /// Mean largest swing over the planned trials, degrees.
    MaxSwing,
    /// Mean final distance from the goal, cm.
    FinalDistance,
}

impl Measure {
    const ALL: [Measure; 4] = [
        Self::Success,
        Self::Time,
        Self::MaxSwing,
        Self::FinalDistance,
    ];

    fn label(self) -> &'static str {
        match self {
            Self::Success => "success (%)",
            Self::Time => "time to goal (s)",
            Self::MaxSwing => "max swing (deg)",
            Self::FinalDistance => "final |p| (cm)",
        }
    }
}

/// The panel's settings (the experiment's, kept smaller than the CLI's
/// defaults so that a run takes seconds).
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
#[serde(default)]
pub struct RobustnessSettings {
    /// The policies compared.
    pub policies: Vec<PolicyKind>,
    /// Trials per policy and level.
    pub trials: usize,
    /// The first seed.
    pub seed: u64,
    /// States per learning iteration.
    pub n_s: usize,
    /// Learning iterations.
    pub max_iterations: usize,
    /// Samples per axis under noise.
    pub axis_samples: usize,
    /// What the curves show.
    pub measure: Measure,
}

impl Default for RobustnessSettings {
    fn default() -> Self {
        Self {
            policies: PolicyKind::AXIAL.to_vec(),
            trials: 2,
            seed: 0,
            n_s: 300,
            max_iterations: 100,
            axis_samples: RobustnessParams::default().axis_samples_noisy,
            measure: Measure::Success,
        }
    }
}

impl RobustnessSettings {
    /// The experiment these settings ask for.
    pub fn params(&self) -> RobustnessParams {
        let mut p = RobustnessParams {
            policies: PolicyKind::ALL
                .into_iter()
                .filter(|k| self.policies.contains(k))
                .collect(),
            trials: self.trials,
            seed: self.seed,
            axis_samples_noisy: self.axis_samples,
            ..RobustnessParams::default()
        };
        p.base.learn.n_s = self.n_s;
        p.base.learn.max_iterations = self.max_iterations;
        p
    }
}

/// The Robustness panel.
#[derive(Default)]
pub struct RobustnessPanel {
    settings: RobustnessSettings,
    job: Option<RobustnessJob>,
    error: Option<String>,
}

impl RobustnessPanel {
    fn start(&mut self) {
        match RobustnessJob::new(self.settings.params()) {
            Ok(job) => {
                self.job = Some(job);
                self.error = None;
            }
            Err(reason) => {
                self.job = None;
                self.error = Some(reason);
            }
        }
    }
}

impl Panel for RobustnessPanel {
    fn name(&self) -> &'static str {
        "Robustness"
    }

    fn id(&self) -> &'static str {
        "robustness"
    }

    fn logic(&mut self, ctx: &egui::Context) {
        if self.job.is_none() && self.error.is_none() {
            self.start();
        }
        let Some(job) = &mut self.job else { return };
        if job.is_finished() {
            return;
        }
        if let Err(reason) = job.work(work_budget(ctx)) {
            self.error = Some(reason);
            self.job = None;
            return;
        }
        ctx.request_repaint_after(std::time::Duration::from_millis(1));
    }

    fn controls_ui(&mut self, ui: &mut egui::Ui) {
        let s = &mut self.settings;
        ui.heading("Policies");
        policy_checkboxes_ui(ui, PolicyKind::ALL, &mut s.policies);
        ui.small("Discrete, HOOT and HOO learn thousands of times slower: minutes per trial");
        ui.separator();
        ui.heading("Experiment");
        usize_field_ui(ui, "trials", &mut s.trials, 0.1);
        u64_field_ui(ui, "first seed", &mut s.seed);
        usize_field_ui(ui, "n_s (states per iteration)", &mut s.n_s, 5.0);
        usize_field_ui(ui, "learning iterations", &mut s.max_iterations, 1.0);
        usize_field_ui(ui, "axis samples k under noise", &mut s.axis_samples, 0.1);
        if ui.button("Run").clicked() {
            self.start();
        }
        ui.small("the CLI runs the same experiment: cafvi robustness --trials 10");
        ui.separator();
        ui.heading("Show");
        for m in Measure::ALL {
            ui.radio_value(&mut self.settings.measure, m, m.label());
        }
    }

    fn content_ui(&mut self, ui: &mut egui::Ui, _nav: &mut Nav<'_>) {
        ui.heading("Beyond the paper: noise and model mismatch");
        ui.label(
            "Each trial learns θ (under the noise level, for the noise sweep) and plans from its \
             own start; gusts (on vehicle and load) and the cable length act on the plant only.",
        );
        if let Some(reason) = &self.error {
            refusal_ui(ui, reason);
            return;
        }
        let Some(job) = &self.job else { return };
        let (done, all) = job.progress();
        if job.is_finished() {
            ui.label(format!(
                "done: {all} units (learning + planning) in {:.1} s",
                job.compute_s
            ));
        } else {
            ui.label(format!("running: unit {done} of {all}"));
        }
        let width = ((ui.available_width() - 24.0) / 3.0).max(160.0);
        let height = (ui.available_height() - 60.0).clamp(160.0, 420.0);
        ui.horizontal_top(|ui| {
            for sweep in Sweep::ALL {
                sweep_plot_ui(
                    ui,
                    &job.report,
                    sweep,
                    self.settings.measure,
                    [width, height],
                );
            }
        });
    }

    fn save_settings(&self) -> Option<serde_json::Value> {
        serde_json::to_value(&self.settings).ok()
    }

    fn load_settings(&mut self, settings: serde_json::Value) -> Result<(), String> {
        self.settings = serde_json::from_value(settings).map_err(|e| e.to_string())?;
        self.job = None;
        self.error = None;
        Ok(())
    }

    fn default_settings(&self) -> Option<serde_json::Value> {
        serde_json::to_value(RobustnessSettings::default()).ok()
    }
}

/// The value of `measure` in one cell, where there is one.
fn value(cell: &crate::experiment::robustness::RobustnessCell, measure: Measure) -> Option<f64> {
    let v = match measure {
        Measure::Success => (cell.trials > 0).then_some(cell.success_percent)?,
        Measure::Time => cell.t_s.mean,
        Measure::MaxSwing => cell.max_eta_deg.mean,
        Measure::FinalDistance => cell.final_p_cm.mean,
    };
    v.is_finite().then_some(v)
}

/// One sweep's curves: `measure` against the level (at even spacing, the
/// ticks naming the levels), one curve per policy.
fn sweep_plot_ui(
    ui: &mut egui::Ui,
    report: &RobustnessReport,
    sweep: Sweep,
    measure: Measure,
    [width, height]: [f32; 2],
) {
    let levels = report.levels(sweep).to_vec();
    let tick_levels = levels.clone();
    let count = levels.len();
    ui.vertical(|ui| {
        ui.set_width(width);
        ui.strong(format!("{} against {}", measure.label(), sweep.label()));
        let mut plot = Plot::new(format!("robustness {sweep:?}"))
            .width(width)
            .height(height)
            .legend(Legend::default().position(egui_plot::Corner::LeftBottom))
            .x_axis_label(sweep.label())
            .y_axis_label(measure.label())
            .include_y(0.0)
            .include_x(-0.2)
            .include_x(levels.len().saturating_sub(1) as f64 + 0.2)
            .x_grid_spacer(move |_| {
                // One mark per level, all of equal weight (fully labelled).
                (0..count)
                    .map(|i| egui_plot::GridMark {
                        value: i as f64,
                        step_size: count.max(1) as f64,
                    })
                    .collect()
            })
            .x_axis_formatter(move |mark, _| {
                let i = mark.value.round();
                if (mark.value - i).abs() > 1e-6 || i < 0.0 {
                    return String::new();
                }
                tick_levels
                    .get(i as usize)
                    .map_or(String::new(), |v| format!("{v}"))
            });
        if measure == Measure::Success {
            plot = plot.include_y(100.0);
        }
        plot.show(ui, |plot| {
            for &kind in &report.params.policies {
                let points: Vec<[f64; 2]> = (0..levels.len())
                    .filter_map(|l| {
                        let cell = report.cell(sweep, l, kind)?;
                        Some([l as f64, value(cell, measure)?])
                    })
                    .collect();
                let colour = policy_color(kind);
                plot.line(
                    Line::new(kind.label(), PlotPoints::from(points.clone()))
                        .color(colour)
                        .width(2.0),
                );
                plot.points(
                    Points::new(kind.label(), PlotPoints::from(points))
                        .color(colour)
                        .shape(policy_marker(kind))
                        .radius(4.0),
                );
            }
        });
    });
}
