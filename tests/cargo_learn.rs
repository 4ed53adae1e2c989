//! CAFVI, Algorithm 1: determinism, a linear-quadratic case with a known
//! fixed point, divergence, viability, and the learner's generic reuse.

use cafvi_lab::experiment::cargo::{self, CargoExperimentParams};
use cafvi_lab::learn::{FitRule, LearnParams, LearnStatus, Learner};
use cafvi_lab::policy::{InputBox, Policy, PolicyKind};
use cafvi_lab::system::ControlAffine;
use cafvi_lab::task::{StateBox, Task};
use cafvi_lab::value::{Feature, QuadraticBasis};

/// A small, quick cargo configuration for tests.
fn quick() -> CargoExperimentParams {
    let mut p = CargoExperimentParams::default();
    p.learn.n_s = 200;
    p.learn.max_iterations = 60;
    p
}

#[test]
fn seeded_learning_is_bit_identical() {
    let p = quick();
    let a = cargo::learn(&p, PolicyKind::ConvexSum, 7).unwrap();
    let b = cargo::learn(&p, PolicyKind::ConvexSum, 7).unwrap();
    let bits = |t: &[f64]| t.iter().map(|v| v.to_bits()).collect::<Vec<_>>();
    assert_eq!(bits(&a.theta), bits(&b.theta));
    assert_eq!(a.iterations, b.iterations);
    let c = cargo::learn(&p, PolicyKind::ConvexSum, 8).unwrap();
    assert_ne!(
        bits(&a.theta),
        bits(&c.theta),
        "another seed draws another state set"
    );
}

/// `x1' = a x1 + b u` (controllable), `x2' = c x2` (drift only); reward
/// `-x1^2 - x2^2`; features `[x1^2, x2^2]`. With a wide input box the axis
/// maximum is deadbeat (`x1' = 0`), so the fixed point is
/// `theta = [-1, -1 / (1 - gamma c^2)]`.
#[derive(Clone)]
struct LinearQuadratic {
    a: f64,
    b: f64,
    c: f64,
    reward_nan: bool,
    bounds: InputBox,
    basis: QuadraticBasis,
    sampling: StateBox,
}

impl LinearQuadratic {
    fn new(a: f64, b: f64, c: f64) -> Self {
        Self {
            a,
            b,
            c,
            reward_nan: false,
            bounds: InputBox::symmetric(1, 1e3).unwrap(),
            basis: QuadraticBasis::new(
                vec![Feature::block("x1^2", 0..1), Feature::block("x2^2", 1..2)],
                2,
            ),
            sampling: StateBox::symmetric(&[1.0, 1.0]),
        }
    }
}

impl ControlAffine for LinearQuadratic {
    type Prepared = [f64; 2];
    fn state_dim(&self) -> usize {
        2
    }
    fn input_bounds(&self) -> &InputBox {
        &self.bounds
    }
    fn dt_s(&self) -> f64 {
        1.0
    }
    fn prepare(&self, x: &[f64]) -> [f64; 2] {
        [x[0], x[1]]
    }
    fn step_prepared(&self, x: &[f64; 2], u: &[f64], out: &mut [f64]) {
        out[0] = self.a * x[0] + self.b * u[0];
        out[1] = self.c * x[1];
    }
}

impl Task for LinearQuadratic {
    type System = Self;
    fn system(&self) -> &Self {
        self
    }
    fn basis(&self) -> &QuadraticBasis {
        &self.basis
    }
    fn reward(&self, x: &[f64]) -> f64 {
        if self.reward_nan {
            f64::NAN
        } else {
            -x[0] * x[0] - x[1] * x[1]
        }
    }
    fn in_goal(&self, x: &[f64]) -> bool {
        x.iter().all(|v| v.abs() < 1e-3)
    }
    fn sampling_box(&self) -> &StateBox {
        &self.sampling
    }
}

#[test]
fn linear_quadratic_case_converges_to_its_known_fixed_point() {
    let (gamma, c) = (0.9, 0.9);
    let params = LearnParams {
        gamma,
        n_s: 50,
        max_iterations: 500,
        eps_relative: 1e-12,
        ..LearnParams::default()
    };
    for kind in [
        PolicyKind::ConvexSum,
        PolicyKind::Manhattan,
        PolicyKind::AxialSum,
    ] {
        let learner = Learner::new(
            LinearQuadratic::new(1.2, 0.5, c),
            Policy::new(kind),
            params.clone(),
            3,
        )
        .unwrap();
        let outcome = learner.run();
        assert_eq!(outcome.status, LearnStatus::Converged, "{kind}");
        assert!(outcome.viable);
        let expected = [-1.0, -1.0 / (1.0 - gamma * c * c)];
        for (t, e) in outcome.theta.iter().zip(expected) {
            assert!(
                (t - e).abs() < 1e-8,
                "{kind}: theta {:?}, expected {expected:?}",
                outcome.theta
            );
        }
    }
}

#[test]
fn expanding_drift_is_flagged_as_divergence() {
    // x2' = 2 x2 and gamma c^2 = 3.6 > 1: value iteration grows without bound.
    let task = LinearQuadratic::new(1.0, 1.0, 2.0);
    let params = LearnParams {
        gamma: 0.9,
        n_s: 50,
        max_iterations: 1000,
        ..LearnParams::default()
    };
    let mut learner = Learner::new(task, Policy::new(PolicyKind::ConvexSum), params, 1).unwrap();
    while learner.step().is_some() {}
    assert!(
        matches!(learner.status(), LearnStatus::Diverged(r) if r.contains("runaway")),
        "{:?}",
        learner.status()
    );
    assert!(learner.iteration() < 100);
    assert!(
        !learner.viable(),
        "a diverged theta is never viable, whatever its signs"
    );
}

#[test]
fn non_finite_estimates_are_flagged_as_divergence() {
    let mut task = LinearQuadratic::new(1.0, 1.0, 0.5);
    task.reward_nan = true;
    let params = LearnParams {
        n_s: 20,
        ..LearnParams::default()
    };
    let outcome = Learner::new(task, Policy::new(PolicyKind::ConvexSum), params, 1)
        .unwrap()
        .run();
    assert!(matches!(outcome.status, LearnStatus::Diverged(r) if r.contains("non-finite")));
    assert!(!outcome.viable);
    assert_eq!(outcome.iterations, 1);
}

#[test]
fn steppable_learner_reports_each_iteration() {
    let mut p = quick();
    // Without the min(z, 0)^2 term the reward lies in the span of F.
    p.task.reward.negative_z = 0.0;
    let c = p.task.reward.clone();
    let mut learner = Learner::new(
        p.task().unwrap(),
        p.policy(PolicyKind::ConvexSum),
        p.learn.clone(),
        1,
    )
    .unwrap();
    let first = learner.step().unwrap();
    assert_eq!(first.iteration, 1);
    // theta_0 = 0: every axis is flat, u = 0, and theta_1 fits the reward alone.
    let expected = [-c.position, -c.velocity, -c.swing, -c.swing_rate];
    for (t, e) in first.theta.iter().zip(expected) {
        assert!(
            (t - e).abs() < 1e-9,
            "theta_1 {:?}, expected {expected:?}",
            first.theta
        );
    }
    assert!(first.residual < 1e-9 && first.mean_value < 0.0);
    let second = learner.step().unwrap();
    assert_eq!(second.iteration, 2);
    assert!(
        second.residual > 0.0,
        "the swing's nonlinearity leaves a residual"
    );
    assert_eq!(learner.theta_history().len(), 3);
    assert_eq!(learner.curve().len(), 2);
}

#[test]
fn sign_constrained_fit_is_viable_by_construction() {
    let mut p = quick();
    p.learn.fit = FitRule::SignConstrained { margin: 1e-6 };
    for seed in 0..3 {
        let outcome = cargo::learn(&p, PolicyKind::ConvexSum, seed).unwrap();
        assert!(
            outcome.theta.iter().all(|t| *t <= -1e-6),
            "{:?}",
            outcome.theta
        );
        assert!(outcome.viable);
    }
}

#[test]
fn an_iteration_split_into_parts_gives_the_same_theta() {
    let mut p = quick();
    p.learn.n_s = 60;
    p.learn.max_iterations = 4;
    for kind in [PolicyKind::ConvexSum, PolicyKind::Discrete] {
        let new = || Learner::new(p.task().unwrap(), p.policy(kind), p.learn.clone(), 5).unwrap();
        let whole = new().run();
        let mut parts = new();
        let mut completed = 0;
        let mut calls = 0;
        while !parts.is_finished() {
            calls += 1;
            let before = parts.iteration_progress();
            match parts.advance(7) {
                Some(step) => {
                    completed += 1;
                    assert_eq!(step.iteration, completed);
                    assert_eq!(parts.iteration_progress(), 0.0);
                }
                None => assert!(parts.iteration_progress() > before, "{kind}: no progress"),
            }
        }
        // 60 states in parts of 7: 9 calls per iteration.
        assert_eq!(calls, 4 * 9, "{kind}");
        let split = parts.outcome();
        let bits = |t: &[f64]| t.iter().map(|v| v.to_bits()).collect::<Vec<_>>();
        assert_eq!(bits(&whole.theta), bits(&split.theta), "{kind}");
        assert_eq!(whole.curve, split.curve, "{kind}");
        assert_eq!(whole.samples, split.samples, "{kind}");
    }
}
