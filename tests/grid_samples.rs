//! A model that answers a whole grid of inputs at once
//! (`ControlAffine::diagonal_value_on_grid`, used by Discrete and HOOT)
//! gives the values of its samples one at a time, bit for bit, and so the
//! same decisions.

use cafvi_lab::experiment::cargo::CargoExperimentParams;
use cafvi_lab::policy::{PolicyKind, PolicyParams};
use cafvi_lab::system::cargo::{CargoParams, CargoSystem, SwingStep, STATE_DIM};
use cafvi_lab::system::ControlAffine;
use cafvi_lab::task::{Decider, Task};
use cafvi_lab::value::{Feature, QuadraticBasis};
use proptest::prelude::*;
use rand::rngs::StdRng;
use rand::SeedableRng;

/// A basis of one feature per state component, `F_k = x_k^2`, so that
/// `theta` is the diagonal weights themselves.
fn per_component_basis() -> QuadraticBasis {
    let features = (0..STATE_DIM)
        .map(|k| Feature::block(&format!("x{k}^2"), k..k + 1))
        .collect();
    QuadraticBasis::new(features, STATE_DIM)
}

fn state() -> impl Strategy<Value = Vec<f64>> {
    prop::collection::vec(-3.0f64..3.0, STATE_DIM).prop_map(|mut x| {
        // Load angles within +-80 degrees.
        x[6] *= 0.45;
        x[7] *= 0.45;
        x
    })
}

/// Weights that are sometimes all zero (theta = 0, the first iteration).
fn weights() -> impl Strategy<Value = Vec<f64>> {
    prop_oneof![
        Just(vec![0.0; STATE_DIM]),
        prop::collection::vec(-100.0f64..1.0, STATE_DIM),
    ]
}

fn axis() -> impl Strategy<Value = Vec<f64>> {
    // Longer than one piece of the last axis (32) now and then.
    prop::collection::vec(-4.0f64..4.0, 1..40)
}

proptest! {
    #![proptest_config(ProptestConfig::with_cases(256))]

    #[test]
    fn the_cargo_grid_equals_its_samples_bit_for_bit(
        x in state(),
        w in weights(),
        axes in (axis(), axis(), axis()),
        printed in any::<bool>(),
    ) {
        let system = CargoSystem::new(CargoParams {
            swing_step: if printed { SwingStep::PrintedEq16 } else { SwingStep::SemiImplicit },
            ..CargoParams::default()
        })
        .unwrap();
        let prepared = system.prepare(&x);
        let basis = per_component_basis();
        let value = basis.bind(&w);
        let weights = value.diagonal_weights().expect("a diagonal V");
        let (ux, uy, uz) = (&axes.0, &axes.1, &axes.2);
        let mut out = vec![f64::NAN; ux.len() * uy.len() * uz.len()];
        prop_assert!(system.diagonal_value_on_grid(&prepared, weights, &[ux, uy, uz], &mut out));
        let mut x_next = [0.0; STATE_DIM];
        let mut flat = 0;
        for &a in ux {
            for &b in uy {
                for &c in uz {
                    system.step_prepared(&prepared, &[a, b, c], &mut x_next);
                    let one = value.value(&x_next);
                    prop_assert_eq!(out[flat].to_bits(), one.to_bits(), "u = {:?}", [a, b, c]);
                    flat += 1;
                }
            }
        }
    }
}

#[test]
fn the_cargo_grid_refuses_what_it_cannot_answer() {
    let system = CargoSystem::new(CargoParams::default()).unwrap();
    let prepared = system.prepare(&[0.1; STATE_DIM]);
    let axis = [0.0, 1.0];
    let mut out = [7.0; 4];
    // Weights over fewer components than the state, a 2-D grid, and an
    // `out` that is not the grid's length.
    assert!(!system.diagonal_value_on_grid(
        &prepared,
        &[1.0; 4],
        &[&axis, &axis, &axis[..1]],
        &mut out
    ));
    assert!(!system.diagonal_value_on_grid(
        &prepared,
        &[1.0; STATE_DIM],
        &[&axis, &axis],
        &mut out
    ));
    assert!(!system.diagonal_value_on_grid(
        &prepared,
        &[1.0; STATE_DIM],
        &[&axis, &axis, &axis],
        &mut out
    ));
    assert_eq!(out, [7.0; 4], "nothing written");
}

/// Discrete and HOOT decide the same through the grid path as sampling
/// `Q` one input at a time, with the same sample counts.
#[test]
fn discrete_and_hoot_decide_the_same_through_the_grid() {
    let p = CargoExperimentParams::default();
    let task = p.task().unwrap();
    let mut rng = StdRng::seed_from_u64(3);
    let thetas = [
        [0.0; 4],
        [-23.3, -0.3, -80.0, -0.6],
        [-1.0, -5.0, -0.2, -9.0],
    ];
    for kind in [PolicyKind::Discrete, PolicyKind::Hoot] {
        for points in [2, 7, p.policy(kind).params.discrete_points] {
            let mut policy = p.policy(kind);
            policy.params = PolicyParams {
                discrete_points: points,
                hoot_points: points,
                ..policy.params
            };
            let plan = policy.plan(task.system().input_bounds());
            for theta in &thetas {
                let mut decider = Decider::new(&task, &plan, theta);
                for _ in 0..20 {
                    let x: Vec<f64> = (0..STATE_DIM)
                        .map(|k| {
                            let half = task.sampling_box().upper[k];
                            half * (2.0 * rand::RngExt::random::<f64>(&mut rng) - 1.0)
                        })
                        .collect();
                    let mut u_grid = [0.0; 3];
                    let grid = decider.decide_at(&x, &mut rng, &mut u_grid);
                    let (system, value) = (task.system(), task.basis().bind(theta));
                    let mut x_next = [0.0; STATE_DIM];
                    let mut one_at_a_time = |u: &[f64]| {
                        system.step(&x, u, &mut x_next);
                        value.value(&x_next)
                    };
                    let mut u_one = [0.0; 3];
                    let one = plan.decide_into(&mut one_at_a_time, &mut rng, &mut u_one);
                    assert_eq!(u_grid, u_one, "{kind:?} at {points} points, x = {x:?}");
                    assert_eq!(grid.q.to_bits(), one.q.to_bits());
                    assert_eq!(grid.samples, one.samples);
                }
            }
        }
    }
}
