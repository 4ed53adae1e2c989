//! The Scaling panel: the paper's Fig. 4 measured live. The time of one
//! decision against the input dimension d_u (log scale) for the five
//! policies of Sec. 4.1 (HOO as an option), on the core's random concave
//! quadratics, with each decision's sample count. The axial policies' sample
//! counts grow linearly in d_u; the grids' exponentially.

use super::export::{png_button_ui, table_buttons_ui};
use super::fig4_job::{Fig4Job, Fig4Plan, Measurement, Status};
use super::palette::{policy_color, policy_label_ui, policy_marker};
use super::{Nav, Panel, RunCommand};
use crate::policy::PolicyKind;
use crate::table::{number, Table};
use egui_plot::{GridInput, GridMark, Legend, Line, Plot, PlotPoints, Points};
use serde::{Deserialize, Serialize};
use web_time::Duration;

/// The panel's settings.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
#[serde(default)]
pub struct ScalingSettings {
    /// The largest d_u for the axial policies (powers of two up to it).
    pub max_dim: usize,
    /// Grids are measured while a decision takes at most this many samples.
    pub max_samples: u64,
    /// Measure HOO too (an option; not in the paper's Fig. 4).
    pub include_hoo: bool,
    /// Time measurement may take per frame (ms).
    pub frame_budget_ms: f64,
    /// Seed of the random quadratics.
    pub seed: u64,
    /// Show d_u on a log scale.
    pub log_x: bool,
}

impl Default for ScalingSettings {
    fn default() -> Self {
        // The CLI's defaults: `cafvi fig4` measures d_u up to 64 and grids
        // up to 10^6 samples per decision.
        Self {
            max_dim: 64,
            max_samples: 1_000_000,
            include_hoo: false,
            frame_budget_ms: 10.0,
            seed: 0,
            log_x: false,
        }
    }
}

impl ScalingSettings {
    /// Why these settings are out of the controls' ranges (a URL may give
    /// any number); [`Self::plan`] would clamp them.
    fn problem(&self) -> Option<String> {
        if !(1..=1024).contains(&self.max_dim) {
            return Some(format!(
                "largest d_u must be in [1, 1024], got {}",
                self.max_dim
            ));
        }
        if !(1..=10_000_000).contains(&self.max_samples) {
            return Some(format!(
                "most samples must be in [1, 10^7], got {}",
                self.max_samples
            ));
        }
        if !(1.0..=100.0).contains(&self.frame_budget_ms) {
            return Some(format!(
                "ms per frame must be in [1, 100], got {}",
                self.frame_budget_ms
            ));
        }
        None
    }

    /// What to measure, with every setting brought into its range (a NaN
    /// frame budget, which a typed "nan" could give, becomes the default).
    fn plan(&self) -> Fig4Plan {
        let mut policies = PolicyKind::PAPER.to_vec();
        if self.include_hoo {
            policies.push(PolicyKind::Hoo);
        }
        let budget_ms = if self.frame_budget_ms.is_finite() {
            self.frame_budget_ms.clamp(1.0, 100.0)
        } else {
            Self::default().frame_budget_ms
        };
        Fig4Plan {
            policies,
            max_dim: self.max_dim.clamp(1, 1024),
            max_samples: self.max_samples.clamp(1, 10_000_000),
            seed: self.seed,
            frame_budget: Duration::from_secs_f64(budget_ms * 1e-3),
        }
    }
}

/// A time for a person: ns, µs, ms or s with three significant digits.
pub fn format_seconds(t: f64) -> String {
    let (value, unit) = if t < 1e-6 {
        (t * 1e9, "ns")
    } else if t < 1e-3 {
        (t * 1e6, "µs")
    } else if t < 1.0 {
        (t * 1e3, "ms")
    } else {
        (t, "s")
    };
    let decimals = if value >= 100.0 {
        0
    } else if value >= 10.0 {
        1
    } else {
        2
    };
    format!("{value:.decimals$} {unit}")
}

/// The Scaling panel.
#[derive(Default)]
pub struct ScalingPanel {
    settings: ScalingSettings,
    job: Option<Fig4Job>,
    paused: bool,
}

impl ScalingPanel {
    fn plot_ui(&self, ui: &mut egui::Ui, job: &Fig4Job) {
        let log_x = self.settings.log_x;
        let x_of = |d: usize| if log_x { (d as f64).log2() } else { d as f64 };
        Plot::new("fig4_plot")
            .height(340.0)
            .legend(Legend::default().position(egui_plot::Corner::LeftTop))
            .x_axis_label(if log_x { "d_u (log scale)" } else { "d_u" })
            .y_axis_label("time per decision (log scale)")
            .y_grid_spacer(decades)
            .y_axis_formatter(|mark, _| format_seconds(10f64.powf(mark.value)))
            .x_axis_formatter(move |mark, _| {
                let d = if log_x {
                    2f64.powf(mark.value)
                } else {
                    mark.value
                };
                if (d - d.round()).abs() < 1e-6 && d >= 1.0 {
                    format!("{d:.0}")
                } else {
                    String::new()
                }
            })
            .label_formatter(move |hover| {
                let (name, at) = match hover {
                    egui_plot::HoverPosition::NearDataPoint {
                        plot_name,
                        position,
                        ..
                    } => (*plot_name, *position),
                    egui_plot::HoverPosition::Elsewhere { position } => ("", *position),
                };
                let d = if log_x { 2f64.powf(at.x) } else { at.x };
                Some(
                    format!("{name}\nd_u {d:.0}\n{}", format_seconds(10f64.powf(at.y)))
                        .trim_start()
                        .to_owned(),
                )
            })
            .show(ui, |plot| {
                for &kind in &job.plan().policies {
                    let points: Vec<[f64; 2]> = job
                        .measurements()
                        .iter()
                        .filter(|m| m.kind == kind)
                        .filter_map(|m| Some([x_of(m.d_u), m.time_s()?.log10()]))
                        .filter(|p| p[1].is_finite())
                        .collect();
                    if points.is_empty() {
                        continue;
                    }
                    let color = policy_color(kind);
                    plot.line(
                        Line::new(kind.label(), PlotPoints::from(points.clone()))
                            .color(color)
                            .width(2.0),
                    );
                    plot.add(
                        Points::new(kind.label(), PlotPoints::from(points))
                            .shape(policy_marker(kind))
                            .filled(true)
                            .radius(4.0)
                            .color(color),
                    );
                }
            });
    }
}

/// The measurements as a table: per policy and d_u, the samples per
/// decision, the time per decision (s; empty until measured) and why a
/// point was skipped.
fn measurements_table(measurements: &[Measurement]) -> Table {
    let mut table = Table::new(&[
        "policy",
        "d_u",
        "samples_per_decision",
        "time_per_decision_s",
        "decisions_timed",
        "skipped_because",
    ]);
    for m in measurements {
        let skipped = match &m.status {
            Status::Skipped(why) => why.clone().into(),
            _ => serde_json::Value::Null,
        };
        table.push(vec![
            m.kind.label().into(),
            m.d_u.into(),
            m.samples.into(),
            m.time_s().map_or(serde_json::Value::Null, number),
            m.decisions.into(),
            skipped,
        ]);
    }
    table
}

/// Grid marks at every power of ten of the plotted `log10(time)`.
fn decades(input: GridInput) -> Vec<GridMark> {
    let (lo, hi) = input.bounds;
    if !(lo.is_finite() && hi.is_finite()) || hi - lo > 60.0 {
        return Vec::new();
    }
    (lo.ceil() as i64..=hi.floor() as i64)
        .map(|k| GridMark {
            value: k as f64,
            step_size: 1.0,
        })
        .collect()
}

/// The table of measurements: policy, d_u, samples, time, and why a point
/// was skipped.
fn table_ui(ui: &mut egui::Ui, measurements: &[Measurement]) {
    egui::ScrollArea::vertical()
        .id_salt("fig4_table")
        .max_height(260.0)
        .show(ui, |ui| {
            egui::Grid::new("fig4_grid")
                .striped(true)
                .spacing([16.0, 3.0])
                .show(ui, |ui| {
                    for head in [
                        "policy",
                        "d_u",
                        "samples per decision",
                        "time per decision",
                        "ns / (sample · d_u)",
                        "decisions timed",
                    ] {
                        ui.strong(head);
                    }
                    ui.end_row();
                    for m in measurements {
                        policy_label_ui(ui, m.kind);
                        ui.label(m.d_u.to_string());
                        ui.label(
                            m.samples
                                .map_or_else(|| "overflow".to_owned(), |n| n.to_string()),
                        );
                        match &m.status {
                            Status::Waiting => ui.weak("waiting"),
                            Status::Measuring => ui.weak("measuring…"),
                            Status::Done(t) => ui.label(format_seconds(*t)),
                            Status::Skipped(why) => ui.weak(format!("skipped: {why}")),
                        };
                        match m.time_per_sample_and_dim_s() {
                            Some(t) => ui.label(format!("{:.2}", t * 1e9)),
                            None => ui.weak("-"),
                        };
                        ui.label(m.decisions.to_string());
                        ui.end_row();
                    }
                });
        });
}

impl Panel for ScalingPanel {
    fn name(&self) -> &'static str {
        "Scaling"
    }

    fn id(&self) -> &'static str {
        "scaling"
    }

    fn logic(&mut self, ctx: &egui::Context) {
        let plan = self.settings.plan();
        if self.job.as_ref().is_none_or(|job| *job.plan() != plan) {
            self.job = Some(Fig4Job::new(plan));
        }
        if self.paused {
            return;
        }
        if let Some(job) = self.job.as_mut() {
            if !job.step() {
                // Delayed, not immediate: measuring goes on frame after
                // frame, and a test harness still sees the UI settle.
                ctx.request_repaint_after(Duration::from_millis(1));
            }
        }
    }

    fn controls_ui(&mut self, ui: &mut egui::Ui) {
        let s = &mut self.settings;
        ui.heading("Fig. 4 measurement");
        ui.add(
            egui::Slider::new(&mut s.max_dim, 1..=512)
                .logarithmic(true)
                .text("largest d_u (axial)"),
        );
        super::teacher::advanced_ui(ui, |ui| {
            ui.add(
                egui::Slider::new(&mut s.max_samples, 1_000..=10_000_000)
                    .logarithmic(true)
                    .text("most samples (grids)"),
            );
            ui.add(egui::Slider::new(&mut s.frame_budget_ms, 1.0..=50.0).text("ms per frame"));
            ui.checkbox(&mut s.include_hoo, "also HOO (option)");
        });
        ui.add(egui::Slider::new(&mut s.seed, 0..=99).text("seed"));
        ui.checkbox(&mut s.log_x, "d_u on a log scale");
        ui.separator();
        ui.horizontal(|ui| {
            let label = if self.paused { "Resume" } else { "Pause" };
            if ui.button(label).clicked() {
                self.paused = !self.paused;
            }
            if ui.button("Measure again").clicked() {
                self.job = None;
            }
        });
        ui.weak(
            "Measuring runs in the frame, a few decisions at a time; a decision that would \
             not fit in the frame's time is skipped and said so in the table.",
        );
        super::teacher::hidden_note_ui(ui);
    }

    fn content_ui(&mut self, ui: &mut egui::Ui, _nav: &mut Nav<'_>) {
        egui::ScrollArea::vertical()
            .auto_shrink([false, false])
            .show(ui, |ui| {
                ui.heading("Fig. 4: time per decision against the input dimension");
                let Some(job) = self.job.as_ref() else {
                    return;
                };
                let (done, all) = job.progress();
                let state = if job.is_done() {
                    "done"
                } else if self.paused {
                    "paused"
                } else {
                    "measuring"
                };
                ui.label(format!(
                    "Measured {done} of {all} points ({state}), in this app on this machine."
                ));
                let plot = ui.scope(|ui| self.plot_ui(ui, job)).response.rect;
                ui.horizontal(|ui| {
                    ui.weak("Export the measurements:");
                    table_buttons_ui(ui, "fig4-scaling", || {
                        measurements_table(job.measurements())
                    });
                    png_button_ui(ui, "fig4-plot", plot);
                });
                ui.label(
                    "The axial policies (Manhattan, Axial Sum, Convex Sum) sample Q about three \
                 times per axis: their sample counts grow linearly in d_u. Discrete samples a \
                 grid of 13 values per axis (13^d_u samples) and HOOT three levels of 11 \
                 (3·11^d_u): exponential in d_u, which is why the grids stop at small d_u. \
                 Each sample of this test function reads a d_u-long input, so a decision's \
                 time is its samples times about d_u: the column ns / (sample · d_u) stays \
                 roughly flat, and the axial policies' time grows about as d_u² here \
                 (as in `cafvi fig4`).",
                );
                ui.add_space(6.0);
                table_ui(ui, job.measurements());
            });
    }

    fn save_settings(&self) -> Option<serde_json::Value> {
        serde_json::to_value(&self.settings).ok()
    }

    fn load_settings(&mut self, settings: serde_json::Value) -> Result<(), String> {
        self.settings = serde_json::from_value(settings).map_err(|e| e.to_string())?;
        Ok(())
    }

    fn default_settings(&self) -> Option<serde_json::Value> {
        serde_json::to_value(ScalingSettings::default()).ok()
    }

    fn settings_problem(&self) -> Option<String> {
        self.settings.problem()
    }

    fn run_command(&mut self, command: RunCommand) -> bool {
        match command {
            RunCommand::PauseResume => self.paused = !self.paused,
            RunCommand::Step => {
                if let Some(job) = self.job.as_mut() {
                    job.step();
                }
            }
            RunCommand::Reset => self.job = None,
        }
        true
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn any_settings_give_a_plan_in_range() {
        let wild = ScalingSettings {
            max_dim: usize::MAX,
            max_samples: 0,
            frame_budget_ms: f64::NAN,
            ..ScalingSettings::default()
        };
        let plan = wild.plan();
        assert_eq!(plan.max_dim, 1024);
        assert_eq!(plan.max_samples, 1);
        assert_eq!(plan.frame_budget, Duration::from_millis(10));
        let huge = ScalingSettings {
            frame_budget_ms: f64::INFINITY,
            ..ScalingSettings::default()
        };
        assert_eq!(huge.plan().frame_budget, Duration::from_millis(10));
    }

    #[test]
    fn times_read_with_their_unit() {
        assert_eq!(format_seconds(2.5e-9), "2.50 ns");
        assert_eq!(format_seconds(31.8e-6), "31.8 µs");
        assert_eq!(format_seconds(0.338), "338 ms");
        assert_eq!(format_seconds(2.0), "2.00 s");
    }

    #[test]
    fn settings_round_trip_and_bad_ones_are_refused() {
        let mut panel = ScalingPanel::default();
        panel.settings.include_hoo = true;
        let saved = panel.save_settings().unwrap();
        let mut other = ScalingPanel::default();
        other.load_settings(saved).unwrap();
        assert_eq!(other.settings, panel.settings);
        assert!(other
            .load_settings(serde_json::json!({ "max_dim": "many" }))
            .is_err());
        assert_eq!(other.settings, panel.settings);
    }
}
