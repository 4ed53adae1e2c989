//! The rendezvous task of Sec. 4.3 (SPEC section 5) for `N` aerial vehicles
//! and `M` ground robots, on [`crate::system::rendezvous`].
//!
//! Features (eq. 6), for any `N, M` (agents `a` = vehicles then robots):
//! `F = [sum_{a<b} |p_a - p_b|^2, sum_i |v_Qi|^2, sum_i |eta_i|^2,
//! sum_i |eta_dot_i|^2, sum_j |v_Gj|^2]`. For `N = M = 1` this is SPEC's
//! `[|p_Q - p_G|^2, |v_Q|^2, |eta|^2, |eta_dot|^2, |v_G|^2]`; the pairwise
//! sum is zero exactly when every agent is at one point.
//!
//! Reward: `rho = -c1 sum_{a<b} |p_a - p_b|^2 - c2 sum |eta_i|^2` (SPEC's
//! `-|p_Q - p_G|^2 - c2 |eta|^2`) `- cv sum |v_Qi|^2 - cw sum |eta_dot_i|^2
//! - cg sum |v_Gj|^2` (the last three beyond SPEC, 0 gives SPEC's reward;
//! `cv` and `cg` scaled by `d_u / 5` unless turned off).
//!
//! Done (the goal set): every pair of agents within `distance_m`, every
//! speed at most `speed_m_s`, every `|eta_i|` at most `swing_rad`.

use super::cargo::SamplingBox;
use super::rollout::Trajectory;
use super::{StateBox, Task};
use crate::policy::PolicyError;
use crate::system::cargo::check_positive;
use crate::system::rendezvous::{Layout, RendezvousParams, RendezvousSystem};
use crate::value::{Feature, QuadraticBasis, Row};
use serde::{Deserialize, Serialize};

/// Offsets inside a vehicle's block (the cargo layout).
const V_VELOCITY: usize = 3;
const V_SWING: usize = 6;
const V_SWING_RATE: usize = 8;
/// Offset of a robot's velocity inside its block.
const G_VELOCITY: usize = 3;

/// The reward's weights (see the module documentation).
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
#[serde(default)]
pub struct RendezvousWeights {
    /// `c1`, the pairwise distances (SPEC: 1).
    pub distance: f64,
    /// `c2`, the load swing.
    pub swing: f64,
    /// `cv`, the vehicles' velocities (beyond SPEC).
    pub vehicle_velocity: f64,
    /// `cw`, the swing rates (beyond SPEC).
    pub swing_rate: f64,
    /// `cg`, the robots' velocities (beyond SPEC).
    pub robot_velocity: f64,
    /// Scale `cv` and `cg` by `d_u / 5` (they are given for the paper's
    /// `d_u = 5`). Convex Sum moves each axis by `1 / d_u` of its maximum,
    /// so with many agents the velocity weights that keep `theta_v`
    /// negative must grow with `d_u` (REPRODUCTION.md, "Rendezvous").
    pub scale_velocity_with_d_u: bool,
}

impl Default for RendezvousWeights {
    fn default() -> Self {
        Self::reproduction()
    }
}

impl RendezvousWeights {
    /// Our default (REPRODUCTION.md, "Rendezvous"): the cargo task's
    /// reproduction weights carried over, c = (1, 3, 0.02, 0.03, 0.02),
    /// velocity weights scaled with `d_u`.
    pub fn reproduction() -> Self {
        Self {
            distance: 1.0,
            swing: 3.0,
            vehicle_velocity: 0.02,
            swing_rate: 0.03,
            robot_velocity: 0.02,
            scale_velocity_with_d_u: true,
        }
    }

    /// SPEC's reward alone, `-|p_Q - p_G|^2 - c2 |eta|^2`, with `c2 = 3`.
    pub fn spec_terms() -> Self {
        Self {
            distance: 1.0,
            swing: 3.0,
            vehicle_velocity: 0.0,
            swing_rate: 0.0,
            robot_velocity: 0.0,
            scale_velocity_with_d_u: true,
        }
    }

    /// The factor on `cv` and `cg` at input dimension `d_u`.
    pub fn velocity_scale(&self, d_u: usize) -> f64 {
        if self.scale_velocity_with_d_u {
            d_u as f64 / 5.0
        } else {
            1.0
        }
    }

    /// The weights in order `(c1, c2, cv, cw, cg)`.
    pub fn as_array(&self) -> [f64; 5] {
        [
            self.distance,
            self.swing,
            self.vehicle_velocity,
            self.swing_rate,
            self.robot_velocity,
        ]
    }

    /// Every weight finite, in `[0, 1e6]`.
    pub fn validate(&self) -> Result<(), PolicyError> {
        let names = [
            "distance",
            "swing",
            "vehicle_velocity",
            "swing_rate",
            "robot_velocity",
        ];
        for (name, w) in names.iter().zip(self.as_array()) {
            if !w.is_finite() || !(0.0..=1e6).contains(&w) {
                return Err(PolicyError(format!(
                    "reward weight {name} must be in [0, 1e6], got {w}"
                )));
            }
        }
        Ok(())
    }
}

/// The meeting (done) rule of SPEC section 5.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
#[serde(default)]
pub struct MeetingSet {
    /// Largest distance between any two agents (SPEC: 0.05 m).
    pub distance_m: f64,
    /// Largest speed of any agent (SPEC: 0.05 m/s).
    pub speed_m_s: f64,
    /// Largest `|eta|` of any load (SPEC: 1 deg).
    pub swing_rad: f64,
}

impl Default for MeetingSet {
    fn default() -> Self {
        Self {
            distance_m: 0.05,
            speed_m_s: 0.05,
            swing_rad: 1f64.to_radians(),
        }
    }
}

/// Where the agents start, at rest with loads hanging (SPEC: `p_Q =
/// (-2, -2, 1)`, `p_G = (2, 2, 0)`). With several of a kind, they sit on a
/// horizontal circle of `spread_m` about that kind's start.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
#[serde(default)]
pub struct RendezvousStarts {
    /// The vehicles' start (centre).
    pub vehicle_m: [f64; 3],
    /// The robots' start (centre); its z is the robots' fixed height.
    pub robot_m: [f64; 3],
    /// The circle's radius when a kind has several agents.
    pub spread_m: f64,
}

impl Default for RendezvousStarts {
    fn default() -> Self {
        Self {
            vehicle_m: [-2.0, -2.0, 1.0],
            robot_m: [2.0, 2.0, 0.0],
            spread_m: 1.0,
        }
    }
}

impl RendezvousStarts {
    /// Finite, within 1e4 m.
    pub fn validate(&self) -> Result<(), PolicyError> {
        let all = self.vehicle_m.iter().chain(&self.robot_m);
        if all.clone().any(|v| !v.is_finite() || v.abs() > 1e4) {
            return Err(PolicyError(
                "rendezvous starts must be finite and within 1e4 m".into(),
            ));
        }
        if !self.spread_m.is_finite() || !(0.0..=1e4).contains(&self.spread_m) {
            return Err(PolicyError(format!(
                "the start spread must be in [0, 1e4] m, got {}",
                self.spread_m
            )));
        }
        Ok(())
    }

    /// The start state for `layout`: at rest, loads hanging.
    pub fn state(&self, layout: Layout) -> Vec<f64> {
        let on_circle = |centre: [f64; 3], count: usize, k: usize| {
            if count <= 1 {
                return centre;
            }
            let angle = std::f64::consts::TAU * k as f64 / count as f64;
            [
                centre[0] + self.spread_m * angle.cos(),
                centre[1] + self.spread_m * angle.sin(),
                centre[2],
            ]
        };
        let mut x = vec![0.0; layout.state_dim()];
        for i in 0..layout.vehicles {
            let a = layout.vehicle(i);
            x[a..a + 3].copy_from_slice(&on_circle(self.vehicle_m, layout.vehicles, i));
        }
        for j in 0..layout.robots {
            let a = layout.robot(j);
            x[a..a + 3].copy_from_slice(&on_circle(self.robot_m, layout.robots, j));
        }
        x
    }
}

/// Everything that defines the rendezvous task; serde, with our defaults.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize, Default)]
#[serde(default)]
pub struct RendezvousTaskParams {
    /// The model (N, M, the load model, the robots' limits).
    pub model: RendezvousParams,
    /// The reward's weights.
    pub reward: RendezvousWeights,
    /// The done rule.
    pub goal: MeetingSet,
    /// The sampling box's half-widths (the cargo task's; a robot's x, y and
    /// velocity take the position and velocity widths, its z and v_z are
    /// held at its start height and 0).
    pub sampling: SamplingBox,
    /// The starts.
    pub starts: RendezvousStarts,
}

impl RendezvousTaskParams {
    /// Checks every field.
    pub fn validate(&self) -> Result<(), PolicyError> {
        self.model.validate()?;
        self.reward.validate()?;
        let g = &self.goal;
        check_positive("goal distance_m", g.distance_m, 1e3)?;
        check_positive("goal speed_m_s", g.speed_m_s, 1e3)?;
        check_positive("goal swing_rad", g.swing_rad, 1e3)?;
        self.sampling.validate()?;
        self.starts.validate()
    }

    /// The layout these parameters define.
    pub fn layout(&self) -> Layout {
        Layout {
            vehicles: self.model.vehicles,
            robots: self.model.robots,
        }
    }
}

/// The rendezvous task.
#[derive(Clone, Debug, PartialEq)]
pub struct RendezvousTask {
    params: RendezvousTaskParams,
    system: RendezvousSystem,
    basis: QuadraticBasis,
    sampling_box: StateBox,
}

/// The rows `e_{a+k}` of the blocks `[a + range]` for each block start `a`.
fn unit_rows(starts: impl Iterator<Item = usize>, range: std::ops::Range<usize>) -> Vec<Row> {
    starts
        .flat_map(|a| range.clone().map(move |k| vec![(a + k, 1.0)]))
        .collect()
}

/// The basis `F` of the module documentation.
fn rendezvous_basis(layout: Layout) -> QuadraticBasis {
    let n = layout.agents();
    let mut pairs = Vec::with_capacity(3 * n * (n.saturating_sub(1)) / 2);
    for a in 0..n {
        for b in a + 1..n {
            let (pa, pb) = (layout.position(a), layout.position(b));
            pairs.extend((0..3).map(|k| vec![(pa + k, 1.0), (pb + k, -1.0)]));
        }
    }
    let paper = layout.vehicles == 1 && layout.robots == 1;
    let name = |single: &str, many: &str| if paper { single } else { many }.to_string();
    let vehicles = || (0..layout.vehicles).map(|i| layout.vehicle(i));
    let features = vec![
        Feature {
            name: name("|p_Q - p_G|^2", "sum |p_a - p_b|^2"),
            rows: pairs,
        },
        Feature {
            name: name("|v_Q|^2", "sum |v_Q|^2"),
            rows: unit_rows(vehicles(), V_VELOCITY..V_VELOCITY + 3),
        },
        Feature {
            name: name("|eta|^2", "sum |eta|^2"),
            rows: unit_rows(vehicles(), V_SWING..V_SWING + 2),
        },
        Feature {
            name: name("|eta_dot|^2", "sum |eta_dot|^2"),
            rows: unit_rows(vehicles(), V_SWING_RATE..V_SWING_RATE + 2),
        },
        Feature {
            name: name("|v_G|^2", "sum |v_G|^2"),
            rows: unit_rows(
                (0..layout.robots).map(|j| layout.robot(j)),
                G_VELOCITY..G_VELOCITY + 2,
            ),
        },
    ];
    QuadraticBasis::new(features, layout.state_dim())
}

/// `sum_k x[a + k]^2` over `range` for each block start `a`.
fn block_sum(x: &[f64], starts: impl Iterator<Item = usize>, range: std::ops::Range<usize>) -> f64 {
    starts
        .map(|a| {
            x[a + range.start..a + range.end]
                .iter()
                .map(|v| v * v)
                .sum::<f64>()
        })
        .sum()
}

impl RendezvousTask {
    /// The task from validated parameters.
    pub fn new(params: RendezvousTaskParams) -> Result<Self, PolicyError> {
        params.validate()?;
        let system = RendezvousSystem::new(params.model.clone())?;
        let layout = system.layout();
        let basis = rendezvous_basis(layout);
        let s = &params.sampling;
        let mut half = vec![0.0; layout.state_dim()];
        for i in 0..layout.vehicles {
            let a = layout.vehicle(i);
            half[a..a + 3].fill(s.position_m);
            half[a + V_VELOCITY..a + V_VELOCITY + 3].fill(s.velocity_m_s);
            half[a + V_SWING..a + V_SWING + 2].fill(s.swing_rad);
            half[a + V_SWING_RATE..a + V_SWING_RATE + 2].fill(s.swing_rate_rad_s);
        }
        for j in 0..layout.robots {
            let a = layout.robot(j);
            half[a..a + 2].fill(s.position_m);
            half[a + G_VELOCITY..a + G_VELOCITY + 2].fill(s.velocity_m_s);
        }
        let mut sampling_box = StateBox::symmetric(&half);
        // The robots' z sits at their start height.
        for j in 0..layout.robots {
            let k = layout.robot(j) + 2;
            sampling_box.lower[k] = params.starts.robot_m[2];
            sampling_box.upper[k] = params.starts.robot_m[2];
        }
        sampling_box.validate(layout.state_dim())?;
        Ok(Self {
            params,
            system,
            basis,
            sampling_box,
        })
    }

    /// The parameters.
    pub fn params(&self) -> &RendezvousTaskParams {
        &self.params
    }

    /// The layout.
    pub fn layout(&self) -> Layout {
        self.system.layout()
    }

    /// The start state.
    pub fn start_state(&self) -> Vec<f64> {
        self.params.starts.state(self.layout())
    }

    /// The largest distance between two agents, in m.
    pub fn max_pair_distance_m(&self, x: &[f64]) -> f64 {
        let l = self.layout();
        let mut worst = 0.0f64;
        for a in 0..l.agents() {
            let pa = l.position_of(x, a);
            for b in a + 1..l.agents() {
                let pb = l.position_of(x, b);
                let d2: f64 = (0..3).map(|k| (pa[k] - pb[k]).powi(2)).sum();
                worst = worst.max(d2);
            }
        }
        worst.sqrt()
    }

    /// The mean of the agents' positions.
    pub fn centroid_m(&self, x: &[f64]) -> [f64; 3] {
        let l = self.layout();
        let mut c = [0.0; 3];
        for a in 0..l.agents() {
            let p = l.position_of(x, a);
            for k in 0..3 {
                c[k] += p[k] / l.agents() as f64;
            }
        }
        c
    }

    /// The largest `|eta_i|` over the loads, in rad.
    pub fn max_swing_rad(&self, x: &[f64]) -> f64 {
        let l = self.layout();
        (0..l.vehicles)
            .map(|i| {
                let a = l.vehicle(i) + V_SWING;
                x[a].hypot(x[a + 1])
            })
            .fold(0.0, f64::max)
    }

    /// The largest speed of any agent, in m/s.
    pub fn max_speed_m_s(&self, x: &[f64]) -> f64 {
        let l = self.layout();
        let vehicles = (0..l.vehicles).map(|i| l.vehicle(i) + V_VELOCITY);
        let robots = (0..l.robots).map(|j| l.robot(j) + G_VELOCITY);
        vehicles
            .chain(robots)
            .map(|a| x[a..a + 3].iter().map(|v| v * v).sum::<f64>().sqrt())
            .fold(0.0, f64::max)
    }
}

impl Task for RendezvousTask {
    type System = RendezvousSystem;

    fn system(&self) -> &RendezvousSystem {
        &self.system
    }

    fn basis(&self) -> &QuadraticBasis {
        &self.basis
    }

    fn reward(&self, x: &[f64]) -> f64 {
        let c = &self.params.reward;
        let l = self.layout();
        let vehicles = || (0..l.vehicles).map(|i| l.vehicle(i));
        let robots = (0..l.robots).map(|j| l.robot(j));
        let distance = self.basis.features()[0].eval(x);
        let scale = c.velocity_scale(l.input_dim());
        -c.distance * distance
            - c.swing * block_sum(x, vehicles(), V_SWING..V_SWING + 2)
            - scale * c.vehicle_velocity * block_sum(x, vehicles(), V_VELOCITY..V_VELOCITY + 3)
            - c.swing_rate * block_sum(x, vehicles(), V_SWING_RATE..V_SWING_RATE + 2)
            - scale * c.robot_velocity * block_sum(x, robots, G_VELOCITY..G_VELOCITY + 2)
    }

    fn in_goal(&self, x: &[f64]) -> bool {
        let g = &self.params.goal;
        self.max_pair_distance_m(x) <= g.distance_m
            && self.max_speed_m_s(x) <= g.speed_m_s
            && self.max_swing_rad(x) <= g.swing_rad
    }

    fn sampling_box(&self) -> &StateBox {
        &self.sampling_box
    }
}

/// What one planned rendezvous trajectory achieved.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
pub struct RendezvousMetrics {
    /// Whether the agents met (the done rule held).
    pub completed: bool,
    /// The trajectory's duration (to the meeting, or to the cap).
    pub t_s: f64,
    /// The agents' centroid at the end, in m.
    pub meeting_point_m: [f64; 3],
    /// The largest distance between two agents at the end, in m.
    pub final_distance_m: f64,
    /// The largest `|eta|` of any load along the trajectory, in rad.
    pub max_eta_rad: f64,
    /// Whether the rollout stopped on a non-finite or runaway state.
    pub diverged: bool,
    /// Decisions taken (rows less one).
    pub steps: usize,
}

impl RendezvousMetrics {
    /// The metrics of a rendezvous trajectory.
    pub fn of(task: &RendezvousTask, trajectory: &Trajectory) -> Self {
        let zero = vec![0.0; task.layout().state_dim()];
        let last = trajectory.rows.last().map_or(zero.as_slice(), |r| &r.x);
        Self {
            completed: trajectory.completed(),
            t_s: trajectory.duration_s(),
            meeting_point_m: task.centroid_m(last),
            final_distance_m: task.max_pair_distance_m(last),
            max_eta_rad: trajectory
                .rows
                .iter()
                .map(|r| task.max_swing_rad(&r.x))
                .fold(0.0, f64::max),
            diverged: trajectory.diverged(),
            steps: trajectory.rows.len().saturating_sub(1),
        }
    }
}

/// Fig. 9c: the absolute accumulated reward `sum_{k <= t} |rho(x_k)|` along
/// a trajectory, one value per row.
pub fn accumulated_reward(task: &RendezvousTask, trajectory: &Trajectory) -> Vec<f64> {
    let mut total = 0.0;
    trajectory
        .rows
        .iter()
        .map(|r| {
            total += task.reward(&r.x).abs();
            total
        })
        .collect()
}
