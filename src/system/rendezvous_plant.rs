//! Beyond the paper: the rendezvous plant (Sec. 4.3's system as flown),
//! with the cargo plant's disturbances on every aerial vehicle and robots
//! other than those learned with:
//!
//! - each vehicle flies through [`DisturbedVehicle`], the cargo plant's own
//!   lag and gust integration ([`super::cargo_plant`]): a first-order
//!   actuator lag, gusts on the vehicle and its load (each vehicle draws
//!   its own, in vehicle order), a plant cable length or input bound other
//!   than the model's;
//! - the robots' acceleration bounds are `robot_accel_scale` times the
//!   model's; a robot is the model's planar double integrator, exact at
//!   the model step for a held command, so it takes that step.
//!
//! With no lag and no gusts the plant is the model's own 50 Hz step with
//! the plant's constants (bit for bit the model's when nothing differs).

use super::cargo_plant::{CargoDisturbance, DisturbedVehicle};
use super::plant::Plant;
use super::rendezvous::{RendezvousParams, RendezvousSystem, VEHICLE_INPUT_DIM, VEHICLE_STATE_DIM};
use super::ControlAffine;
use crate::policy::PolicyError;
use rand::rngs::StdRng;
use serde::{Deserialize, Serialize};

/// The largest factor on the robots' acceleration bound accepted.
pub const MAX_ROBOT_ACCEL_SCALE: f64 = 100.0;

/// How the rendezvous plant differs from the model learned with; the
/// default is the model itself.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
#[serde(default)]
pub struct RendezvousDisturbance {
    /// What every aerial vehicle flies through (cable, input bound, lag, gusts).
    pub vehicle: CargoDisturbance,
    /// The robots' true acceleration bounds over the model's.
    pub robot_accel_scale: f64,
}

impl Default for RendezvousDisturbance {
    fn default() -> Self {
        Self {
            vehicle: CargoDisturbance::default(),
            robot_accel_scale: 1.0,
        }
    }
}

impl RendezvousDisturbance {
    /// Refuses what [`CargoDisturbance::validate`] refuses and a robot
    /// factor that is not finite, not positive or above [`MAX_ROBOT_ACCEL_SCALE`].
    pub fn validate(&self) -> Result<(), PolicyError> {
        self.vehicle.validate()?;
        super::cargo::check_positive(
            "the robots' acceleration factor",
            self.robot_accel_scale,
            MAX_ROBOT_ACCEL_SCALE,
        )
    }

    /// Whether the plant is the model itself.
    pub fn is_none(&self) -> bool {
        self.vehicle.is_none() && self.robot_accel_scale == 1.0
    }

    /// The plant's constants: `model`'s with the vehicles' overrides and
    /// the robots' bounds scaled.
    pub fn plant_params(&self, model: &RendezvousParams) -> RendezvousParams {
        let scale = self.robot_accel_scale;
        RendezvousParams {
            vehicle: self.vehicle.plant_params(&model.vehicle),
            robot_input_bound_m_s2: model.robot_input_bound_m_s2 * scale,
            robot_input_bounds_m_s2: model
                .robot_input_bounds_m_s2
                .iter()
                .map(|b| b * scale)
                .collect(),
            ..model.clone()
        }
    }
}

/// The rendezvous plant (see the module documentation).
#[derive(Clone, Debug)]
pub struct RendezvousPlant {
    system: RendezvousSystem,
    vehicles: Vec<DisturbedVehicle>,
}

impl RendezvousPlant {
    /// The plant for a model of constants `model` under `disturbance`.
    pub fn new(
        model: &RendezvousParams,
        disturbance: &RendezvousDisturbance,
    ) -> Result<Self, PolicyError> {
        disturbance.validate()?;
        let system = RendezvousSystem::new(disturbance.plant_params(model))?;
        let vehicle = DisturbedVehicle::new(system.dt_s(), &disturbance.vehicle);
        let vehicles = vec![vehicle; system.layout().vehicles];
        Ok(Self { system, vehicles })
    }

    /// The plant's model (its constants).
    pub fn system(&self) -> &RendezvousSystem {
        &self.system
    }
}

impl Plant for RendezvousPlant {
    fn advance(&mut self, x: &[f64], u: &[f64], x_next: &mut [f64], rng: &mut StdRng) {
        let bounds = self.system.input_bounds();
        crate::policy::axial::with_scratch(bounds.dim(), |command| {
            for (k, c) in command.iter_mut().enumerate() {
                *c = u[k].clamp(bounds.lower()[k], bounds.upper()[k]);
            }
            // The robots (and, without lag or gusts, the vehicles) take the model's step.
            self.system.step(x, command, x_next);
            let layout = self.system.layout();
            let model = self.system.vehicle_model();
            for (i, vehicle) in self.vehicles.iter_mut().enumerate() {
                if !vehicle.integrates() {
                    continue;
                }
                let (a, b) = (layout.vehicle(i), i * VEHICLE_INPUT_DIM);
                let block = &mut x_next[a..a + VEHICLE_STATE_DIM];
                block.copy_from_slice(&x[a..a + VEHICLE_STATE_DIM]);
                vehicle.advance(model, &command[b..b + VEHICLE_INPUT_DIM], block, rng);
            }
        });
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::system::cargo_plant::CargoPlant;
    use rand::SeedableRng;

    fn two_by_one() -> RendezvousParams {
        RendezvousParams {
            vehicles: 2,
            ..RendezvousParams::default()
        }
    }

    fn state(params: &RendezvousParams) -> Vec<f64> {
        (0..params.state_dim())
            .map(|k| 0.1 * (k as f64 + 1.0).sin())
            .collect()
    }

    #[test]
    fn no_disturbance_is_the_model_step_bit_for_bit() {
        let model = two_by_one();
        let mut plant = RendezvousPlant::new(&model, &RendezvousDisturbance::default()).unwrap();
        let system = RendezvousSystem::new(model.clone()).unwrap();
        let x = state(&model);
        let u: Vec<f64> = (0..model.input_dim())
            .map(|k| 0.1 * k as f64 - 0.3)
            .collect();
        let (mut a, mut b) = (vec![0.0; x.len()], vec![0.0; x.len()]);
        plant.advance(&x, &u, &mut a, &mut StdRng::seed_from_u64(0));
        system.step(&x, &u, &mut b);
        assert_eq!(a, b);
    }

    #[test]
    fn each_vehicle_flies_the_cargo_plant_and_draws_its_own_gusts() {
        let model = two_by_one();
        let vehicle = CargoDisturbance {
            actuator_lag_s: Some(0.05),
            cable_length_m: Some(0.9),
            ..CargoDisturbance::gusts(0.5)
        };
        let disturbance = RendezvousDisturbance {
            vehicle: vehicle.clone(),
            robot_accel_scale: 1.0,
        };
        let mut plant = RendezvousPlant::new(&model, &disturbance).unwrap();
        let mut cargo = CargoPlant::new(&model.vehicle, &vehicle).unwrap();
        let x = state(&model);
        let u: Vec<f64> = (0..model.input_dim())
            .map(|k| 0.1 * k as f64 - 0.3)
            .collect();
        let mut next = vec![0.0; x.len()];
        plant.advance(&x, &u, &mut next, &mut StdRng::seed_from_u64(5));
        // Vehicle 0 draws first from the stream, as the cargo plant would.
        let mut cargo_next = vec![0.0; VEHICLE_STATE_DIM];
        let mut rng = StdRng::seed_from_u64(5);
        cargo.advance(&x[..10], &u[..3], &mut cargo_next, &mut rng);
        assert_eq!(next[..10], cargo_next[..]);
        // Vehicle 1 (its own lag state) continues the stream: other gusts.
        let mut second = vec![0.0; VEHICLE_STATE_DIM];
        let mut cargo = CargoPlant::new(&model.vehicle, &vehicle).unwrap();
        cargo.advance(&x[10..20], &u[3..6], &mut second, &mut rng);
        assert_eq!(next[10..20], second[..]);
        // The robot takes the model's exact step.
        let system = RendezvousSystem::new(model).unwrap();
        let mut model_next = vec![0.0; x.len()];
        system.step(&x, &u, &mut model_next);
        assert_eq!(next[20..], model_next[20..]);
        assert_ne!(next[..20], model_next[..20]);
    }

    #[test]
    fn faster_robots_reach_their_own_bound() {
        let model = RendezvousParams::default();
        let disturbance = RendezvousDisturbance {
            robot_accel_scale: 2.0,
            ..RendezvousDisturbance::default()
        };
        let mut plant = RendezvousPlant::new(&model, &disturbance).unwrap();
        let x = vec![0.0; model.state_dim()];
        let mut next = vec![0.0; x.len()];
        plant.advance(
            &x,
            &[0.0, 0.0, 0.0, 5.0, 0.0],
            &mut next,
            &mut StdRng::seed_from_u64(0),
        );
        // v_xG after one step at the plant's 2 m/s^2.
        assert!((next[13] - 0.04).abs() < 1e-15, "v_xG = {}", next[13]);
    }

    #[test]
    fn bad_disturbances_are_refused() {
        let bad = |d: RendezvousDisturbance| {
            RendezvousPlant::new(&RendezvousParams::default(), &d).is_err()
        };
        for lag in [0.0, -0.1, f64::NAN, 100.0] {
            let mut d = RendezvousDisturbance::default();
            d.vehicle.actuator_lag_s = Some(lag);
            assert!(bad(d), "lag {lag}");
        }
        for g in [-1.0, f64::NAN, f64::INFINITY, 1e3] {
            let mut d = RendezvousDisturbance::default();
            d.vehicle.vehicle_gust_m_s2 = g;
            assert!(bad(d), "gust {g}");
        }
        for cable in [0.0, -0.5, f64::NAN, 1e9] {
            let mut d = RendezvousDisturbance::default();
            d.vehicle.cable_length_m = Some(cable);
            assert!(bad(d), "cable {cable}");
        }
        for scale in [0.0, -1.0, f64::NAN, 1e300] {
            assert!(bad(RendezvousDisturbance {
                robot_accel_scale: scale,
                ..RendezvousDisturbance::default()
            }));
        }
    }
}
