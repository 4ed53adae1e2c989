//! The Rendezvous panel (Sec. 4.3, Figs. 8-9): N aerial vehicles with loads
//! and M ground robots. Convex Sum learns theta live (Algorithm 1 within a
//! frame budget, [`TimedLearner`]); then Convex Sum, and Discrete and HOOT
//! where their grids stay within the experiment's sample limit, plan with
//! that theta ([`crate::experiment::rendezvous`]); the plans play in a top
//! view and a 3-D view ([`super::rendezvous_scene`]) with trails, the
//! meeting point and swing indicators, beside Fig. 9c's accumulated reward.
//! Changing N, M or the robots' acceleration limit re-learns. Beyond the
//! paper: process noise, wind gusts on every vehicle and load, a
//! first-order actuator lag, a cable length other than the one learned with
//! and robots slower or faster than the model ([`Disturbance`], flown by
//! [`RendezvousPlant`]) replan live from the playback time, with the
//! regression axis maximum under noise; the swing trace and the meeting
//! marker show the learned controller's response.

use super::fields::{refusal_ui, u64_field_ui};
use super::frame_stats::work_budget;
use super::palette::policy_color;
use super::rendezvous_scene::{rendezvous_scene_ui, top_view_ui};
use super::scene3d::OrbitCamera;
use super::timed_learner::TimedLearner;
use super::{Nav, Panel, RunCommand};
use crate::experiment::rendezvous::{fraction_along, RendezvousExperimentParams};
use crate::learn::Learner;
use crate::policy::{shown, PolicyError, PolicyKind};
use crate::system::cargo_plant::CargoDisturbance;
use crate::system::noise::NoiseModel;
use crate::system::rendezvous_plant::{RendezvousDisturbance, RendezvousPlant};
use crate::system::ControlAffine as _;
use crate::task::rendezvous::{accumulated_reward, RendezvousMetrics, RendezvousTask};
use crate::task::rollout::Rollout;
use crate::task::Task as _;
use egui_plot::{Legend, Line, MarkerShape, Plot, PlotPoints, Points, VLine};
use web_time::{Duration, Instant};

/// One policy's plan, stepped over frames.
pub struct Plan {
    /// The policy.
    pub kind: PolicyKind,
    /// The rollout (its trajectory so far).
    pub rollout: Rollout<RendezvousTask>,
    /// Planning time so far, in s.
    pub compute_s: f64,
}

/// Where the panel stands.
enum Stage {
    /// Learning theta with Convex Sum.
    Learning(Box<TimedLearner<RendezvousTask>>),
    /// Planning (or done planning) with the learned theta.
    Planned,
    /// The parameters were refused, or learning gave no viable theta.
    Stopped(String),
}

/// The disturbance sliders' ranges, also what a URL or a stored file may set.
const PROCESS_NOISE_RANGE: std::ops::RangeInclusive<f64> = 0.0..=0.01;
const ACCEL_SCALE_RANGE: std::ops::RangeInclusive<f64> = 0.25..=4.0;
const AXIS_SAMPLES_RANGE: std::ops::RangeInclusive<usize> = 3..=21;
const GUST_RANGE_M_S2: std::ops::RangeInclusive<f64> = 0.0..=2.0;
const LAG_RANGE_S: std::ops::RangeInclusive<f64> = 0.01..=0.5;
const CABLE_RANGE_M: std::ops::RangeInclusive<f64> = 0.2..=2.0;

/// `Some(why)` when `value` lies outside `range` (NaN included); the
/// numbers are [`shown`] short (`1e300`, not its 301 digits).
fn outside(what: &str, range: std::ops::RangeInclusive<f64>, value: f64) -> Option<String> {
    (!range.contains(&value)).then(|| {
        format!(
            "{what} must be in [{}, {}], got {}",
            shown(*range.start()),
            shown(*range.end()),
            shown(value)
        )
    })
}

/// Beyond the paper: what the plans fly through that learning did not see.
#[derive(Clone, Copy, Debug, PartialEq, serde::Serialize, serde::Deserialize)]
#[serde(default)]
struct Disturbance {
    /// Process noise, sd per state component and step (SI units).
    process_noise: f64,
    /// The robots' true acceleration limit as a multiple of the one learned with.
    robot_accel_scale: f64,
    /// Samples per axis for the regression axis maximum under noise.
    axis_samples: usize,
    /// Gust sd on every vehicle and its load, m/s^2.
    gust_m_s2: f64,
    /// Whether the vehicles' actuators lag.
    lag_on: bool,
    /// The lag's time constant, s.
    lag_s: f64,
    /// The plant's cable length, m (learned with the model's).
    cable_length_m: f64,
}

impl Default for Disturbance {
    fn default() -> Self {
        Self {
            process_noise: 0.0,
            robot_accel_scale: 1.0,
            axis_samples: 7,
            gust_m_s2: 0.0,
            lag_on: false,
            lag_s: 0.05,
            cable_length_m: crate::system::cargo::CargoParams::default().cable_length_m,
        }
    }
}

impl Disturbance {
    /// Why not, for values a URL or a stored file gave beyond the sliders.
    fn problem(&self) -> Option<String> {
        outside("process noise", PROCESS_NOISE_RANGE, self.process_noise)
            .or_else(|| {
                outside(
                    "the robots' true accel (x learned)",
                    ACCEL_SCALE_RANGE,
                    self.robot_accel_scale,
                )
            })
            .or_else(|| {
                let (low, high) = (*AXIS_SAMPLES_RANGE.start(), *AXIS_SAMPLES_RANGE.end());
                outside(
                    "axis samples k",
                    low as f64..=high as f64,
                    self.axis_samples as f64,
                )
            })
            .or_else(|| outside("the gust sd (m/s^2)", GUST_RANGE_M_S2, self.gust_m_s2))
            .or_else(|| outside("the actuator lag (s)", LAG_RANGE_S, self.lag_s))
            .or_else(|| {
                outside(
                    "the plant's cable length (m)",
                    CABLE_RANGE_M,
                    self.cable_length_m,
                )
            })
    }

    /// The plant's disturbance against the model of constants `model`.
    fn plant(&self, model: &crate::system::rendezvous::RendezvousParams) -> RendezvousDisturbance {
        let cable = self.cable_length_m;
        RendezvousDisturbance {
            vehicle: CargoDisturbance {
                cable_length_m: (cable != model.vehicle.cable_length_m).then_some(cable),
                actuator_lag_s: self.lag_on.then_some(self.lag_s),
                ..CargoDisturbance::gusts(self.gust_m_s2)
            },
            robot_accel_scale: self.robot_accel_scale,
        }
    }
}

/// The panel's settings as kept between starts and in the URL hash
/// (`#rendezvous?vehicles=2&robots=1`).
#[derive(Clone, Debug, PartialEq, serde::Serialize, serde::Deserialize)]
#[serde(default)]
struct RendezvousSettings {
    vehicles: usize,
    robots: usize,
    robot_accel_m_s2: f64,
    seed: u64,
    include_grids: bool,
    disturbance: Disturbance,
}

impl Default for RendezvousSettings {
    fn default() -> Self {
        Self {
            vehicles: 1,
            robots: 1,
            robot_accel_m_s2: 1.0,
            seed: 0,
            include_grids: false,
            disturbance: Disturbance::default(),
        }
    }
}

/// The Rendezvous panel.
pub struct RendezvousPanel {
    vehicles: usize,
    robots: usize,
    robot_accel_m_s2: f64,
    seed: u64,
    include_grids: bool,
    disturbance: Disturbance,
    params: RendezvousExperimentParams,
    task: Option<RendezvousTask>,
    stage: Stage,
    theta: Vec<f64>,
    learning_s: f64,
    plans: Vec<Plan>,
    skipped: Vec<String>,
    playing: bool,
    t_s: f64,
    camera: OrbitCamera,
}

impl Default for RendezvousPanel {
    fn default() -> Self {
        let mut panel = Self {
            vehicles: 1,
            robots: 1,
            robot_accel_m_s2: 1.0,
            seed: 0,
            include_grids: false,
            disturbance: Disturbance::default(),
            params: RendezvousExperimentParams::default(),
            task: None,
            stage: Stage::Stopped(String::new()),
            theta: Vec::new(),
            learning_s: 0.0,
            plans: Vec::new(),
            skipped: Vec::new(),
            playing: true,
            t_s: 0.0,
            camera: OrbitCamera {
                target_m: [0.0, 0.0, 0.3],
                distance_m: 8.0,
                ..OrbitCamera::default()
            },
        };
        panel.restart();
        panel
    }
}

impl RendezvousPanel {
    /// Learns afresh with the current N, M, limits and seed.
    fn restart(&mut self) {
        let mut params = RendezvousExperimentParams::default();
        params.task.model.vehicles = self.vehicles;
        params.task.model.robots = self.robots;
        params.task.model.robot_input_bound_m_s2 = self.robot_accel_m_s2;
        self.plans.clear();
        self.skipped.clear();
        self.theta.clear();
        self.t_s = 0.0;
        self.learning_s = 0.0;
        let started = params.task().and_then(|task| {
            let learner = Learner::new(
                task.clone(),
                params.policy(PolicyKind::ConvexSum),
                params.learn.clone(),
                self.seed,
            )?;
            Ok((task, learner))
        });
        self.params = params;
        match started {
            Ok((task, learner)) => {
                self.task = Some(task);
                self.stage = Stage::Learning(Box::new(TimedLearner::new(learner)));
            }
            Err(e) => {
                self.task = None;
                self.stage = Stage::Stopped(e.0);
            }
        }
    }

    /// Starts the plans once theta is learned.
    fn start_plans(&mut self, theta: Vec<f64>) {
        if self.task.is_none() {
            return;
        }
        self.theta = theta;
        self.plans.clear();
        self.skipped.clear();
        self.t_s = 0.0;
        for kind in [
            PolicyKind::ConvexSum,
            PolicyKind::Hoot,
            PolicyKind::Discrete,
        ] {
            if kind != PolicyKind::ConvexSum && !self.include_grids {
                continue;
            }
            if let Some(reason) = self.params.skip_reason(kind) {
                self.skipped.push(reason);
                continue;
            }
            match self.rollout(kind, None) {
                Ok(rollout) => self.plans.push(Plan {
                    kind,
                    rollout,
                    compute_s: 0.0,
                }),
                Err(e) => self.skipped.push(format!("{}: {}", kind.label(), e.0)),
            }
        }
        self.stage = Stage::Planned;
    }

    /// A rollout of `kind` with the learned theta through the disturbances,
    /// from the start or continuing the first `rows` of `previous`.
    fn rollout(
        &self,
        kind: PolicyKind,
        previous: Option<(&crate::task::rollout::Trajectory, usize)>,
    ) -> Result<Rollout<RendezvousTask>, PolicyError> {
        let task = self
            .task
            .as_ref()
            .ok_or_else(|| PolicyError("no task".into()))?;
        let d = self.disturbance;
        let d_x = task.system().state_dim();
        let noise = NoiseModel::uniform(d_x, d.process_noise, 0.0);
        let mut policy = self.params.policy(kind);
        if d.process_noise > 0.0 {
            policy.params.axis_samples = d.axis_samples;
            policy.params.axis_sample_weights = noise.axis_sample_weights(d.axis_samples);
        }
        let mut rollout = Rollout::new(
            task.clone(),
            policy,
            self.theta.clone(),
            task.start_state(),
            self.params.rollout.clone(),
            self.seed,
        )?;
        rollout.set_noise(noise, self.seed)?;
        let model = &self.params.task.model;
        let plant = d.plant(model);
        if !plant.is_none() {
            rollout.set_plant(Some(Box::new(RendezvousPlant::new(model, &plant)?)));
        }
        if let Some((trajectory, rows)) = previous {
            rollout.resume_from(trajectory, rows)?;
        }
        Ok(rollout)
    }

    /// The disturbances changed: every plan continues from the playback
    /// time through the new ones (what was flown so far is kept).
    fn replan_disturbed(&mut self) {
        if !matches!(self.stage, Stage::Planned) {
            return;
        }
        let dt_s = self.task.as_ref().map_or(0.02, |t| t.system().dt_s());
        let rows = (self.t_s / dt_s).floor() as usize + 1;
        let mut plans = std::mem::take(&mut self.plans);
        for plan in &mut plans {
            match self.rollout(plan.kind, Some((plan.rollout.trajectory(), rows))) {
                Ok(rollout) => plan.rollout = rollout,
                Err(e) => {
                    self.stage = Stage::Stopped(format!("{}: {}", plan.kind.label(), e.0));
                    return;
                }
            }
        }
        self.plans = plans;
    }

    /// The plans (for tests).
    pub fn plans(&self) -> &[Plan] {
        &self.plans
    }

    /// The longest trajectory so far, in s.
    fn duration_s(&self) -> f64 {
        self.plans
            .iter()
            .map(|p| p.rollout.trajectory().duration_s())
            .fold(0.0, f64::max)
    }

    /// Learns, then plans, for about `budget`; returns whether work is left.
    fn work(&mut self, budget: Duration) -> bool {
        let start = Instant::now();
        match &mut self.stage {
            Stage::Learning(learner) => {
                learner.work(budget, usize::MAX);
                self.learning_s = learner.compute_s;
                if learner.learner.is_finished() {
                    let outcome = learner.learner.outcome();
                    if outcome.viable {
                        self.start_plans(outcome.theta);
                    } else {
                        self.stage = Stage::Stopped(format!(
                            "Convex Sum learned a theta that is not viable ({:?}); not planned with",
                            outcome.theta
                        ));
                    }
                }
                true
            }
            Stage::Planned => {
                let mut busy = false;
                // Convex Sum first: it shows while the baselines still plan.
                for plan in &mut self.plans {
                    while !plan.rollout.is_finished() && start.elapsed() < budget {
                        let t0 = Instant::now();
                        plan.rollout.step();
                        plan.compute_s += t0.elapsed().as_secs_f64();
                    }
                    busy |= !plan.rollout.is_finished();
                }
                busy
            }
            Stage::Stopped(_) => false,
        }
    }

    fn status_ui(&self, ui: &mut egui::Ui) {
        match &self.stage {
            Stage::Learning(l) => {
                ui.label(format!(
                    "Learning with Convex Sum: iteration {} / {}",
                    l.learner.iteration(),
                    self.params.learn.max_iterations
                ));
            }
            Stage::Planned => {
                ui.label(format!(
                    "Learned in {:.2} s: theta = [{}] (viable)",
                    self.learning_s,
                    self.theta
                        .iter()
                        .map(|t| format!("{t:.3}"))
                        .collect::<Vec<_>>()
                        .join(", ")
                ));
            }
            Stage::Stopped(reason) if !reason.is_empty() => refusal_ui(ui, reason),
            Stage::Stopped(_) => {}
        }
    }

    fn results_ui(&self, ui: &mut egui::Ui) {
        let Some(task) = &self.task else { return };
        let starts = &self.params.task.starts;
        for plan in &self.plans {
            let m = RendezvousMetrics::of(task, plan.rollout.trajectory());
            let state = if !plan.rollout.is_finished() {
                format!("planning, {:.2} s so far", m.t_s)
            } else if m.completed {
                let f = fraction_along(starts.vehicle_m, starts.robot_m, m.meeting_point_m);
                format!(
                    "met after {:.2} s at ({:.2}, {:.2}, {:.2}) m, {:.2} of the way to the robots",
                    m.t_s, m.meeting_point_m[0], m.meeting_point_m[1], m.meeting_point_m[2], f
                )
            } else {
                format!("did not meet in {:.2} s", m.t_s)
            };
            ui.colored_label(
                policy_color(plan.kind),
                format!(
                    "{}: {state}; computed in {:.3} s; max swing {:.1} deg, {:.1} deg at the end",
                    plan.kind.label(),
                    plan.compute_s,
                    m.max_eta_rad.to_degrees(),
                    plan.rollout
                        .trajectory()
                        .rows
                        .last()
                        .map_or(0.0, |r| task.max_swing_rad(&r.x).to_degrees())
                ),
            );
        }
        for reason in &self.skipped {
            ui.label(format!("Skipped: {reason}"));
        }
    }

    /// The swing trace: the largest load swing `|eta|` of any vehicle over
    /// time per plan, the playback time, and where the agents met.
    fn swing_plot_ui(&self, ui: &mut egui::Ui) {
        let Some(task) = &self.task else { return };
        let weak = ui.visuals().weak_text_color();
        Plot::new("rendezvous_swing")
            .height(180.0)
            // Base 5: swings of a few degrees get labels at 0, 5, 10.
            .y_grid_spacer(egui_plot::log_grid_spacer(5))
            .legend(Legend::default())
            .x_axis_label("t (s)")
            .y_axis_label("largest load swing |eta| (deg)")
            .show(ui, |plot| {
                for plan in &self.plans {
                    let trajectory = plan.rollout.trajectory();
                    let colour = policy_color(plan.kind);
                    let swing = |r: &crate::task::rollout::TrajectoryRow| {
                        [r.t_s, task.max_swing_rad(&r.x).to_degrees()]
                    };
                    let points: PlotPoints = trajectory.rows.iter().map(swing).collect();
                    plot.line(Line::new(plan.kind.label(), points).color(colour));
                    if let (true, Some(last)) = (trajectory.completed(), trajectory.rows.last()) {
                        plot.points(
                            Points::new(format!("{} met", plan.kind.label()), vec![swing(last)])
                                .shape(MarkerShape::Asterisk)
                                .radius(9.0)
                                .color(colour),
                        );
                    }
                }
                plot.vline(VLine::new("", self.t_s).color(weak));
            });
    }

    fn reward_plot_ui(&self, ui: &mut egui::Ui) {
        let Some(task) = &self.task else { return };
        Plot::new("rendezvous_reward")
            .height(180.0)
            .legend(Legend::default())
            .x_axis_label("t (s)")
            .y_axis_label("accumulated |reward| (Fig. 9c)")
            .show(ui, |plot| {
                for plan in &self.plans {
                    let trajectory = plan.rollout.trajectory();
                    let acc = accumulated_reward(task, trajectory);
                    let points: PlotPoints = trajectory
                        .rows
                        .iter()
                        .zip(&acc)
                        .map(|(r, a)| [r.t_s, *a])
                        .collect();
                    plot.line(Line::new(plan.kind.label(), points).color(policy_color(plan.kind)));
                }
            });
    }
}

impl Panel for RendezvousPanel {
    fn name(&self) -> &'static str {
        "Rendezvous"
    }

    fn id(&self) -> &'static str {
        "rendezvous"
    }

    fn logic(&mut self, ctx: &egui::Context) {
        let busy = self.work(work_budget(ctx));
        let duration = self.duration_s();
        if self.playing && duration > 0.0 {
            let dt = f64::from(ctx.input(|i| i.stable_dt)).min(0.1);
            self.t_s = (self.t_s + dt).min(duration);
        }
        if busy || (self.playing && self.t_s < duration) {
            ctx.request_repaint_after(std::time::Duration::from_millis(1));
        }
    }

    fn controls_ui(&mut self, ui: &mut egui::Ui) {
        ui.heading("Rendezvous (Sec. 4.3)");
        let mut changed = false;
        changed |= ui
            .add(egui::Slider::new(&mut self.vehicles, 0..=12).text("aerial vehicles N"))
            .changed();
        changed |= ui
            .add(egui::Slider::new(&mut self.robots, 0..=8).text("ground robots M"))
            .changed();
        changed |= ui
            .add(
                egui::Slider::new(&mut self.robot_accel_m_s2, 0.0..=4.0)
                    .text("robot accel limit (m/s^2)"),
            )
            .changed();
        changed |= u64_field_ui(ui, "seed", &mut self.seed);
        let grids = ui
            .checkbox(&mut self.include_grids, "Also plan HOOT and Discrete")
            .on_hover_text(
                "With Convex Sum's theta. At d_u = 5 one of their decisions takes \
                 about 0.4 million samples, longer than a frame: the lab slows while they plan.",
            )
            .changed();
        if grids && !changed && matches!(self.stage, Stage::Planned) {
            self.start_plans(self.theta.clone());
        }
        let m = &self.params.task.model;
        ui.label(format!(
            "d_x = {}, d_u = {} (vehicle limit {} m/s^2)",
            m.state_dim(),
            m.input_dim(),
            m.vehicle.input_bound_m_s2
        ));
        if changed {
            self.restart();
        }
        if disturbance_ui(ui, &mut self.disturbance) {
            self.replan_disturbed();
        }
        ui.horizontal(|ui| {
            if ui.button("Re-learn").clicked() {
                self.restart();
            }
            let label = if self.playing { "Pause" } else { "Play" };
            if ui.button(label).clicked() {
                if !self.playing && self.t_s >= self.duration_s() {
                    self.t_s = 0.0;
                }
                self.playing = !self.playing;
            }
        });
        let duration = self.duration_s();
        ui.label(format!("t = {:.2} s of {duration:.2} s", self.t_s));
        ui.add(egui::Slider::new(&mut self.t_s, 0.0..=duration.max(0.01)).text("t (s)"));
        self.status_ui(ui);
    }

    fn save_settings(&self) -> Option<serde_json::Value> {
        serde_json::to_value(RendezvousSettings {
            vehicles: self.vehicles,
            robots: self.robots,
            robot_accel_m_s2: self.robot_accel_m_s2,
            seed: self.seed,
            include_grids: self.include_grids,
            disturbance: self.disturbance,
        })
        .ok()
    }

    fn load_settings(&mut self, settings: serde_json::Value) -> Result<(), String> {
        let s: RendezvousSettings = serde_json::from_value(settings).map_err(|e| e.to_string())?;
        self.include_grids = s.include_grids;
        let disturbed = self.disturbance != s.disturbance;
        self.disturbance = s.disturbance;
        let changed = (self.vehicles, self.robots, self.robot_accel_m_s2, self.seed)
            != (s.vehicles, s.robots, s.robot_accel_m_s2, s.seed);
        self.vehicles = s.vehicles;
        self.robots = s.robots;
        self.robot_accel_m_s2 = s.robot_accel_m_s2;
        self.seed = s.seed;
        if changed {
            self.restart();
        } else if disturbed {
            self.replan_disturbed();
        }
        Ok(())
    }

    fn default_settings(&self) -> Option<serde_json::Value> {
        serde_json::to_value(RendezvousSettings::default()).ok()
    }

    /// The sliders' ranges (a URL or a stored file may give any number).
    fn settings_problem(&self) -> Option<String> {
        if self.vehicles > 12 || self.robots > 8 {
            return Some(format!(
                "N must be in [0, 12] and M in [0, 8], got N = {}, M = {}",
                self.vehicles, self.robots
            ));
        }
        if !(0.0..=4.0).contains(&self.robot_accel_m_s2) {
            return Some(format!(
                "the robot accel limit must be in [0, 4] m/s^2, got {}",
                shown(self.robot_accel_m_s2)
            ));
        }
        self.disturbance.problem()
    }

    fn run_command(&mut self, command: RunCommand) -> bool {
        match command {
            RunCommand::PauseResume => {
                if !self.playing && self.t_s >= self.duration_s() {
                    self.t_s = 0.0;
                }
                self.playing = !self.playing;
            }
            RunCommand::Step => {
                self.playing = false;
                // One model step.
                let dt_s = self.task.as_ref().map_or(0.05, |task| {
                    use crate::system::ControlAffine as _;
                    use crate::task::Task as _;
                    task.system().dt_s()
                });
                self.t_s = (self.t_s + dt_s).min(self.duration_s());
            }
            RunCommand::Reset => self.restart(),
        }
        true
    }

    fn content_ui(&mut self, ui: &mut egui::Ui, _nav: &mut Nav<'_>) {
        self.results_ui(ui);
        let Some(task) = self.task.clone() else {
            return;
        };
        let plans = &self.plans;
        ui.columns(2, |cols| {
            cols[0].label("Top view (x, y): vehicles solid, robots dashed");
            top_view_ui(&mut cols[0], &task, plans, self.t_s);
            cols[1].label("3-D view (drag to orbit, scroll to zoom)");
            rendezvous_scene_ui(&mut cols[1], &task, plans, self.t_s, &mut self.camera);
        });
        ui.columns(2, |cols| {
            self.reward_plot_ui(&mut cols[0]);
            self.swing_plot_ui(&mut cols[1]);
        });
    }
}

/// The disturbance sliders; returns whether one changed.
fn disturbance_ui(ui: &mut egui::Ui, d: &mut Disturbance) -> bool {
    ui.separator();
    ui.strong("Disturbances (beyond the paper)");
    ui.small("applied from the playback time on; theta stays the one learned without them");
    let mut changed = false;
    changed |= ui
        .add(
            egui::Slider::new(&mut d.process_noise, PROCESS_NOISE_RANGE)
                .logarithmic(true)
                .text("process noise sd"),
        )
        .changed();
    changed |= ui
        .add(
            egui::Slider::new(&mut d.robot_accel_scale, ACCEL_SCALE_RANGE)
                .logarithmic(true)
                .text("robots' true accel (x learned)"),
        )
        .changed();
    changed |= ui
        .add(
            egui::Slider::new(&mut d.axis_samples, AXIS_SAMPLES_RANGE)
                .text("axis samples k under noise"),
        )
        .changed();
    changed |= ui
        .add(egui::Slider::new(&mut d.gust_m_s2, GUST_RANGE_M_S2).text("gust sd (m/s^2)"))
        .on_hover_text("Wind gusts on every vehicle and its load, drawn per 50 Hz step")
        .changed();
    ui.horizontal(|ui| {
        changed |= ui.checkbox(&mut d.lag_on, "actuator lag").changed();
        changed |= ui
            .add_enabled(
                d.lag_on,
                egui::Slider::new(&mut d.lag_s, LAG_RANGE_S)
                    .logarithmic(true)
                    .text("lag tau (s)"),
            )
            .changed();
    });
    changed |= ui
        .add(
            egui::Slider::new(&mut d.cable_length_m, CABLE_RANGE_M).text(format!(
                "plant cable (m), learned {}",
                crate::system::cargo::CargoParams::default().cable_length_m
            )),
        )
        .changed();
    if ui.button("No disturbances").clicked() {
        *d = Disturbance::default();
        changed = true;
    }
    changed
}
