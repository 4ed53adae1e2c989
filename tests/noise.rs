//! Beyond the paper: noise and model mismatch. Zero noise reproduces the
//! deterministic learner and planner bit for bit; seeded noise repeats
//! exactly; a plant that is the model itself changes nothing (the cargo
//! and the rendezvous plants with no disturbance included); learning
//! under small noise stays viable on the cargo defaults.

use cafvi_lab::experiment::cargo::{self, CargoExperimentParams};
use cafvi_lab::learn::Learner;
use cafvi_lab::policy::PolicyKind;
use cafvi_lab::system::cargo::{CargoSystem, STATE_DIM};
use cafvi_lab::system::cargo_plant::{CargoDisturbance, CargoPlant};
use cafvi_lab::system::noise::NoiseModel;
use cafvi_lab::system::plant::{ModelPlant, Plant};
use cafvi_lab::task::cargo::CargoMetrics;
use cafvi_lab::task::rollout::{Rollout, Trajectory};

fn quick() -> CargoExperimentParams {
    let mut p = CargoExperimentParams::default();
    p.learn.n_s = 200;
    p.learn.max_iterations = 40;
    p
}

fn bits(t: &[f64]) -> Vec<u64> {
    t.iter().map(|v| v.to_bits()).collect()
}

fn learn_noisy(
    p: &CargoExperimentParams,
    kind: PolicyKind,
    noise: NoiseModel,
    seed: u64,
) -> cafvi_lab::learn::LearnOutcome {
    Learner::new(p.task().unwrap(), p.policy(kind), p.learn.clone(), seed)
        .unwrap()
        .with_noise(noise, seed)
        .unwrap()
        .run()
}

fn plan_disturbed(
    p: &CargoExperimentParams,
    kind: PolicyKind,
    theta: &[f64],
    noise: NoiseModel,
    plant: Option<Box<dyn Plant>>,
    seed: u64,
) -> Trajectory {
    Rollout::new(
        p.task().unwrap(),
        p.policy(kind),
        theta.to_vec(),
        p.start_state(seed),
        p.rollout.clone(),
        seed,
    )
    .unwrap()
    .with_disturbances(noise, plant, seed)
    .unwrap()
    .run()
}

#[test]
fn zero_noise_learns_and_plans_bit_for_bit_as_the_deterministic_path() {
    let p = quick();
    for kind in PolicyKind::AXIAL {
        let plain = cargo::learn(&p, kind, 3).unwrap();
        let zero = NoiseModel {
            process_std: vec![0.0; STATE_DIM],
            observation_std: vec![0.0; STATE_DIM],
        };
        let noisy = learn_noisy(&p, kind, zero.clone(), 3);
        assert_eq!(bits(&plain.theta), bits(&noisy.theta), "{kind}");
        assert_eq!(plain, noisy);
        let reference = cargo::plan(&p, kind, &plain.theta, p.start_state(3), 3).unwrap();
        let with_zero = plan_disturbed(&p, kind, &plain.theta, zero, None, 3);
        assert_eq!(reference, with_zero, "{kind}");
        let system = CargoSystem::new(p.task.model.clone()).unwrap();
        let as_plant = plan_disturbed(
            &p,
            kind,
            &plain.theta,
            NoiseModel::none(),
            Some(Box::new(ModelPlant(system))),
            3,
        );
        assert_eq!(reference, as_plant, "{kind}: the model as its own plant");
        let cargo_plant = CargoPlant::new(&p.task.model, &CargoDisturbance::default()).unwrap();
        let undisturbed = plan_disturbed(
            &p,
            kind,
            &plain.theta,
            NoiseModel::none(),
            Some(Box::new(cargo_plant)),
            3,
        );
        assert_eq!(reference, undisturbed, "{kind}: an undisturbed cargo plant");
    }
}

#[test]
fn seeded_noise_repeats_exactly_and_another_seed_differs() {
    let p = quick();
    let noise = NoiseModel::uniform(STATE_DIM, 1e-3, 1e-3);
    let a = learn_noisy(&p, PolicyKind::ConvexSum, noise.clone(), 5);
    let b = learn_noisy(&p, PolicyKind::ConvexSum, noise.clone(), 5);
    assert_eq!(bits(&a.theta), bits(&b.theta));
    let plain = cargo::learn(&p, PolicyKind::ConvexSum, 5).unwrap();
    assert_ne!(bits(&a.theta), bits(&plain.theta), "noise changes theta");
    let gusts = || {
        Some(
            Box::new(CargoPlant::new(&p.task.model, &CargoDisturbance::gusts(0.5)).unwrap())
                as Box<dyn Plant>,
        )
    };
    let x = plan_disturbed(
        &p,
        PolicyKind::ConvexSum,
        &a.theta,
        noise.clone(),
        gusts(),
        9,
    );
    let y = plan_disturbed(
        &p,
        PolicyKind::ConvexSum,
        &a.theta,
        noise.clone(),
        gusts(),
        9,
    );
    assert_eq!(x, y);
    let z = plan_disturbed(&p, PolicyKind::ConvexSum, &a.theta, noise, gusts(), 10);
    assert_ne!(x.rows, z.rows);
}

#[test]
fn bad_noise_is_refused_by_the_learner_and_the_planner() {
    let p = quick();
    let bad = NoiseModel {
        process_std: vec![f64::NAN; STATE_DIM],
        observation_std: Vec::new(),
    };
    let learner = || {
        Learner::new(
            p.task().unwrap(),
            p.policy(PolicyKind::Manhattan),
            p.learn.clone(),
            0,
        )
        .unwrap()
    };
    assert!(learner().with_noise(bad.clone(), 0).is_err());
    let rollout = Rollout::new(
        p.task().unwrap(),
        p.policy(PolicyKind::Manhattan),
        vec![-1.0; 4],
        p.start_state(0),
        p.rollout.clone(),
        0,
    )
    .unwrap();
    assert!(rollout.with_disturbances(bad, None, 0).is_err());
    let short = NoiseModel {
        process_std: vec![0.1; 3],
        observation_std: Vec::new(),
    };
    assert!(learner().with_noise(short, 0).is_err());
}

/// The cargo defaults (n_s = 1000, 300 iterations) under process noise of
/// 1e-3 per component and step, with the regression axis maximum (k = 7).
/// Convex Sum only, to keep the test short; `cafvi robustness` reports the
/// viability of every policy at every noise level.
#[test]
fn learning_under_small_noise_stays_viable_on_the_cargo_defaults() {
    let mut p = CargoExperimentParams::default();
    p.policy.axis_samples = 7;
    let noise = NoiseModel::uniform(STATE_DIM, 1e-3, 0.0);
    let kind = PolicyKind::ConvexSum;
    let outcome = learn_noisy(&p, kind, noise.clone(), 0);
    assert!(outcome.viable, "{kind}: theta {:?}", outcome.theta);
    let trajectory = plan_disturbed(&p, kind, &outcome.theta, noise, None, 0);
    let metrics = CargoMetrics::of(&trajectory);
    assert!(!metrics.diverged, "{kind}: {metrics:?}");
}

#[test]
fn a_rollout_resumed_from_its_own_prefix_repeats_the_rest() {
    let p = quick();
    let theta = cargo::learn(&p, PolicyKind::ConvexSum, 2).unwrap().theta;
    let full = cargo::plan(&p, PolicyKind::ConvexSum, &theta, p.start_state(2), 2).unwrap();
    let mut rollout = Rollout::new(
        p.task().unwrap(),
        p.policy(PolicyKind::ConvexSum),
        theta,
        p.start_state(2),
        p.rollout.clone(),
        2,
    )
    .unwrap();
    rollout.resume_from(&full, 100).unwrap();
    assert_eq!(rollout.trajectory().rows.len(), 100);
    let resumed = rollout.run();
    assert_eq!(resumed.rows, full.rows);
    assert_eq!(resumed.end, full.end);
}

/// The noise model and the plant are generic: the rendezvous task (Sec.
/// 4.3) learns under noise and flies a plant whose vehicle cable is longer
/// than its model's, with nothing rendezvous-specific in the noise code;
/// zero noise is its deterministic plan bit for bit.
#[test]
fn the_rendezvous_task_runs_under_noise_and_on_another_plant() {
    use cafvi_lab::experiment::rendezvous::{self, RendezvousExperimentParams};
    use cafvi_lab::system::rendezvous::RendezvousSystem;
    use cafvi_lab::system::rendezvous_plant::{RendezvousDisturbance, RendezvousPlant};
    use cafvi_lab::system::ControlAffine;
    use cafvi_lab::task::Task;
    let mut p = RendezvousExperimentParams::default();
    p.learn.n_s = 150;
    p.learn.max_iterations = 30;
    p.rollout.max_duration_s = 20.0;
    let task = p.task().unwrap();
    let d_x = task.system().state_dim();
    let noise = NoiseModel::uniform(d_x, 1e-4, 1e-4);
    let kind = PolicyKind::ConvexSum;
    let learned = Learner::new(task.clone(), p.policy(kind), p.learn.clone(), 1)
        .unwrap()
        .with_noise(noise.clone(), 1)
        .unwrap()
        .run();
    assert!(learned.theta.iter().all(|t| t.is_finite()));
    let theta = rendezvous::learn(&p, kind, 1, &|| 0.0)
        .unwrap()
        .outcome
        .theta;
    let rollout = |noise: NoiseModel, plant: Option<Box<dyn Plant>>| {
        Rollout::new(
            task.clone(),
            p.policy(kind),
            theta.clone(),
            task.start_state(),
            p.rollout.clone(),
            1,
        )
        .unwrap()
        .with_disturbances(noise, plant, 1)
        .unwrap()
        .run()
    };
    let reference = rendezvous::plan(&p, kind, &theta, 1).unwrap();
    assert_eq!(rollout(NoiseModel::uniform(d_x, 0.0, 0.0), None), reference);
    let noisy = rollout(noise, None);
    assert_eq!(noisy.rows.len().min(2), 2);
    assert_ne!(noisy.rows, reference.rows);
    let mut longer = p.task.model.clone();
    longer.vehicle.cable_length_m = 1.2;
    let plant = ModelPlant(RendezvousSystem::new(longer).unwrap());
    let mismatched = rollout(NoiseModel::none(), Some(Box::new(plant)));
    assert_ne!(mismatched.rows, reference.rows);
    assert!(mismatched
        .rows
        .iter()
        .all(|r| r.x.iter().all(|v| v.is_finite())));
    // The rendezvous plant (the cargo plant's lag and gusts on each vehicle):
    // with nothing on it is the model bit for bit; gusts, lag and a longer
    // cable are seeded (they repeat) and change the flight.
    let plant = |d: &RendezvousDisturbance| -> Option<Box<dyn Plant>> {
        Some(Box::new(RendezvousPlant::new(&p.task.model, d).unwrap()))
    };
    let none = RendezvousDisturbance::default();
    assert_eq!(rollout(NoiseModel::none(), plant(&none)), reference);
    let disturbed = RendezvousDisturbance {
        vehicle: CargoDisturbance {
            actuator_lag_s: Some(0.05),
            cable_length_m: Some(0.9),
            ..CargoDisturbance::gusts(0.3)
        },
        ..RendezvousDisturbance::default()
    };
    let flown = rollout(NoiseModel::none(), plant(&disturbed));
    assert_eq!(flown, rollout(NoiseModel::none(), plant(&disturbed)));
    assert_ne!(flown.rows, reference.rows);
    assert_ne!(flown.rows, mismatched.rows);
    assert!(flown.rows.iter().all(|r| r.x.iter().all(|v| v.is_finite())));
}
