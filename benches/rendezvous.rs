//! Rendezvous benchmarks (issue 5): one decision against d_u = 3 N + 2 M
//! for the rendezvous family (N vehicles with loads, M ground robots, from
//! their start state), for the axial policies at every size and Discrete
//! and HOOT, the baselines, where their grids stay within a million samples
//! (d_u = 5), in the same run.
//!
//! `cargo bench --no-default-features --bench rendezvous`

use cafvi_lab::experiment::rendezvous::RendezvousExperimentParams;
use cafvi_lab::policy::PolicyKind;
use cafvi_lab::system::ControlAffine;
use cafvi_lab::task::{Decider, Task};
use criterion::{criterion_group, criterion_main, BenchmarkId, Criterion};
use rand::rngs::StdRng;
use rand::SeedableRng;
use std::hint::black_box;
use std::time::Duration;

/// (N, M): d_u = 5, 8, 13, 20, 30, 40.
const SIZES: [(usize, usize); 6] = [(1, 1), (2, 1), (3, 2), (4, 4), (8, 3), (10, 5)];

fn decision(c: &mut Criterion) {
    let mut group = c.benchmark_group("rendezvous_decision");
    group
        .warm_up_time(Duration::from_millis(500))
        .measurement_time(Duration::from_secs(2));
    for (n, m) in SIZES {
        let mut p = RendezvousExperimentParams::default();
        p.task.model.vehicles = n;
        p.task.model.robots = m;
        let task = p.task().unwrap();
        let x = task.start_state();
        let theta = [-20.0, -3.0, -200.0, -3.5, -13.0];
        let d_u = p.input_dim();
        for kind in PolicyKind::PAPER {
            if p.skip_reason(kind).is_some() {
                continue;
            }
            let policy = p.policy(kind);
            let mut rng = StdRng::seed_from_u64(0);
            // As the learner and the planner decide: theta fixed, a new state.
            let plan = policy.plan(task.system().input_bounds());
            let mut decider = Decider::new(&task, &plan, &theta);
            let mut u = vec![0.0; d_u];
            group.bench_with_input(BenchmarkId::new(kind.key(), d_u), &x, |b, x| {
                b.iter(|| decider.decide_at(black_box(x), &mut rng, &mut u))
            });
        }
    }
    group.finish();
}

criterion_group!(benches, decision);
criterion_main!(benches);
