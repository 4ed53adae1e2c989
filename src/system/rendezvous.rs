//! The rendezvous of Sec. 4.3 (SPEC section 5), generalised to `N` aerial
//! vehicles carrying suspended loads and `M` ground robots.
//!
//! State layout: the `N` vehicles' cargo states first, each
//! `[p (3), v (3), eta (2), eta_dot (2)]` as in [`super::cargo`], then the `M`
//! robots' `[p_G (3), v_G (3)]` with `z` held fixed (the `z` rows of a
//! robot's `g` are zero). Input: each vehicle's acceleration (3), then each
//! robot's planar acceleration (2), so `d_x = 10 N + 6 M` and
//! `d_u = 3 N + 2 M`; `N = M = 1` is the paper's 16-dimensional state and
//! 5-dimensional input. Each vehicle steps with the cargo model itself
//! ([`CargoSystem`]); a robot is a planar double integrator,
//! `v_G' = v_G + dt u_G`, `p_G' = p_G + dt v_G + dt^2/2 u_G`.

use super::cargo::{check_positive, CargoParams, CargoPrepared, CargoSystem};
use super::ControlAffine;
use crate::policy::{InputBox, PolicyError};
use serde::{Deserialize, Serialize};

/// State components per aerial vehicle (the cargo state).
pub const VEHICLE_STATE_DIM: usize = super::cargo::STATE_DIM;
/// Input components per aerial vehicle.
pub const VEHICLE_INPUT_DIM: usize = super::cargo::INPUT_DIM;
/// State components per ground robot: `p_G (3), v_G (3)`.
pub const ROBOT_STATE_DIM: usize = 6;
/// Input components per ground robot (planar acceleration).
pub const ROBOT_INPUT_DIM: usize = 2;
/// The most agents (vehicles plus robots) a rendezvous accepts: the
/// pairwise distance feature has `3 n (n - 1) / 2` rows.
pub const MAX_AGENTS: usize = 64;

/// The rendezvous model's constants.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
#[serde(default)]
pub struct RendezvousParams {
    /// Aerial vehicles with loads, `N >= 1`.
    pub vehicles: usize,
    /// Ground robots, `M >= 1`.
    pub robots: usize,
    /// Each vehicle's load model (its input bound: 3 m/s^2, FOUND).
    pub vehicle: CargoParams,
    /// Every robot's acceleration bound per axis (SPEC PROPOSED 1 m/s^2:
    /// "slower" than the vehicle).
    pub robot_input_bound_m_s2: f64,
    /// Per-robot bounds overriding `robot_input_bound_m_s2` (empty: all the
    /// same); when given, one per robot.
    pub robot_input_bounds_m_s2: Vec<f64>,
}

impl Default for RendezvousParams {
    fn default() -> Self {
        Self {
            vehicles: 1,
            robots: 1,
            vehicle: CargoParams::default(),
            robot_input_bound_m_s2: 1.0,
            robot_input_bounds_m_s2: Vec::new(),
        }
    }
}

impl RendezvousParams {
    /// Refuses no vehicle or no robot, too many agents and bad bounds.
    ///
    /// `N = 0` or `M = 0` is refused: the task is a hand-over between an
    /// aerial vehicle and a ground robot, and with one kind missing the
    /// features of the other kind would be identically zero.
    pub fn validate(&self) -> Result<(), PolicyError> {
        if self.vehicles == 0 || self.robots == 0 {
            return Err(PolicyError(format!(
                "a rendezvous needs at least one aerial vehicle and one ground robot, got {} vehicles and {} robots",
                self.vehicles, self.robots
            )));
        }
        let agents = self.vehicles.saturating_add(self.robots);
        let state_dim = self.state_dim();
        if agents > MAX_AGENTS || state_dim > crate::task::MAX_STATE_DIM {
            return Err(PolicyError(format!(
                "{} vehicles and {} robots: at most {MAX_AGENTS} agents and a {}-dimensional state are supported",
                self.vehicles,
                self.robots,
                crate::task::MAX_STATE_DIM
            )));
        }
        self.vehicle.validate()?;
        check_positive(
            "robot_input_bound_m_s2",
            self.robot_input_bound_m_s2,
            1000.0,
        )?;
        if !self.robot_input_bounds_m_s2.is_empty() {
            if self.robot_input_bounds_m_s2.len() != self.robots {
                return Err(PolicyError(format!(
                    "robot_input_bounds_m_s2: {} bounds for {} robots",
                    self.robot_input_bounds_m_s2.len(),
                    self.robots
                )));
            }
            for (j, &b) in self.robot_input_bounds_m_s2.iter().enumerate() {
                check_positive(&format!("robot {j}'s input bound (m/s^2)"), b, 1000.0)?;
            }
        }
        Ok(())
    }

    /// `d_x = 10 N + 6 M` (saturating, for validation of huge counts).
    pub fn state_dim(&self) -> usize {
        self.vehicles
            .saturating_mul(VEHICLE_STATE_DIM)
            .saturating_add(self.robots.saturating_mul(ROBOT_STATE_DIM))
    }

    /// `d_u = 3 N + 2 M`.
    pub fn input_dim(&self) -> usize {
        self.vehicles
            .saturating_mul(VEHICLE_INPUT_DIM)
            .saturating_add(self.robots.saturating_mul(ROBOT_INPUT_DIM))
    }

    /// Robot `j`'s acceleration bound.
    pub fn robot_bound_m_s2(&self, j: usize) -> f64 {
        self.robot_input_bounds_m_s2
            .get(j)
            .copied()
            .unwrap_or(self.robot_input_bound_m_s2)
    }
}

/// Where agent blocks sit in the state and the input.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub struct Layout {
    /// `N`.
    pub vehicles: usize,
    /// `M`.
    pub robots: usize,
}

impl Layout {
    /// The first state index of vehicle `i`.
    pub fn vehicle(&self, i: usize) -> usize {
        i * VEHICLE_STATE_DIM
    }

    /// The first state index of robot `j`.
    pub fn robot(&self, j: usize) -> usize {
        self.vehicles * VEHICLE_STATE_DIM + j * ROBOT_STATE_DIM
    }

    /// The state index of agent `a`'s position (vehicles first, then robots).
    pub fn position(&self, a: usize) -> usize {
        if a < self.vehicles {
            self.vehicle(a)
        } else {
            self.robot(a - self.vehicles)
        }
    }

    /// The number of agents `N + M`.
    pub fn agents(&self) -> usize {
        self.vehicles + self.robots
    }

    /// `d_x`.
    pub fn state_dim(&self) -> usize {
        self.robot(self.robots)
    }

    /// `d_u`.
    pub fn input_dim(&self) -> usize {
        self.vehicles * VEHICLE_INPUT_DIM + self.robots * ROBOT_INPUT_DIM
    }

    /// The first input index of robot `j`.
    pub fn robot_input(&self, j: usize) -> usize {
        self.vehicles * VEHICLE_INPUT_DIM + j * ROBOT_INPUT_DIM
    }

    /// Agent `a`'s position in `x`.
    pub fn position_of(&self, x: &[f64], a: usize) -> [f64; 3] {
        let k = self.position(a);
        [x[k], x[k + 1], x[k + 2]]
    }

    /// A suffix that tells agents of one kind apart: none when there is one.
    fn suffix(count: usize, k: usize) -> String {
        if count == 1 {
            String::new()
        } else {
            (k + 1).to_string()
        }
    }

    /// The state columns as the CLI's CSV names them: SPEC's
    /// `x..phi_dot, xg..vzg` for `N = M = 1`, numbered from 1 otherwise.
    pub fn state_names(&self) -> Vec<String> {
        let mut names = Vec::with_capacity(self.state_dim());
        for i in 0..self.vehicles {
            let s = Self::suffix(self.vehicles, i);
            names.extend(super::cargo::STATE_NAMES.iter().map(|n| format!("{n}{s}")));
        }
        for j in 0..self.robots {
            let s = Self::suffix(self.robots, j);
            names.extend(
                ["xg", "yg", "zg", "vxg", "vyg", "vzg"]
                    .iter()
                    .map(|n| format!("{n}{s}")),
            );
        }
        names
    }

    /// The input columns: `ux,uy,uz,uxg,uyg` for `N = M = 1`.
    pub fn input_names(&self) -> Vec<String> {
        let mut names = Vec::with_capacity(self.input_dim());
        for i in 0..self.vehicles {
            let s = Self::suffix(self.vehicles, i);
            names.extend(super::cargo::INPUT_NAMES.iter().map(|n| format!("{n}{s}")));
        }
        for j in 0..self.robots {
            let s = Self::suffix(self.robots, j);
            names.extend(["uxg", "uyg"].iter().map(|n| format!("{n}{s}")));
        }
        names
    }
}

/// The rendezvous generative model `D(x, u)` (eq. 1).
#[derive(Clone, Debug, PartialEq)]
pub struct RendezvousSystem {
    params: RendezvousParams,
    layout: Layout,
    vehicle: CargoSystem,
    bounds: InputBox,
}

/// The state-dependent terms of one step: each vehicle's prepared cargo
/// step and the robots' states.
#[derive(Clone, Debug)]
pub struct RendezvousPrepared {
    vehicles: Vec<CargoPrepared>,
    robots: Vec<f64>,
}

impl RendezvousSystem {
    /// A model from validated constants.
    pub fn new(params: RendezvousParams) -> Result<Self, PolicyError> {
        params.validate()?;
        let layout = Layout {
            vehicles: params.vehicles,
            robots: params.robots,
        };
        let vehicle = CargoSystem::new(params.vehicle.clone())?;
        let mut lower = Vec::with_capacity(layout.input_dim());
        let mut upper = Vec::with_capacity(layout.input_dim());
        for _ in 0..layout.vehicles {
            let b = params.vehicle.input_bound_m_s2;
            lower.extend([-b; VEHICLE_INPUT_DIM]);
            upper.extend([b; VEHICLE_INPUT_DIM]);
        }
        for j in 0..layout.robots {
            let b = params.robot_bound_m_s2(j);
            lower.extend([-b; ROBOT_INPUT_DIM]);
            upper.extend([b; ROBOT_INPUT_DIM]);
        }
        let bounds = InputBox::new(lower, upper)?;
        Ok(Self {
            params,
            layout,
            vehicle,
            bounds,
        })
    }

    /// The constants.
    pub fn params(&self) -> &RendezvousParams {
        &self.params
    }

    /// Where each agent sits in the state and the input.
    pub fn layout(&self) -> Layout {
        self.layout
    }

    /// One vehicle's load model (the same for every vehicle).
    pub fn vehicle_model(&self) -> &CargoSystem {
        &self.vehicle
    }
}

impl ControlAffine for RendezvousSystem {
    type Prepared = RendezvousPrepared;

    fn state_dim(&self) -> usize {
        self.layout.state_dim()
    }

    fn input_bounds(&self) -> &InputBox {
        &self.bounds
    }

    fn dt_s(&self) -> f64 {
        self.params.vehicle.dt_s
    }

    fn prepare(&self, x: &[f64]) -> RendezvousPrepared {
        let l = self.layout;
        RendezvousPrepared {
            vehicles: (0..l.vehicles)
                .map(|i| {
                    let a = l.vehicle(i);
                    self.vehicle.prepare(&x[a..a + VEHICLE_STATE_DIM])
                })
                .collect(),
            robots: x[l.robot(0)..l.state_dim()].to_vec(),
        }
    }

    #[inline]
    fn step_prepared(&self, prepared: &RendezvousPrepared, u: &[f64], x_next: &mut [f64]) {
        let l = self.layout;
        for (i, p) in prepared.vehicles.iter().enumerate() {
            let (a, b) = (l.vehicle(i), i * VEHICLE_INPUT_DIM);
            self.vehicle.step_prepared(
                p,
                &u[b..b + VEHICLE_INPUT_DIM],
                &mut x_next[a..a + VEHICLE_STATE_DIM],
            );
        }
        let dt = self.dt_s();
        let first = l.robot(0);
        for j in 0..l.robots {
            let x = &prepared.robots[j * ROBOT_STATE_DIM..(j + 1) * ROBOT_STATE_DIM];
            let out = &mut x_next[first + j * ROBOT_STATE_DIM..first + (j + 1) * ROBOT_STATE_DIM];
            let b = l.robot_input(j);
            for k in 0..2 {
                let a = u[b + k];
                out[k] = x[k] + dt * x[3 + k] + 0.5 * dt * dt * a;
                out[3 + k] = x[3 + k] + dt * a;
            }
            // z is held: the robot's g rows for z are zero, and so is its drift.
            out[2] = x[2];
            out[5] = x[5];
        }
    }
}
