//! Beyond the paper: the cargo plant a learned controller flies, with
//! disturbances the learning model lacks (SPEC section 3's flight analogue
//! generalised):
//!
//! - constants other than those learned with (cable length, input bound);
//! - a first-order actuator lag, `da/dt = (u - a) / tau`: the vehicle's
//!   acceleration `a` follows the command `u`;
//! - wind gusts: accelerations on the vehicle and on the load, drawn per
//!   model step (zero-mean Gaussian), so the load swings relative to the
//!   vehicle under `a_vehicle - a_load`.
//!
//! With a lag or gusts the plant integrates with classical RK4 at
//! `integration_rate_hz` (1 kHz, as Table 4's analogue); without either it
//! takes the model's own 50 Hz step with its constants.

use super::cargo::{CargoParams, CargoSystem, INPUT_DIM, STATE_DIM, VELOCITY};
use super::noise::standard_normal;
use super::plant::Plant;
use super::ControlAffine;
use crate::policy::{shown, PolicyError};
use rand::rngs::StdRng;
use serde::{Deserialize, Serialize};

/// The shortest and longest actuator lag accepted, in s.
pub const LAG_RANGE_S: (f64, f64) = (0.001, 10.0);
/// The strongest gust accepted (standard deviation), in m/s^2.
pub const MAX_GUST_M_S2: f64 = 100.0;

/// How the plant differs from the model learned with; the default is the
/// model itself.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
#[serde(default)]
pub struct CargoDisturbance {
    /// The plant's cable length `L`; `None` = the model's.
    pub cable_length_m: Option<f64>,
    /// The plant's input bound (the command is saturated there); `None` = the model's.
    pub input_bound_m_s2: Option<f64>,
    /// The actuator lag's time constant `tau`; `None` = no lag.
    pub actuator_lag_s: Option<f64>,
    /// The standard deviation of the gust acceleration on the vehicle.
    pub vehicle_gust_m_s2: f64,
    /// The standard deviation of the gust acceleration on the load.
    pub load_gust_m_s2: f64,
    /// RK4 substeps per second when a lag or gusts are on (1 kHz).
    pub integration_rate_hz: f64,
}

impl Default for CargoDisturbance {
    fn default() -> Self {
        Self {
            cable_length_m: None,
            input_bound_m_s2: None,
            actuator_lag_s: None,
            vehicle_gust_m_s2: 0.0,
            load_gust_m_s2: 0.0,
            integration_rate_hz: 1000.0,
        }
    }
}

impl CargoDisturbance {
    /// Gusts of `gust_m_s2` on both the vehicle and the load.
    pub fn gusts(gust_m_s2: f64) -> Self {
        Self {
            vehicle_gust_m_s2: gust_m_s2,
            load_gust_m_s2: gust_m_s2,
            ..Self::default()
        }
    }

    /// Refuses a lag outside [`LAG_RANGE_S`], negative, NaN or huge gusts
    /// and bad plant constants.
    pub fn validate(&self) -> Result<(), PolicyError> {
        if let Some(lag) = self.actuator_lag_s {
            if !lag.is_finite() || !(LAG_RANGE_S.0..=LAG_RANGE_S.1).contains(&lag) {
                return Err(PolicyError(format!(
                    "actuator lag must be in [{}, {}] s, got {}",
                    LAG_RANGE_S.0,
                    LAG_RANGE_S.1,
                    shown(lag)
                )));
            }
        }
        for (name, g) in [
            ("vehicle gust", self.vehicle_gust_m_s2),
            ("load gust", self.load_gust_m_s2),
        ] {
            if !g.is_finite() || !(0.0..=MAX_GUST_M_S2).contains(&g) {
                return Err(PolicyError(format!(
                    "{name} must be in [0, {MAX_GUST_M_S2}] m/s^2, got {}",
                    shown(g)
                )));
            }
        }
        super::cargo::check_positive("integration_rate_hz", self.integration_rate_hz, 1e6)?;
        self.plant_params(&CargoParams::default()).validate()
    }

    /// Whether the plant is the model itself.
    pub fn is_none(&self) -> bool {
        self.cable_length_m.is_none()
            && self.input_bound_m_s2.is_none()
            && self.actuator_lag_s.is_none()
            && self.vehicle_gust_m_s2 == 0.0
            && self.load_gust_m_s2 == 0.0
    }

    /// The plant's constants: `model`'s with the overrides.
    pub fn plant_params(&self, model: &CargoParams) -> CargoParams {
        CargoParams {
            cable_length_m: self.cable_length_m.unwrap_or(model.cable_length_m),
            input_bound_m_s2: self.input_bound_m_s2.unwrap_or(model.input_bound_m_s2),
            ..model.clone()
        }
    }
}

/// One vehicle flown through an actuator lag and gusts: the lag's state,
/// the current gusts and the RK4 substeps of one model step. The cargo
/// plant ([`CargoPlant`]) flies one, the rendezvous plant
/// ([`super::rendezvous_plant::RendezvousPlant`]) one per aerial vehicle.
#[derive(Clone, Debug)]
pub struct DisturbedVehicle {
    lag_s: Option<f64>,
    gust_std_m_s2: [f64; 2],
    integrate: bool,
    substeps: usize,
    h_s: f64,
    /// The vehicle's acceleration (the lag's state).
    accel: [f64; INPUT_DIM],
    /// The current gusts on the vehicle and on the load.
    gust: [[f64; INPUT_DIM]; 2],
}

impl DisturbedVehicle {
    /// A vehicle whose model steps by `dt_s`, under a validated `disturbance`.
    pub fn new(dt_s: f64, disturbance: &CargoDisturbance) -> Self {
        let by_rate = ((disturbance.integration_rate_hz * dt_s).round() as usize).max(1);
        // RK4 on the lag is stable for h / tau below about 2.8; keep h <= tau / 2.
        let by_lag = disturbance
            .actuator_lag_s
            .map_or(1, |lag| (2.0 * dt_s / lag).ceil() as usize);
        let substeps = by_rate.max(by_lag);
        Self {
            lag_s: disturbance.actuator_lag_s,
            gust_std_m_s2: [disturbance.vehicle_gust_m_s2, disturbance.load_gust_m_s2],
            integrate: disturbance.actuator_lag_s.is_some()
                || disturbance.vehicle_gust_m_s2 > 0.0
                || disturbance.load_gust_m_s2 > 0.0,
            substeps,
            h_s: dt_s / substeps as f64,
            accel: [0.0; INPUT_DIM],
            gust: [[0.0; INPUT_DIM]; 2],
        }
    }

    /// Whether a lag or gusts are on (else the model's own step is exact).
    pub fn integrates(&self) -> bool {
        self.integrate
    }

    /// RK4 substeps per model step.
    pub fn substeps(&self) -> usize {
        self.substeps
    }

    /// Draws the gusts of the next model step: three normals for the vehicle
    /// always (Table 4's stream), three for the load only when it has gusts.
    pub fn draw_gust(&mut self, rng: &mut StdRng) {
        let [vehicle, load] = self.gust_std_m_s2;
        self.gust[0] = std::array::from_fn(|_| vehicle * standard_normal(rng));
        if load > 0.0 {
            self.gust[1] = std::array::from_fn(|_| load * standard_normal(rng));
        }
    }

    /// One classical RK4 substep of `[x, a]` under `command`: `dx/dt` from
    /// the load model `system` with the vehicle accelerating at
    /// `a + gust_vehicle` and the load swinging under
    /// `a + gust_vehicle - gust_load`; `da/dt = (command - a) / tau`
    /// (without a lag `a = command`). `x` is the vehicle's cargo state.
    pub fn substep(&mut self, system: &CargoSystem, command: &[f64], x: &mut [f64]) {
        const N: usize = STATE_DIM + INPUT_DIM;
        let (lag_s, gust, h) = (self.lag_s, &self.gust, self.h_s);
        let deriv = |z: &[f64; N]| -> [f64; N] {
            let mut out = [0.0; N];
            let a: [f64; INPUT_DIM] = std::array::from_fn(|k| match lag_s {
                Some(_) => z[STATE_DIM + k] + gust[0][k],
                None => command[k] + gust[0][k],
            });
            let relative: [f64; INPUT_DIM] = std::array::from_fn(|k| a[k] - gust[1][k]);
            system.derivative(&z[..STATE_DIM], &relative, &mut out[..STATE_DIM]);
            out[VELOCITY].copy_from_slice(&a);
            if let Some(lag) = lag_s {
                for k in 0..INPUT_DIM {
                    out[STATE_DIM + k] = (command[k] - z[STATE_DIM + k]) / lag;
                }
            }
            out
        };
        let mut z = [0.0; N];
        z[..STATE_DIM].copy_from_slice(&x[..STATE_DIM]);
        z[STATE_DIM..].copy_from_slice(&self.accel);
        let add = |z: &[f64; N], k: &[f64; N], s: f64| -> [f64; N] {
            std::array::from_fn(|i| z[i] + s * k[i])
        };
        let k1 = deriv(&z);
        let k2 = deriv(&add(&z, &k1, 0.5 * h));
        let k3 = deriv(&add(&z, &k2, 0.5 * h));
        let k4 = deriv(&add(&z, &k3, h));
        for i in 0..N {
            z[i] += h / 6.0 * (k1[i] + 2.0 * k2[i] + 2.0 * k3[i] + k4[i]);
        }
        x[..STATE_DIM].copy_from_slice(&z[..STATE_DIM]);
        self.accel.copy_from_slice(&z[STATE_DIM..]);
    }

    /// One disturbed model step of the vehicle's cargo state `x` in place
    /// under the (already saturated) `command`: new gusts, then the substeps.
    pub fn advance(
        &mut self,
        system: &CargoSystem,
        command: &[f64],
        x: &mut [f64],
        rng: &mut StdRng,
    ) {
        self.draw_gust(rng);
        for _ in 0..self.substeps {
            self.substep(system, command, x);
        }
    }
}

/// The cargo plant: the load model with other constants, an actuator lag
/// and gusts (see the module documentation).
#[derive(Clone, Debug)]
pub struct CargoPlant {
    system: CargoSystem,
    vehicle: DisturbedVehicle,
}

impl CargoPlant {
    /// The plant for a model of constants `model` under `disturbance`.
    pub fn new(model: &CargoParams, disturbance: &CargoDisturbance) -> Result<Self, PolicyError> {
        disturbance.validate()?;
        let system = CargoSystem::new(disturbance.plant_params(model))?;
        let vehicle = DisturbedVehicle::new(system.dt_s(), disturbance);
        Ok(Self { system, vehicle })
    }

    /// The plant's load model (its constants).
    pub fn system(&self) -> &CargoSystem {
        &self.system
    }

    /// RK4 substeps per model step.
    pub fn substeps(&self) -> usize {
        self.vehicle.substeps()
    }

    /// Draws the gusts of the next model step ([`DisturbedVehicle::draw_gust`]).
    pub fn draw_gust(&mut self, rng: &mut StdRng) {
        self.vehicle.draw_gust(rng);
    }

    /// One RK4 substep ([`DisturbedVehicle::substep`]).
    pub fn substep(&mut self, command: &[f64], x: &mut [f64]) {
        self.vehicle.substep(&self.system, command, x);
    }
}

impl Plant for CargoPlant {
    fn advance(&mut self, x: &[f64], u: &[f64], x_next: &mut [f64], rng: &mut StdRng) {
        let bounds = self.system.input_bounds();
        let command: [f64; INPUT_DIM] =
            std::array::from_fn(|k| u[k].clamp(bounds.lower()[k], bounds.upper()[k]));
        if !self.vehicle.integrates() {
            self.system.step(x, &command, x_next);
            return;
        }
        x_next.copy_from_slice(x);
        self.vehicle.advance(&self.system, &command, x_next, rng);
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::task::cargo::CargoTask;
    use rand::SeedableRng;

    #[test]
    fn no_disturbance_is_the_model_step() {
        let model = CargoParams::default();
        let mut plant = CargoPlant::new(&model, &CargoDisturbance::default()).unwrap();
        let system = CargoSystem::new(model).unwrap();
        let x = CargoTask::state_at_rest([1.0, -2.0, 0.5]);
        let (mut a, mut b) = (vec![0.0; STATE_DIM], vec![0.0; STATE_DIM]);
        plant.advance(&x, &[1.0, 0.5, -2.0], &mut a, &mut StdRng::seed_from_u64(0));
        system.step(&x, &[1.0, 0.5, -2.0], &mut b);
        assert_eq!(a, b);
    }

    #[test]
    fn a_load_gust_swings_the_load_and_not_the_vehicle() {
        let disturbance = CargoDisturbance {
            load_gust_m_s2: 2.0,
            ..CargoDisturbance::default()
        };
        let mut plant = CargoPlant::new(&CargoParams::default(), &disturbance).unwrap();
        let x = CargoTask::state_at_rest([0.0; 3]);
        let mut x_next = vec![0.0; STATE_DIM];
        plant.advance(&x, &[0.0; 3], &mut x_next, &mut StdRng::seed_from_u64(4));
        assert!(x_next[..6].iter().all(|&v| v == 0.0));
        assert!(x_next[6..].iter().any(|&v| v != 0.0));
    }

    #[test]
    fn the_plant_saturates_at_its_own_bound() {
        let disturbance = CargoDisturbance {
            input_bound_m_s2: Some(1.0),
            ..CargoDisturbance::default()
        };
        let mut plant = CargoPlant::new(&CargoParams::default(), &disturbance).unwrap();
        let x = CargoTask::state_at_rest([0.0; 3]);
        let mut x_next = vec![0.0; STATE_DIM];
        plant.advance(
            &x,
            &[3.0, 0.0, 0.0],
            &mut x_next,
            &mut StdRng::seed_from_u64(0),
        );
        assert!((x_next[3] - 0.02).abs() < 1e-15, "v_x = {}", x_next[3]);
    }

    #[test]
    fn bad_disturbances_are_refused() {
        let bad = |d: CargoDisturbance| CargoPlant::new(&CargoParams::default(), &d).is_err();
        for lag in [0.0, -0.1, f64::NAN, 1e-5, 100.0] {
            assert!(bad(CargoDisturbance {
                actuator_lag_s: Some(lag),
                ..CargoDisturbance::default()
            }));
        }
        for g in [-1.0, f64::NAN, f64::INFINITY, 1e3] {
            assert!(bad(CargoDisturbance::gusts(g)));
        }
        assert!(bad(CargoDisturbance {
            cable_length_m: Some(-0.5),
            ..CargoDisturbance::default()
        }));
    }
}
