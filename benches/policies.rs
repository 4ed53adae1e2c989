//! Policy benchmarks (issue 3), baselines in the same run so the ratios hold
//! on a noisy machine:
//! - one decision on a d_u = 3 quadratic for every policy;
//! - the Fig. 3 grid (201 x 181 cells, three policies);
//! - the axial policies at d_u = 1, 8, 64, 512 (linear in d_u).
//!
//! `cargo bench --no-default-features --bench policies`

use cafvi_lab::experiment::fig3::{self, Fig3Params};
use cafvi_lab::experiment::fig4::{self, RankOneQuadratic};
use cafvi_lab::policy::{InputBox, Policy, PolicyKind};
use criterion::{criterion_group, criterion_main, BenchmarkId, Criterion, Throughput};
use rand::rngs::StdRng;
use rand::SeedableRng;
use std::hint::black_box;
use std::time::Duration;

fn problem(d_u: usize) -> (InputBox, RankOneQuadratic) {
    fig4::problem(d_u, &mut StdRng::seed_from_u64(42)).unwrap()
}

fn decision_d3(c: &mut Criterion) {
    let (bounds, q) = problem(3);
    let mut group = c.benchmark_group("decision_d3");
    for kind in PolicyKind::ALL {
        let mut rng = StdRng::seed_from_u64(0);
        let policy = Policy::new(kind);
        let plan = policy.plan(&bounds);
        let mut u = [0.0; 3];
        group.bench_function(kind.key(), |b| {
            b.iter(|| fig4::decide(&plan, black_box(&q), &mut rng, &mut u))
        });
    }
    group.finish();
}

fn fig3_grid(c: &mut Criterion) {
    let params = Fig3Params::default();
    let mut group = c.benchmark_group("fig3_grid");
    group
        .sample_size(20)
        .measurement_time(Duration::from_secs(5));
    group.bench_function("201x181_three_policies", |b| {
        b.iter(|| fig3::compute(black_box(&params), |_| {}).unwrap())
    });
    group.finish();
}

fn axial_scaling(c: &mut Criterion) {
    let mut group = c.benchmark_group("axial_decision_by_d_u");
    for d_u in [1usize, 8, 64, 512] {
        let (bounds, q) = problem(d_u);
        group.throughput(Throughput::Elements(d_u as u64));
        for kind in PolicyKind::AXIAL {
            let mut rng = StdRng::seed_from_u64(0);
            let policy = Policy::new(kind);
            let plan = policy.plan(&bounds);
            let mut u = vec![0.0; d_u];
            group.bench_with_input(BenchmarkId::new(kind.key(), d_u), &d_u, |b, _| {
                b.iter(|| fig4::decide(&plan, black_box(&q), &mut rng, &mut u))
            });
        }
    }
    group.finish();
}

criterion_group!(benches, decision_d3, fig3_grid, axial_scaling);
criterion_main!(benches);
