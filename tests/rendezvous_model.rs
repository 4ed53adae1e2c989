//! The rendezvous model and task (Sec. 4.3, SPEC section 5): control
//! affinity, the N = M = 1 case against SPEC's definitions, the done rule
//! and bad input.

use cafvi_lab::system::cargo::{CargoParams, CargoSystem};
use cafvi_lab::system::rendezvous::{RendezvousParams, RendezvousSystem};
use cafvi_lab::system::ControlAffine;
use cafvi_lab::task::rendezvous::{RendezvousTask, RendezvousTaskParams, RendezvousWeights};
use cafvi_lab::task::Task;
use rand::rngs::StdRng;
use rand::{RngExt, SeedableRng};

fn sized(vehicles: usize, robots: usize) -> RendezvousTaskParams {
    let mut p = RendezvousTaskParams::default();
    p.model.vehicles = vehicles;
    p.model.robots = robots;
    p
}

fn random_state(task: &RendezvousTask, rng: &mut StdRng) -> Vec<f64> {
    let mut x = vec![0.0; task.system().state_dim()];
    task.sampling_box().sample_into(rng, 1.0, &mut x);
    x
}

fn random_input(system: &RendezvousSystem, rng: &mut StdRng) -> Vec<f64> {
    let b = system.input_bounds();
    (0..b.dim())
        .map(|i| b.lower()[i] + (b.upper()[i] - b.lower()[i]) * rng.random::<f64>())
        .collect()
}

#[test]
fn the_system_is_affine_in_u() {
    // D(x, a u1 + (1 - a) u2) = a D(x, u1) + (1 - a) D(x, u2) for every x (eq. 1).
    let mut rng = StdRng::seed_from_u64(7);
    for (n, m) in [(1, 1), (3, 2), (10, 5)] {
        let task = RendezvousTask::new(sized(n, m)).unwrap();
        let system = task.system();
        let d_x = system.state_dim();
        for _ in 0..20 {
            let x = random_state(&task, &mut rng);
            let (u1, u2) = (
                random_input(system, &mut rng),
                random_input(system, &mut rng),
            );
            let a: f64 = 3.0 * rng.random::<f64>() - 1.0;
            let mix: Vec<f64> = u1
                .iter()
                .zip(&u2)
                .map(|(p, q)| a * p + (1.0 - a) * q)
                .collect();
            let (mut y1, mut y2, mut y) = (vec![0.0; d_x], vec![0.0; d_x], vec![0.0; d_x]);
            system.step(&x, &u1, &mut y1);
            system.step(&x, &u2, &mut y2);
            system.step(&x, &mix, &mut y);
            for k in 0..d_x {
                let expected = a * y1[k] + (1.0 - a) * y2[k];
                assert!(
                    (y[k] - expected).abs() <= 1e-9 * (1.0 + expected.abs()),
                    "N={n} M={m}: component {k}: {} vs {expected}",
                    y[k]
                );
            }
        }
    }
}

#[test]
fn the_paper_case_has_specs_dimensions_features_and_reward() {
    let mut params = sized(1, 1);
    params.reward = RendezvousWeights::spec_terms();
    let task = RendezvousTask::new(params).unwrap();
    let system = task.system();
    assert_eq!(system.state_dim(), 16);
    assert_eq!(system.input_bounds().dim(), 5);
    assert_eq!(system.input_bounds().upper(), &[3.0, 3.0, 3.0, 1.0, 1.0]);
    assert_eq!(
        task.basis().names(),
        [
            "|p_Q - p_G|^2",
            "|v_Q|^2",
            "|eta|^2",
            "|eta_dot|^2",
            "|v_G|^2"
        ]
    );
    let layout = task.layout();
    assert_eq!(
        layout.state_names().join(","),
        "x,y,z,vx,vy,vz,psi,phi,psi_dot,phi_dot,xg,yg,zg,vxg,vyg,vzg"
    );
    assert_eq!(layout.input_names().join(","), "ux,uy,uz,uxg,uyg");
    let mut rng = StdRng::seed_from_u64(3);
    let sq = |v: &[f64]| v.iter().map(|a| a * a).sum::<f64>();
    for _ in 0..50 {
        let x = random_state(&task, &mut rng);
        let dp: Vec<f64> = (0..3).map(|k| x[k] - x[10 + k]).collect();
        let expected = [
            sq(&dp),
            sq(&x[3..6]),
            sq(&x[6..8]),
            sq(&x[8..10]),
            sq(&x[13..16]),
        ];
        let features = task.basis().eval(&x);
        for (f, e) in features.iter().zip(expected) {
            assert!((f - e).abs() < 1e-12, "{features:?} vs {expected:?}");
        }
        let reward = -sq(&dp) - 3.0 * sq(&x[6..8]);
        assert!((task.reward(&x) - reward).abs() < 1e-12);
    }
    // SPEC's starts: p_Q = (-2, -2, 1), p_G = (2, 2, 0), at rest.
    let start = task.start_state();
    assert_eq!(&start[0..3], &[-2.0, -2.0, 1.0]);
    assert_eq!(&start[10..13], &[2.0, 2.0, 0.0]);
    assert!(start[3..10].iter().chain(&start[13..]).all(|&v| v == 0.0));
}

#[test]
fn each_vehicle_steps_as_the_cargo_model_and_robots_keep_their_height() {
    let task = RendezvousTask::new(sized(2, 3)).unwrap();
    let system = task.system();
    let cargo = CargoSystem::new(CargoParams::default()).unwrap();
    let mut rng = StdRng::seed_from_u64(11);
    let x = random_state(&task, &mut rng);
    let u = random_input(system, &mut rng);
    let mut y = vec![0.0; system.state_dim()];
    system.step(&x, &u, &mut y);
    for i in 0..2 {
        let mut expected = [0.0; 10];
        cargo.step(&x[10 * i..10 * i + 10], &u[3 * i..3 * i + 3], &mut expected);
        assert_eq!(&y[10 * i..10 * i + 10], &expected);
    }
    for j in 0..3 {
        let a = 20 + 6 * j;
        assert_eq!(y[a + 2], x[a + 2], "robot {j} z moved");
        assert_eq!(y[a + 5], x[a + 5]);
        let dt = 0.02;
        let ux = u[6 + 2 * j];
        assert!((y[a + 3] - (x[a + 3] + dt * ux)).abs() < 1e-15);
        assert!((y[a] - (x[a] + dt * x[a + 3] + 0.5 * dt * dt * ux)).abs() < 1e-15);
    }
}

#[test]
fn the_done_rule_needs_every_pair_close_everyone_slow_and_no_swing() {
    let task = RendezvousTask::new(sized(2, 2)).unwrap();
    let d_x = task.system().state_dim();
    let at_origin = vec![0.0; d_x];
    assert!(task.in_goal(&at_origin));
    let vehicle_1 = 10; // second vehicle's block
    let robot_1 = 20 + 6; // second robot's block
    let perturb = |k: usize, v: f64| {
        let mut x = at_origin.clone();
        x[k] = v;
        x
    };
    // 4 cm apart meets, 6 cm does not (SPEC: 0.05 m).
    assert!(task.in_goal(&perturb(vehicle_1, 0.04)));
    assert!(!task.in_goal(&perturb(vehicle_1, 0.06)));
    assert!(!task.in_goal(&perturb(robot_1 + 1, -0.06)));
    // Speeds at most 0.05 m/s, for vehicles and robots.
    assert!(task.in_goal(&perturb(vehicle_1 + 3, 0.049)));
    assert!(!task.in_goal(&perturb(vehicle_1 + 3, 0.051)));
    assert!(!task.in_goal(&perturb(robot_1 + 4, 0.051)));
    // Swing at most 1 deg on every load.
    assert!(task.in_goal(&perturb(vehicle_1 + 6, 0.9f64.to_radians())));
    assert!(!task.in_goal(&perturb(vehicle_1 + 7, 1.1f64.to_radians())));
}

#[test]
fn bad_sizes_and_limits_are_refused_with_a_reason() {
    let err = |p: RendezvousTaskParams| RendezvousTask::new(p).unwrap_err().0;
    assert!(err(sized(0, 1)).contains("at least one aerial vehicle and one ground robot"));
    assert!(err(sized(1, 0)).contains("at least one"));
    assert!(err(sized(0, 0)).contains("at least one"));
    assert!(err(sized(1000, 1)).contains("at most"));
    assert!(err(sized(usize::MAX, usize::MAX)).contains("at most"));
    let mut p = sized(1, 2);
    p.model.robot_input_bound_m_s2 = f64::NAN;
    assert!(err(p).contains("robot_input_bound_m_s2"));
    let mut p = sized(1, 2);
    p.model.robot_input_bound_m_s2 = -1.0;
    assert!(err(p).contains("robot_input_bound_m_s2"));
    let mut p = sized(1, 2);
    p.model.robot_input_bounds_m_s2 = vec![1.0];
    assert!(err(p).contains("1 bounds for 2 robots"));
    let mut p = sized(1, 2);
    p.model.robot_input_bounds_m_s2 = vec![1.0, f64::INFINITY];
    assert!(err(p).contains("robot 1"));
    let mut p = sized(1, 1);
    p.starts.vehicle_m = [f64::NAN, 0.0, 0.0];
    assert!(err(p).contains("starts"));
    let mut p = sized(1, 1);
    p.goal.distance_m = 0.0;
    assert!(err(p).contains("distance_m"));
    // Serde input with a missing field takes the defaults; a wrong type is an error.
    let ok: RendezvousParams = serde_json::from_str(r#"{"vehicles": 2}"#).unwrap();
    assert_eq!((ok.vehicles, ok.robots), (2, 1));
    assert!(serde_json::from_str::<RendezvousParams>(r#"{"vehicles": -1}"#).is_err());
}

#[test]
fn per_robot_limits_set_each_robots_input_box() {
    let mut p = sized(1, 2);
    p.model.robot_input_bounds_m_s2 = vec![0.5, 2.0];
    let task = RendezvousTask::new(p).unwrap();
    assert_eq!(
        task.system().input_bounds().upper(),
        &[3.0, 3.0, 3.0, 0.5, 0.5, 2.0, 2.0]
    );
}
