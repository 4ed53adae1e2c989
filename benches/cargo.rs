//! Cargo delivery benchmarks (issue 4): one model step (the cost of one
//! sample of Q), one decision per policy on the cargo model, a full
//! learning run, and one Table 3 trial per axial policy. Discrete and HOOT
//! are the baselines, measured in the same run.
//!
//! `cargo bench --no-default-features --bench cargo`

use cafvi_lab::experiment::cargo::{self, CargoExperimentParams};
use cafvi_lab::experiment::timing;
use cafvi_lab::policy::PolicyKind;
use cafvi_lab::system::ControlAffine;
use cafvi_lab::task::{Decider, Task};
use criterion::{criterion_group, criterion_main, Criterion, Throughput};
use rand::rngs::StdRng;
use rand::SeedableRng;
use std::hint::black_box;
use std::time::{Duration, Instant};

/// A viable theta of the order the learner finds.
const THETA: [f64; 4] = [-23.3, -0.3, -80.0, -0.6];

fn decision(c: &mut Criterion) {
    let p = CargoExperimentParams::default();
    let task = p.task().unwrap();
    let x = [-1.2, 0.8, 0.9, 0.4, -0.3, 0.1, 0.05, -0.08, 0.3, -0.2];
    let mut group = c.benchmark_group("cargo_decision");
    for kind in PolicyKind::PAPER {
        let policy = p.policy(kind);
        let mut rng = StdRng::seed_from_u64(0);
        // As the learner and the planner decide: theta fixed, a new state.
        let plan = policy.plan(task.system().input_bounds());
        let mut decider = Decider::new(&task, &plan, &THETA);
        let mut u = [0.0; 3];
        group.bench_function(kind.key(), |b| {
            b.iter(|| decider.decide_at(black_box(&x), &mut rng, &mut u))
        });
    }
    group.finish();
}

/// Samples of Q back to back (`timing::model_step_batch`): a decision's
/// physical limit is its samples times the time per sample.
fn model_step(c: &mut Criterion) {
    let p = CargoExperimentParams::default();
    let task = p.task().unwrap();
    let x = [-1.2, 0.8, 0.9, 0.4, -0.3, 0.1, 0.05, -0.08, 0.3, -0.2];
    let prepared = task.system().prepare(&x);
    let value = task.basis().bind(&THETA);
    let inputs = timing::model_step_inputs();
    let mut group = c.benchmark_group("cargo_model_step");
    group.throughput(Throughput::Elements(timing::MODEL_STEP_BATCH as u64));
    group.bench_function(
        format!("step_and_value_x{}", timing::MODEL_STEP_BATCH),
        |b| b.iter(|| timing::model_step_batch(&task, &prepared, &value, black_box(&inputs))),
    );
    group.finish();
    // Discrete's grid from one state, answered at once
    // (`timing::model_grid`): the cost of one of Discrete's or HOOT's samples.
    let axes = timing::model_grid_axes(task.system().input_bounds());
    let mut out = vec![0.0; timing::MODEL_GRID_POINTS.pow(3)];
    let mut group = c.benchmark_group("cargo_model_grid");
    group.throughput(Throughput::Elements(out.len() as u64));
    group.bench_function(format!("discrete_{}^3", timing::MODEL_GRID_POINTS), |b| {
        b.iter(|| {
            timing::model_grid(&task, &prepared, &value, black_box(&axes), &mut out);
            black_box(&out);
        })
    });
    group.finish();
}

fn learning(c: &mut Criterion) {
    let mut group = c.benchmark_group("cargo_learning_run");
    group
        .sample_size(10)
        .measurement_time(Duration::from_secs(8));
    let p = CargoExperimentParams::default();
    group.bench_function("convex_sum_resampled_300", |b| {
        b.iter(|| cargo::learn(&p, PolicyKind::ConvexSum, black_box(1)).unwrap())
    });
    let mut fixed = CargoExperimentParams::default();
    fixed.learn.resample_states = false;
    group.bench_function("convex_sum_fixed_set", |b| {
        b.iter(|| cargo::learn(&fixed, PolicyKind::ConvexSum, black_box(1)).unwrap())
    });
    group.finish();
}

fn table3_trial(c: &mut Criterion) {
    let mut group = c.benchmark_group("cargo_table3_trial");
    group
        .sample_size(10)
        .measurement_time(Duration::from_secs(8));
    let p = CargoExperimentParams::default();
    let origin = Instant::now();
    let now = || origin.elapsed().as_secs_f64();
    for kind in PolicyKind::AXIAL {
        group.bench_function(kind.key(), |b| {
            b.iter(|| cargo::trial(&p, kind, black_box(3), &now).unwrap())
        });
    }
    // The three learned together on shared state sets, as `cafvi table3` runs them.
    group.bench_function("axial_together", |b| {
        b.iter(|| cargo::trials(&p, &PolicyKind::AXIAL, black_box(3), &now).unwrap())
    });
    group.finish();
}

criterion_group!(benches, model_step, decision, learning, table3_trial);
criterion_main!(benches);
