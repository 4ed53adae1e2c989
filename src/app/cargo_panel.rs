//! The Cargo delivery panel (Sec. 4.2): a quadrotor with a suspended load
//! flown 3 m to the goal by a learned controller. Several policies plan from
//! the same start; the 3-D view animates them overlaid (play, pause, scrub,
//! speed; orbit and zoom), Fig. 6's plots run under it and Table 3's
//! metrics are given for the runs shown.
//!
//! Theta comes from the panel's own learning runs (each axial policy learns
//! its own, as in Table 3) or from the Learner panel. A plan made with a
//! theta that is not viable (a component >= 0, Theorem 3.2) is labelled so,
//! here and in the table (SPEC section 2: never plan with a non-viable theta
//! without saying so).

use super::cargo_plots::fig6_ui;
use super::cargo_runs::{
    CargoRuns, LiveDisturbance, PlanState, ThetaOrigin, ThetaPlan, BORROWED_FROM,
};
use super::cargo_scene::cargo_scene_ui;
use super::export::{png_button_ui, table_buttons_ui};
use super::fields::{f64_field_ui, refusal_ui, u64_field_ui};
use super::frame_stats::work_budget;
use super::learned_theta::{LearnedTheta, SharedTheta};
use super::palette::{policy_checkboxes_ui, policy_label_ui};
use super::scene3d::OrbitCamera;
use super::{Nav, Panel, RunCommand};
use crate::policy::PolicyKind;
use crate::system::cargo::{INPUT_NAMES, STATE_NAMES};
use crate::table::{number, trajectory_table, Table};
use serde::{Deserialize, Serialize};

/// The label of the playback time: `"t = 1.23 s of 9.61 s"` (tests read it).
pub fn time_label(t_s: f64, end_s: f64) -> String {
    format!("t = {t_s:.2} s of {end_s:.2} s")
}

/// Where the plans' theta comes from.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Serialize, Deserialize)]
#[serde(rename_all = "kebab-case")]
pub enum ThetaSource {
    /// Learn here: each axial policy its own theta from `seed`.
    LearnHere,
    /// The Learner panel's current theta, for every policy.
    LearnerPanel,
}

/// The panel's settings; persisted between starts.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
#[serde(default)]
pub struct CargoSettings {
    /// The policies planned, in the order of [`PolicyKind::ALL`].
    pub policies: Vec<PolicyKind>,
    /// The start position (at rest, load hanging); SPEC: (-2, -2, 1), 3 m away.
    pub start_m: [f64; 3],
    /// Where theta comes from.
    pub source: ThetaSource,
    /// The learning seed when learning here.
    pub seed: u64,
    /// Playback speed, times real time.
    pub speed: f64,
    /// The 3-D view's camera.
    pub camera: OrbitCamera,
    /// Beyond the paper: noise and plant disturbances, applied live.
    pub disturbance: LiveDisturbance,
}

impl Default for CargoSettings {
    fn default() -> Self {
        Self {
            policies: PolicyKind::AXIAL.to_vec(),
            start_m: [-2.0, -2.0, 1.0],
            source: ThetaSource::LearnHere,
            seed: 1,
            speed: 1.0,
            camera: OrbitCamera::default(),
            disturbance: LiveDisturbance::default(),
        }
    }
}

impl CargoSettings {
    /// Why these settings cannot be used: no policy, a start the core
    /// refuses, a speed outside the slider's range or a camera that is not
    /// finite (a URL may give any of them).
    pub fn problem(&self) -> Option<String> {
        if self.policies.is_empty() {
            return Some("choose at least one policy".to_owned());
        }
        if self.start_m.iter().any(|v| !v.is_finite() || v.abs() > 1e4) {
            return Some("the start position must be finite and within 1e4 m".to_owned());
        }
        if !(0.1..=10.0).contains(&self.speed) {
            return Some(format!("speed must be in [0.1, 10], got {}", self.speed));
        }
        let c = &self.camera;
        let camera = [c.yaw_rad, c.pitch_rad, c.distance_m]
            .iter()
            .chain(&c.target_m)
            .all(|v| v.is_finite());
        if !camera || c.distance_m <= 0.0 {
            return Some("the camera must be finite, at a positive distance".to_owned());
        }
        None
    }
}

/// What the plans on screen were made from.
#[derive(Clone, Debug, PartialEq)]
struct PlanKey {
    policies: Vec<PolicyKind>,
    start_m: [f64; 3],
    source: ThetaSource,
    seed: u64,
    learned: Option<LearnedTheta>,
}

/// The Cargo delivery panel.
pub struct CargoPanel {
    settings: CargoSettings,
    shared: SharedTheta,
    runs: Option<CargoRuns>,
    key: Option<PlanKey>,
    error: Option<String>,
    t_s: f64,
    playing: bool,
    /// Why the disturbance settings were refused (shown until fixed).
    disturbance_error: Option<String>,
}

impl CargoPanel {
    /// A panel that can plan with the theta the Learner panel puts in `shared`.
    pub fn new(shared: SharedTheta) -> Self {
        Self {
            settings: CargoSettings::default(),
            shared,
            runs: None,
            key: None,
            error: None,
            t_s: 0.0,
            playing: false,
            disturbance_error: None,
        }
    }

    /// Flies the plans under the disturbance settings from the playback
    /// time on; a refusal is kept for display and changes nothing.
    fn apply_disturbance(&mut self) {
        let Some(runs) = &mut self.runs else {
            return;
        };
        self.disturbance_error = runs
            .set_disturbance(&self.settings.disturbance, self.t_s)
            .err();
        if self.disturbance_error.is_none() && !runs.is_finished() {
            self.playing = true;
        }
    }

    fn current_key(&self) -> PlanKey {
        let s = &self.settings;
        PlanKey {
            policies: PolicyKind::ALL
                .into_iter()
                .filter(|k| s.policies.contains(k))
                .collect(),
            start_m: s.start_m,
            source: s.source,
            seed: s.seed,
            learned: match s.source {
                ThetaSource::LearnerPanel => self.shared.borrow().learned.clone(),
                ThetaSource::LearnHere => None,
            },
        }
    }

    /// Starts new plans when the settings (or the Learner's theta, when
    /// planning with it) changed.
    fn sync(&mut self) {
        let requested = std::mem::take(&mut self.shared.borrow_mut().plan_requested);
        if requested {
            self.settings.source = ThetaSource::LearnerPanel;
        }
        let key = self.current_key();
        if self.key.as_ref() == Some(&key) {
            return;
        }
        let theta = match (key.source, &key.learned) {
            (ThetaSource::LearnHere, _) => Some(ThetaPlan::LearnEach { seed: key.seed }),
            (ThetaSource::LearnerPanel, Some(learned)) => {
                Some(ThetaPlan::Given(Box::new(learned.clone())))
            }
            (ThetaSource::LearnerPanel, None) => None,
        };
        let built = match theta {
            Some(theta) => CargoRuns::new(&key.policies, key.start_m, &theta, self.runs.take()),
            None => Err(
                "the Learner panel has no θ yet: open it and run or step it, or learn here".into(),
            ),
        };
        self.key = Some(key);
        self.t_s = 0.0;
        match built {
            Ok(runs) => {
                self.runs = Some(runs);
                self.error = None;
                self.playing = true;
                self.apply_disturbance();
            }
            Err(reason) => {
                self.runs = None;
                self.error = Some(reason);
                self.playing = false;
            }
        }
    }

    /// Pauses, or plays (from the start again when at the end).
    fn play_pause(&mut self) {
        if self.playing {
            self.playing = false;
        } else {
            let end = self.end_s();
            if self.t_s >= end && self.runs.as_ref().is_some_and(CargoRuns::is_finished) {
                self.t_s = 0.0;
            }
            self.playing = true;
        }
    }

    /// One step of playback: the time between a trajectory's first rows
    /// (the model's dt), in s.
    fn step_s(&self) -> f64 {
        self.runs
            .as_ref()
            .and_then(|runs| {
                runs.runs.iter().find_map(|r| {
                    let rows = &r.trajectory()?.rows;
                    Some(rows.get(1)?.t_s - rows.first()?.t_s)
                })
            })
            .filter(|dt| dt.is_finite() && *dt > 0.0)
            .unwrap_or(0.02)
    }

    /// The longest trajectory planned so far, in s.
    fn end_s(&self) -> f64 {
        self.runs.as_ref().map_or(0.0, |runs| {
            runs.runs
                .iter()
                .filter_map(|r| r.trajectory().map(|t| t.duration_s()))
                .fold(0.0, f64::max)
        })
    }

    fn playback_ui(&mut self, ui: &mut egui::Ui) {
        let end = self.end_s();
        ui.horizontal(|ui| {
            if ui
                .button("Rewind")
                .on_hover_text("back to the start")
                .clicked()
            {
                self.t_s = 0.0;
            }
            let label = if self.playing { "Pause" } else { "Play" };
            if ui.button(label).clicked() {
                self.play_pause();
            }
            let mut t = self.t_s;
            let slider = ui.add(
                egui::Slider::new(&mut t, 0.0..=end.max(0.02))
                    .show_value(false)
                    .text("time"),
            );
            if slider.changed() {
                self.t_s = t.min(end);
                self.playing = false;
            }
            ui.label(time_label(self.t_s, end));
        });
    }

    fn controls_inner_ui(&mut self, ui: &mut egui::Ui) {
        let s = &mut self.settings;
        ui.heading("Policies");
        // Teacher mode offers the paper's three axial policies only.
        let teacher = super::teacher::is_on(ui.ctx());
        let offered = PolicyKind::ALL
            .into_iter()
            .filter(|k| !teacher || k.is_axial());
        policy_checkboxes_ui(ui, offered, &mut s.policies);
        ui.separator();
        ui.heading("Start (m)");
        ui.small("the vehicle at rest, load hanging; the goal is the origin");
        let names = ["x", "y", "z"];
        for (name, v) in names.iter().zip(s.start_m.iter_mut()) {
            f64_field_ui(ui, name, v, 0.05);
        }
        let r: f64 = s.start_m.iter().map(|v| v * v).sum::<f64>().sqrt();
        if r.is_finite() {
            ui.small(format!("{r:.2} m from the goal (the paper: 3 m)"));
        }
        ui.separator();
        ui.heading("θ");
        ui.radio_value(
            &mut s.source,
            ThetaSource::LearnHere,
            "learn here (each axial policy its own)",
        );
        if s.source == ThetaSource::LearnHere {
            u64_field_ui(ui, "seed", &mut s.seed);
            ui.small(format!(
                "Algorithm 1 with the lab's default settings. Discrete, HOOT and HOO plan with the \
                 {} θ: one of their learning iterations would take longer than a frame.",
                BORROWED_FROM.label()
            ));
        }
        ui.radio_value(
            &mut s.source,
            ThetaSource::LearnerPanel,
            "the Learner panel's θ",
        );
        if s.source == ThetaSource::LearnerPanel {
            match &self.shared.borrow().learned {
                Some(l) => {
                    ui.small(l.describe());
                }
                None => {
                    ui.small("none yet");
                }
            }
        }
        ui.separator();
        if disturbance_ui(ui, &mut s.disturbance) {
            self.apply_disturbance();
        }
        ui.separator();
        let s = &mut self.settings;
        ui.heading("Playback");
        ui.add(
            egui::Slider::new(&mut s.speed, 0.1..=10.0)
                .logarithmic(true)
                .text("× real time"),
        );
        if ui.button("Reset view").clicked() {
            s.camera = OrbitCamera::default();
        }
        super::teacher::hidden_note_ui(ui);
    }

    fn warnings_ui(ui: &mut egui::Ui, runs: &CargoRuns) {
        for run in &runs.runs {
            if run.viable == Some(false) && !matches!(run.state, PlanState::Refused(_)) {
                ui.colored_label(
                    ui.visuals().warn_fg_color,
                    format!(
                        "Warning: {}: planned with a NON-VIABLE controller (a θ component ≥ 0, Theorem 3.2 does not hold)",
                        run.kind.label()
                    ),
                );
            }
            if let PlanState::Refused(reason) = &run.state {
                ui.colored_label(
                    ui.visuals().error_fg_color,
                    format!("{}: not planned: {reason}", run.kind.label()),
                );
            }
            if let PlanState::Done { metrics, .. } = &run.state {
                if metrics.diverged {
                    ui.colored_label(
                        ui.visuals().error_fg_color,
                        format!("{}: the trajectory diverged", run.kind.label()),
                    );
                }
            }
        }
    }
}

impl Panel for CargoPanel {
    fn name(&self) -> &'static str {
        "Cargo delivery"
    }

    fn id(&self) -> &'static str {
        "cargo"
    }

    fn logic(&mut self, ctx: &egui::Context) {
        self.sync();
        let mut working = false;
        if let Some(runs) = &mut self.runs {
            if !runs.is_finished() {
                runs.work(work_budget(ctx));
                working = true;
            }
        }
        if self.playing {
            let dt = f64::from(ctx.input(|i| i.stable_dt).min(0.25));
            let end = self.end_s();
            self.t_s = (self.t_s + dt * self.settings.speed).min(end);
            let finished = self.runs.as_ref().is_none_or(CargoRuns::is_finished);
            if finished && self.t_s >= end {
                self.playing = false;
            }
        }
        if working || self.playing {
            ctx.request_repaint();
        }
    }

    fn controls_ui(&mut self, ui: &mut egui::Ui) {
        self.controls_inner_ui(ui);
    }

    fn content_ui(&mut self, ui: &mut egui::Ui, _nav: &mut Nav<'_>) {
        self.sync();
        ui.heading("Swing-free cargo delivery (Sec. 4.2)");
        if let Some(reason) = &self.error {
            refusal_ui(ui, reason);
        }
        if let Some(reason) = &self.disturbance_error {
            refusal_ui(ui, &format!("disturbances not applied: {reason}"));
        } else if !self.settings.disturbance.is_none() {
            ui.small(
                "beyond the paper: flown under the disturbances set on the left (from the time they were set)",
            );
        }
        self.playback_ui(ui);
        if let Some(runs) = &self.runs {
            if let Some(progress) = runs.progress() {
                ui.label(progress);
            }
            Self::warnings_ui(ui, runs);
        }
        let plots_h = 170.0;
        let table_h = 24.0 * (self.settings.policies.len() as f32 + 3.0);
        let scene_h = (ui.available_height() - plots_h - table_h - 40.0).max(220.0);
        let (rect, response) = ui.allocate_exact_size(
            egui::vec2(ui.available_width(), scene_h),
            egui::Sense::drag(),
        );
        let shift = ui.input(|i| i.modifiers.shift);
        if shift && response.dragged() {
            // Shift-drag moves the start in its horizontal plane.
            let proj = self.settings.camera.projector(rect);
            let z = self.settings.start_m[2];
            let at = response.interact_pointer_pos();
            if let Some(p) = at.and_then(|s| proj.unproject_to_height(s, z)) {
                let round = |v: f64| (v * 100.0).round() / 100.0;
                self.settings.start_m = [round(p[0]), round(p[1]), z];
            }
        } else if self.settings.camera.handle_input(ui, &response) {
            ui.ctx().request_repaint();
        }
        let painter = ui.painter_at(rect);
        cargo_scene_ui(
            &painter,
            ui.visuals(),
            &self.settings.camera,
            self.runs.as_ref(),
            self.settings.start_m,
            self.t_s,
        );
        if let Some(runs) = &self.runs {
            metrics_table_ui(ui, runs);
            let plots = ui
                .scope(|ui| fig6_ui(ui, runs, self.t_s, plots_h))
                .response
                .rect;
            ui.horizontal_wrapped(|ui| {
                ui.weak("Export: trajectories");
                table_buttons_ui(ui, "cargo-trajectories", || trajectories_table(runs));
                ui.weak("metrics");
                table_buttons_ui(ui, "cargo-metrics", || metrics_table(runs));
                ui.weak("3-D view");
                png_button_ui(ui, "cargo-3d-view", rect);
                ui.weak("Fig. 6 plots");
                png_button_ui(ui, "cargo-fig6", plots);
            });
        }
    }

    fn save_settings(&self) -> Option<serde_json::Value> {
        serde_json::to_value(&self.settings).ok()
    }

    fn load_settings(&mut self, settings: serde_json::Value) -> Result<(), String> {
        self.settings = serde_json::from_value(settings).map_err(|e| e.to_string())?;
        self.key = None;
        Ok(())
    }

    fn default_settings(&self) -> Option<serde_json::Value> {
        serde_json::to_value(CargoSettings::default()).ok()
    }

    fn settings_problem(&self) -> Option<String> {
        self.settings.problem()
    }

    fn import_theta(&mut self, file: &serde_json::Value) -> Option<Result<String, String>> {
        Some(imported_theta(file).map(|learned| {
            let text = format!(
                "Planning with the imported θ = {:?} ({}, seed {}, {}) in place of the \
                 Learner panel's, until the Learner panel hands over a new one.",
                learned.theta,
                learned.policy.label(),
                learned.seed,
                if learned.viable {
                    "viable"
                } else {
                    "NOT viable"
                }
            );
            self.shared.borrow_mut().learned = Some(learned);
            self.settings.source = ThetaSource::LearnerPanel;
            text
        }))
    }

    fn run_command(&mut self, command: RunCommand) -> bool {
        match command {
            RunCommand::PauseResume => self.play_pause(),
            RunCommand::Step => {
                self.playing = false;
                self.t_s = (self.t_s + self.step_s()).min(self.end_s());
            }
            RunCommand::Reset => {
                self.playing = false;
                self.t_s = 0.0;
            }
        }
        true
    }
}

/// A learned theta from a file as `cafvi learn --json` writes it: `theta`
/// (four finite numbers, the basis order of the cargo task), and optionally
/// `policy`, `seed`, `iterations` and `status`. Viability is judged from
/// theta itself (Theorem 3.2), not taken from the file; the task is the
/// lab's default (the file does not give one).
pub fn imported_theta(file: &serde_json::Value) -> Result<LearnedTheta, String> {
    let theta: Vec<f64> = file
        .get("theta")
        .and_then(serde_json::Value::as_array)
        .ok_or("theta is not a list of numbers")?
        .iter()
        .map(|v| v.as_f64().filter(|x| x.is_finite()))
        .collect::<Option<_>>()
        .ok_or("theta is not a list of finite numbers")?;
    if theta.len() != 4 {
        return Err(format!(
            "theta has {} components; the cargo task's has 4 (|p|², |v|², |η|², |dη/dt|²)",
            theta.len()
        ));
    }
    let policy = match file.get("policy") {
        None => PolicyKind::ConvexSum,
        Some(p) => serde_json::from_value(p.clone()).map_err(|_| format!("unknown policy {p}"))?,
    };
    let diverged = file.get("status").and_then(serde_json::Value::as_str) == Some("diverged");
    let status = if diverged {
        crate::learn::LearnStatus::Diverged("the imported run diverged".to_owned())
    } else {
        crate::learn::LearnStatus::Converged
    };
    Ok(LearnedTheta {
        viable: !diverged && theta.iter().all(|t| *t < 0.0),
        theta,
        policy,
        seed: file
            .get("seed")
            .and_then(serde_json::Value::as_u64)
            .unwrap_or(0),
        iteration: file
            .get("iterations")
            .and_then(serde_json::Value::as_u64)
            .map_or(0, |n| n as usize),
        status,
        task: crate::task::cargo::CargoTaskParams::default(),
    })
}

/// Every planned trajectory, one after another, with a policy column first.
fn trajectories_table(runs: &CargoRuns) -> Table {
    let mut out: Option<Table> = None;
    for run in &runs.runs {
        let Some(trajectory) = run.trajectory() else {
            continue;
        };
        let part = trajectory_table(trajectory, &STATE_NAMES, &INPUT_NAMES);
        let out = out.get_or_insert_with(|| {
            let mut columns = vec!["policy".to_owned()];
            columns.extend(part.columns.iter().cloned());
            Table::new(&columns)
        });
        for row in part.rows {
            let mut cells = vec![run.kind.label().into()];
            cells.extend(row);
            out.push(cells);
        }
    }
    out.unwrap_or_else(|| Table::new(&["policy"]))
}

/// Table 3's metrics of the plans done, in the units shown on screen.
fn metrics_table(runs: &CargoRuns) -> Table {
    let mut table = Table::new(&[
        "policy",
        "theta_viable",
        "completed",
        "diverged",
        "t_s",
        "final_p_cm",
        "final_eta_deg",
        "max_eta_deg",
        "planning_ms",
    ]);
    for run in &runs.runs {
        if let PlanState::Done { metrics: m, .. } = &run.state {
            table.push(vec![
                run.kind.label().into(),
                run.viable.into(),
                m.completed.into(),
                m.diverged.into(),
                number(m.t_s),
                number(100.0 * m.final_p_m),
                number(m.final_eta_rad.to_degrees()),
                number(m.max_eta_rad.to_degrees()),
                number(1e3 * run.plan_s),
            ]);
        }
    }
    table
}

/// The live disturbance sliders (beyond the paper); true when one changed.
fn disturbance_ui(ui: &mut egui::Ui, d: &mut LiveDisturbance) -> bool {
    ui.heading("Disturbances");
    ui.small(
        "beyond the paper: applied from the playback time on, while the animation plays; θ stays the one learned on the noiseless 0.62 m model",
    );
    let mut changed = false;
    changed |= ui
        .add(
            egui::Slider::new(&mut d.process_noise, 0.0..=0.01)
                .logarithmic(true)
                .smallest_positive(1e-5)
                .text("process noise sd"),
        )
        .on_hover_text("Gaussian, per state component and 50 Hz step (m, m/s, rad, rad/s)")
        .changed();
    changed |= ui
        .add(egui::Slider::new(&mut d.gust_m_s2, 0.0..=2.0).text("gusts sd (m/s²)"))
        .on_hover_text("on the vehicle and on the load, drawn per step")
        .changed();
    ui.horizontal(|ui| {
        changed |= ui.checkbox(&mut d.lag_on, "actuator lag").changed();
        ui.add_enabled_ui(d.lag_on, |ui| {
            changed |= ui
                .add(
                    egui::Slider::new(&mut d.lag_s, 0.005..=0.5)
                        .logarithmic(true)
                        .text("s"),
                )
                .changed();
        });
    });
    changed |= ui
        .add(egui::Slider::new(&mut d.cable_length_m, 0.2..=2.0).text("plant cable (m)"))
        .on_hover_text("the model learned with 0.62 m")
        .changed();
    changed |= ui
        .add(egui::Slider::new(&mut d.input_bound_m_s2, 0.5..=6.0).text("plant input bound (m/s²)"))
        .on_hover_text("the commands saturate there; the model's box is 3 m/s²")
        .changed();
    changed |= ui
        .add(egui::Slider::new(&mut d.axis_samples, 3..=21).text("axis samples k under noise"))
        .on_hover_text("the axial policies fit a least-squares parabola to k samples per axis")
        .changed();
    if ui.button("No disturbances").clicked() {
        *d = LiveDisturbance::default();
        changed = true;
    }
    changed
}

/// Table 3's metrics for the runs shown (one trajectory per policy, not the
/// paper's means over 100 trials).
fn metrics_table_ui(ui: &mut egui::Ui, runs: &CargoRuns) {
    egui::Grid::new("cargo metrics")
        .striped(true)
        .spacing([14.0, 2.0])
        .show(ui, |ui| {
            for h in [
                "policy",
                "θ",
                "completed",
                "t (s)",
                "final |p| (cm)",
                "final |η| (°)",
                "max |η| (°)",
                "planning (ms)",
                "learning (s)",
            ] {
                ui.strong(h);
            }
            ui.end_row();
            for run in &runs.runs {
                policy_label_ui(ui, run.kind);
                let theta = match (run.viable, &run.origin) {
                    (None, _) => "learning…".to_owned(),
                    (Some(v), origin) => {
                        let from = match origin {
                            Some(ThetaOrigin::LearnedHere { policy, .. })
                                if *policy != run.kind =>
                            {
                                format!(" ({}'s)", policy.label())
                            }
                            Some(ThetaOrigin::LearnerPanel(_)) => " (Learner panel's)".to_owned(),
                            _ => String::new(),
                        };
                        format!("{}{from}", if v { "viable" } else { "NOT viable" })
                    }
                };
                let shown = if run.viable == Some(false) {
                    ui.colored_label(ui.visuals().warn_fg_color, theta)
                } else {
                    ui.label(theta)
                };
                if let Some(origin) = &run.origin {
                    shown.on_hover_text(origin.describe());
                }
                match &run.state {
                    PlanState::Done { metrics: m, .. } => {
                        ui.label(if m.completed {
                            "yes"
                        } else if m.diverged {
                            "no (diverged)"
                        } else {
                            "no (time cap)"
                        });
                        ui.label(format!("{:.2}", m.t_s));
                        ui.label(format!("{:.2}", 100.0 * m.final_p_m));
                        ui.label(format!("{:.2}", m.final_eta_rad.to_degrees()));
                        ui.label(format!("{:.2}", m.max_eta_rad.to_degrees()));
                        ui.label(format!("{:.2}", 1e3 * run.plan_s));
                    }
                    PlanState::Planning(_) => {
                        ui.label("planning…");
                    }
                    PlanState::Waiting => {
                        ui.label("waiting for θ");
                    }
                    PlanState::Refused(_) => {
                        ui.colored_label(ui.visuals().error_fg_color, "not planned");
                    }
                }
                if matches!(run.state, PlanState::Done { .. }) {
                    match runs.learn_s(run) {
                        Some(s) => ui.label(format!("{s:.2}")),
                        None => ui.label("–"),
                    };
                }
                ui.end_row();
            }
        });
}
