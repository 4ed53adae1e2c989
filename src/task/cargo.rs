//! The swing-free cargo delivery task of Sec. 4.2 (SPEC section 3): reward,
//! goal set, basis `F = [|p|^2, |v|^2, |eta|^2, |eta_dot|^2]` and the
//! sampling box, on the load model of [`crate::system::cargo`].

use super::rollout::Trajectory;
use super::{StateBox, Task};
use crate::policy::PolicyError;
use crate::system::cargo::{
    check_positive, CargoParams, CargoSystem, POSITION, STATE_DIM, SWING, SWING_RATE, VELOCITY,
};
use crate::value::{Feature, QuadraticBasis};
use serde::{Deserialize, Serialize};

/// The reward's weights:
/// `rho(x) = -c1 |p|^2 - c2 |eta|^2 - c3 min(z, 0)^2 + c4 [x in goal] - cv |v|^2 - cw |eta_dot|^2`.
/// The first four terms are the paper's (Sec. 4.2); the paper gives no
/// weights. The default, [`RewardWeights::reproduction`], is what our
/// search chose (REPRODUCTION.md, "Cargo delivery: parameters").
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
#[serde(default)]
pub struct RewardWeights {
    /// `c1`, distance from the goal.
    pub position: f64,
    /// `c2`, load displacement.
    pub swing: f64,
    /// `c3`, negative z (below the goal height).
    pub negative_z: f64,
    /// `c4`, the bonus for reaching the goal set.
    pub goal_bonus: f64,
    /// `cv`, velocity (beyond the paper's terms).
    pub velocity: f64,
    /// `cw`, swing rate (beyond the paper's terms).
    pub swing_rate: f64,
}

impl Default for RewardWeights {
    fn default() -> Self {
        Self::reproduction()
    }
}

impl RewardWeights {
    /// Our default: c = (1, 3, 1, 0, 0.02, 0.03), found with resampled
    /// state sets (see REPRODUCTION.md).
    pub fn reproduction() -> Self {
        Self {
            position: 1.0,
            swing: 3.0,
            negative_z: 1.0,
            goal_bonus: 0.0,
            velocity: 0.02,
            swing_rate: 0.03,
        }
    }

    /// SPEC's config B: c = (1, 10, 1, 0, 0.01, 0.1).
    pub fn config_b() -> Self {
        Self {
            position: 1.0,
            swing: 10.0,
            negative_z: 1.0,
            goal_bonus: 0.0,
            velocity: 0.01,
            swing_rate: 0.1,
        }
    }

    /// The paper's terms alone (SPEC's config A): c = (1, 3, 1, 0, 0, 0).
    pub fn paper_terms() -> Self {
        Self {
            position: 1.0,
            swing: 3.0,
            negative_z: 1.0,
            goal_bonus: 0.0,
            velocity: 0.0,
            swing_rate: 0.0,
        }
    }

    /// Every weight finite, >= 0 and at most 1e6.
    pub fn validate(&self) -> Result<(), PolicyError> {
        let named = [
            ("position", self.position),
            ("swing", self.swing),
            ("negative_z", self.negative_z),
            ("goal_bonus", self.goal_bonus),
            ("velocity", self.velocity),
            ("swing_rate", self.swing_rate),
        ];
        for (name, w) in named {
            if !w.is_finite() || !(0.0..=1e6).contains(&w) {
                return Err(PolicyError(format!(
                    "reward weight {name} must be in [0, 1e6], got {w}"
                )));
            }
        }
        Ok(())
    }
}

/// The goal set: `|p| <= 0.010 m`, `|v| <= 0.025 m/s`, `|eta| <= 1 deg`,
/// `|eta_dot| <= 5 deg/s` (Sec. 4.2).
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
#[serde(default)]
pub struct GoalSet {
    /// Largest `|p|`.
    pub position_m: f64,
    /// Largest `|v|`.
    pub velocity_m_s: f64,
    /// Largest `|eta|`.
    pub swing_rad: f64,
    /// Largest `|eta_dot|`.
    pub swing_rate_rad_s: f64,
}

impl Default for GoalSet {
    fn default() -> Self {
        Self {
            position_m: 0.010,
            velocity_m_s: 0.025,
            swing_rad: 1f64.to_radians(),
            swing_rate_rad_s: 5f64.to_radians(),
        }
    }
}

/// Half-widths of the box Algorithm 1 samples states from (SPEC config B).
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
#[serde(default)]
pub struct SamplingBox {
    /// `p` in `[-a, a]^3`.
    pub position_m: f64,
    /// `v` in `[-a, a]^3`.
    pub velocity_m_s: f64,
    /// `eta` in `[-a, a]^2`.
    pub swing_rad: f64,
    /// `eta_dot` in `[-a, a]^2`.
    pub swing_rate_rad_s: f64,
}

impl SamplingBox {
    /// Every half-width finite in `[0, 1000]`, the swing below pi/2.
    pub fn validate(&self) -> Result<(), PolicyError> {
        for (name, v) in [
            ("sampling position_m", self.position_m),
            ("sampling velocity_m_s", self.velocity_m_s),
            ("sampling swing_rad", self.swing_rad),
            ("sampling swing_rate_rad_s", self.swing_rate_rad_s),
        ] {
            if !v.is_finite() || !(0.0..=1e3).contains(&v) {
                return Err(PolicyError(format!("{name} must be in [0, 1000], got {v}")));
            }
        }
        if self.swing_rad >= std::f64::consts::FRAC_PI_2 {
            return Err(PolicyError(
                "sampling swing_rad must be below pi/2 (the model is singular there)".into(),
            ));
        }
        Ok(())
    }
}

impl Default for SamplingBox {
    fn default() -> Self {
        Self {
            position_m: 3.0,
            velocity_m_s: 2.0,
            swing_rad: 0.3,
            swing_rate_rad_s: 2.0,
        }
    }
}

/// Everything that defines the cargo task; serde, with SPEC's defaults.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize, Default)]
#[serde(default)]
pub struct CargoTaskParams {
    /// The load model.
    pub model: CargoParams,
    /// The reward's weights.
    pub reward: RewardWeights,
    /// The goal set.
    pub goal: GoalSet,
    /// The sampling box.
    pub sampling: SamplingBox,
}

impl CargoTaskParams {
    /// Checks every field.
    pub fn validate(&self) -> Result<(), PolicyError> {
        self.model.validate()?;
        self.reward.validate()?;
        let g = &self.goal;
        for (name, v) in [
            ("goal position_m", g.position_m),
            ("goal velocity_m_s", g.velocity_m_s),
            ("goal swing_rad", g.swing_rad),
            ("goal swing_rate_rad_s", g.swing_rate_rad_s),
        ] {
            check_positive(name, v, 1e3)?;
        }
        self.sampling.validate()
    }
}

/// The cargo delivery task.
#[derive(Clone, Debug, PartialEq)]
pub struct CargoTask {
    params: CargoTaskParams,
    system: CargoSystem,
    basis: QuadraticBasis,
    sampling_box: StateBox,
}

/// `|x[range]|`.
fn norm(x: &[f64], range: std::ops::Range<usize>) -> f64 {
    x[range].iter().map(|v| v * v).sum::<f64>().sqrt()
}

impl CargoTask {
    /// The task from validated parameters.
    pub fn new(params: CargoTaskParams) -> Result<Self, PolicyError> {
        params.validate()?;
        let system = CargoSystem::new(params.model.clone())?;
        let basis = QuadraticBasis::new(
            vec![
                Feature::block("|p|^2", POSITION),
                Feature::block("|v|^2", VELOCITY),
                Feature::block("|eta|^2", SWING),
                Feature::block("|eta_dot|^2", SWING_RATE),
            ],
            STATE_DIM,
        );
        let s = &params.sampling;
        let mut half = [0.0; STATE_DIM];
        half[POSITION].fill(s.position_m);
        half[VELOCITY].fill(s.velocity_m_s);
        half[SWING].fill(s.swing_rad);
        half[SWING_RATE].fill(s.swing_rate_rad_s);
        let sampling_box = StateBox::symmetric(&half);
        sampling_box.validate(STATE_DIM)?;
        Ok(Self {
            params,
            system,
            basis,
            sampling_box,
        })
    }

    /// The parameters.
    pub fn params(&self) -> &CargoTaskParams {
        &self.params
    }

    /// The state at rest at position `p`, load hanging.
    pub fn state_at_rest(p: [f64; 3]) -> Vec<f64> {
        let mut x = vec![0.0; STATE_DIM];
        x[POSITION].copy_from_slice(&p);
        x
    }
}

impl Task for CargoTask {
    type System = CargoSystem;

    fn system(&self) -> &CargoSystem {
        &self.system
    }

    fn basis(&self) -> &QuadraticBasis {
        &self.basis
    }

    fn reward(&self, x: &[f64]) -> f64 {
        let c = &self.params.reward;
        let sq = |r: std::ops::Range<usize>| x[r].iter().map(|v| v * v).sum::<f64>();
        let below = x[POSITION.start + 2].min(0.0);
        let bonus = if c.goal_bonus != 0.0 && self.in_goal(x) {
            c.goal_bonus
        } else {
            0.0
        };
        -c.position * sq(POSITION) - c.swing * sq(SWING) - c.negative_z * below * below + bonus
            - c.velocity * sq(VELOCITY)
            - c.swing_rate * sq(SWING_RATE)
    }

    fn in_goal(&self, x: &[f64]) -> bool {
        let g = &self.params.goal;
        norm(x, POSITION) <= g.position_m
            && norm(x, VELOCITY) <= g.velocity_m_s
            && norm(x, SWING) <= g.swing_rad
            && norm(x, SWING_RATE) <= g.swing_rate_rad_s
    }

    fn sampling_box(&self) -> &StateBox {
        &self.sampling_box
    }
}

/// Table 3's metrics of one planned trajectory.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
pub struct CargoMetrics {
    /// Whether the goal set was reached.
    pub completed: bool,
    /// The trajectory's duration (to the goal, or to the cap).
    pub t_s: f64,
    /// `|p|` at the end, in m.
    pub final_p_m: f64,
    /// `|eta|` at the end, in rad.
    pub final_eta_rad: f64,
    /// The largest `|eta|` along the trajectory, in rad.
    pub max_eta_rad: f64,
    /// Whether the rollout stopped on a non-finite or runaway state.
    pub diverged: bool,
    /// Decisions taken (rows less one).
    pub steps: usize,
}

impl CargoMetrics {
    /// The metrics of a cargo trajectory.
    pub fn of(trajectory: &Trajectory) -> Self {
        let last = trajectory
            .rows
            .last()
            .map(|r| r.x.as_slice())
            .unwrap_or(&[0.0; STATE_DIM]);
        let max_eta_rad = trajectory
            .rows
            .iter()
            .map(|r| norm(&r.x, SWING))
            .fold(0.0, f64::max);
        Self {
            completed: trajectory.completed(),
            t_s: trajectory.duration_s(),
            final_p_m: norm(last, POSITION),
            final_eta_rad: norm(last, SWING),
            max_eta_rad,
            diverged: trajectory.diverged(),
            steps: trajectory.rows.len().saturating_sub(1),
        }
    }
}

/// SPEC section 3: a viable theta whose velocity weight is small against
/// its position weight tends to plan slow, under-damped or diverging
/// trajectories. The ratio `|theta_v / theta_p|` below which the CLI warns:
/// SPEC's `|theta_v| < 0.15` at the `theta_p` of about -23 we learn.
pub const WEAK_VELOCITY_RATIO: f64 = 0.0065;

/// Whether `theta = [theta_p, theta_v, theta_eta, theta_eta_dot]` has a weak
/// velocity weight (see [`WEAK_VELOCITY_RATIO`]).
pub fn weak_velocity_weight(theta: &[f64]) -> bool {
    theta.len() == 4 && theta[0] != 0.0 && (theta[1] / theta[0]).abs() < WEAK_VELOCITY_RATIO
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn weak_velocity_weight_flags_the_tail_thetas() {
        // Trials 8 and 29 of the 100 (84 s and not completed) against the mean.
        assert!(weak_velocity_weight(&[-23.226, -0.096, -50.58, -0.303]));
        assert!(weak_velocity_weight(&[-23.282, -0.133, -37.542, -0.417]));
        assert!(!weak_velocity_weight(&[
            -23.2046, -0.3146, -43.4158, -0.3353
        ]));
    }

    #[test]
    fn reward_is_zero_at_the_goal_and_penalises_below_ground() {
        let task = CargoTask::new(CargoTaskParams::default()).unwrap();
        assert_eq!(task.reward(&[0.0; STATE_DIM]), 0.0);
        let above = task.reward(&CargoTask::state_at_rest([0.0, 0.0, 1.0]));
        let below = task.reward(&CargoTask::state_at_rest([0.0, 0.0, -1.0]));
        assert!(below < above && above < 0.0);
        assert!(task.in_goal(&CargoTask::state_at_rest([0.005, 0.0, 0.0])));
        assert!(!task.in_goal(&CargoTask::state_at_rest([0.02, 0.0, 0.0])));
    }
}
