//! Core timings that run the same way natively and in the browser, so that
//! wasm can be held against native per case (issue 7). Criterion does not
//! run in wasm; this is a small batch timer on a clock the caller gives
//! (`std::time::Instant` natively, `performance.now()` in the browser).
//!
//! Each case is run in batches of at least `min_batch_s`; the median over
//! batches of the time per operation is reported.
//!
//! - natively: `cargo bench --no-default-features --bench wasm_native`;
//! - in the browser: the lab's page with the hash `#bench`
//!   (`node tests/browser/bench.mjs dist`, which also compares the two).

use crate::experiment::cargo::{self, CargoExperimentParams};
use crate::experiment::fig3::{self, Fig3Params};
use crate::experiment::fig4;
use crate::policy::{Policy, PolicyError, PolicyKind};
use crate::system::ControlAffine;
use crate::task::{Decider, Task};
use rand::rngs::StdRng;
use rand::SeedableRng;
use serde::{Deserialize, Serialize};
use std::hint::black_box;

/// One case's timing.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
pub struct Timing {
    /// The case, e.g. `"decision_d3/convex_sum"`.
    pub name: String,
    /// The median time of one operation, in ns.
    pub median_ns: f64,
    /// One operation's time in the fastest batch, in ns: the estimate least
    /// moved by other work on the machine (a batch is only ever slowed), so
    /// the one two runs minutes apart compare best.
    pub fastest_ns: f64,
    /// Operations timed in all.
    pub operations: u64,
}

/// How long each case is timed.
#[derive(Clone, Copy, Debug, PartialEq, Serialize, Deserialize)]
pub struct TimingPlan {
    /// The shortest batch, in s (longer than the clock's resolution).
    pub min_batch_s: f64,
    /// Batches per case.
    pub batches: usize,
}

impl Default for TimingPlan {
    fn default() -> Self {
        Self {
            min_batch_s: 0.02,
            batches: 11,
        }
    }
}

/// A viable cargo theta of the order the learner finds.
const CARGO_THETA: [f64; 4] = [-23.3, -0.3, -80.0, -0.6];

/// A cargo state away from the goal.
const CARGO_STATE: [f64; 10] = [-1.2, 0.8, 0.9, 0.4, -0.3, 0.1, 0.05, -0.08, 0.3, -0.2];

/// Samples of Q per [`model_step_batch`].
pub const MODEL_STEP_BATCH: usize = 16;

/// Inputs spread over the cargo input box, for [`model_step_batch`].
pub fn model_step_inputs() -> [[f64; 3]; MODEL_STEP_BATCH] {
    std::array::from_fn(|j| {
        let s = j as f64 / (MODEL_STEP_BATCH - 1) as f64;
        [3.0 * (2.0 * s - 1.0), 1.5 - 3.0 * s * s, 2.0 * s - 1.0]
    })
}

/// One sample of Q per input, back to back as a decision takes them: a
/// model step from a prepared state and `theta^T F` of the next state
/// (eq. 4 and 7). Its time over [`MODEL_STEP_BATCH`] is the cost of a
/// sample when samples follow one another (a throughput), the least a
/// decision can spend per sample: a decision's physical limit is its
/// samples times that.
pub fn model_step_batch(
    task: &crate::task::cargo::CargoTask,
    prepared: &<crate::system::cargo::CargoSystem as ControlAffine>::Prepared,
    value: &crate::value::BoundValue,
    inputs: &[[f64; 3]; MODEL_STEP_BATCH],
) -> f64 {
    let mut x_next = [0.0; 10];
    let mut sum = 0.0;
    for u in inputs {
        task.system().step_prepared(prepared, u, &mut x_next);
        sum += value.value(&x_next);
    }
    sum
}

/// Values per axis of [`model_grid`]'s grid: Discrete's (13 in the paper).
pub const MODEL_GRID_POINTS: usize = 13;

/// The axes of Discrete's grid over an input box, for [`model_grid`].
pub fn model_grid_axes(bounds: &crate::policy::InputBox) -> [[f64; MODEL_GRID_POINTS]; 3] {
    std::array::from_fn(|i| {
        let (lower, upper) = (bounds.lower()[i], bounds.upper()[i]);
        std::array::from_fn(|k| lower + (upper - lower) * k as f64 / (MODEL_GRID_POINTS - 1) as f64)
    })
}

/// Q at every input of a `MODEL_GRID_POINTS^3` grid from one prepared state,
/// as Discrete asks for it (the model's grid path,
/// [`ControlAffine::diagonal_value_on_grid`]): its time over the grid's
/// inputs is the cost of one of Discrete's or HOOT's samples. The values
/// are written to `out`.
pub fn model_grid(
    task: &crate::task::cargo::CargoTask,
    prepared: &<crate::system::cargo::CargoSystem as ControlAffine>::Prepared,
    value: &crate::value::BoundValue,
    axes: &[[f64; MODEL_GRID_POINTS]; 3],
    out: &mut [f64],
) {
    let weights = value.diagonal_weights().unwrap_or(&[]);
    let axes = [&axes[0][..], &axes[1][..], &axes[2][..]];
    let answered = task
        .system()
        .diagonal_value_on_grid(prepared, weights, &axes, out);
    assert!(answered, "the cargo model answers a grid");
}

/// Times every case with `now` (seconds from any origin); `progress` gets
/// each case's name before it runs.
pub fn run_all(
    plan: TimingPlan,
    now: &dyn Fn() -> f64,
    progress: &mut dyn FnMut(&str),
) -> Result<Vec<Timing>, PolicyError> {
    let mut out = Vec::new();
    let mut time = |name: String, op: &mut dyn FnMut()| {
        progress(&name);
        out.push(time_case(name, plan, now, op));
    };
    let (bounds, q) = fig4::problem(3, &mut StdRng::seed_from_u64(42))?;
    for kind in PolicyKind::PAPER {
        let mut rng = StdRng::seed_from_u64(0);
        let policy = Policy::new(kind);
        let plan = policy.plan(&bounds);
        let mut u = [0.0; 3];
        time(format!("decision_d3/{}", kind.key()), &mut || {
            black_box(fig4::decide(&plan, black_box(&q), &mut rng, &mut u));
        });
    }
    let params = CargoExperimentParams::default();
    let task = params.task()?;
    let prepared = task.system().prepare(&CARGO_STATE);
    let value = task.basis().bind(&CARGO_THETA);
    let inputs = model_step_inputs();
    time(format!("cargo_model_step_x{MODEL_STEP_BATCH}"), &mut || {
        black_box(model_step_batch(
            &task,
            &prepared,
            &value,
            black_box(&inputs),
        ));
    });
    let axes = model_grid_axes(task.system().input_bounds());
    let mut grid = vec![0.0; MODEL_GRID_POINTS.pow(3)];
    time(
        format!("cargo_model_grid_{MODEL_GRID_POINTS}^3"),
        &mut || {
            model_grid(&task, &prepared, &value, black_box(&axes), &mut grid);
            black_box(&grid);
        },
    );
    for kind in [PolicyKind::ConvexSum, PolicyKind::Discrete] {
        let policy = params.policy(kind);
        let mut rng = StdRng::seed_from_u64(0);
        // As the learner and the planner decide: theta fixed, a new state.
        let plan = policy.plan(task.system().input_bounds());
        let mut decider = Decider::new(&task, &plan, &CARGO_THETA);
        let mut u = [0.0; 3];
        time(format!("cargo_decision/{}", kind.key()), &mut || {
            black_box(decider.decide_at(black_box(&CARGO_STATE), &mut rng, &mut u));
        });
    }
    // Both are valid (checked before timing), so the results are only kept.
    cargo::learn(&params, PolicyKind::ConvexSum, 1)?;
    time("cargo_learning_run/convex_sum".into(), &mut || {
        black_box(cargo::learn(&params, PolicyKind::ConvexSum, 1).ok());
    });
    // The same 300 iterations on one state set, drawn once: the difference
    // is the 299 other draws (Algorithm 1's line 5).
    let mut one_set = params.clone();
    one_set.learn.resample_states = false;
    one_set.learn.eps_relative = 0.0;
    cargo::learn(&one_set, PolicyKind::ConvexSum, 1)?;
    time("cargo_learning_run/convex_sum_one_set".into(), &mut || {
        black_box(cargo::learn(&one_set, PolicyKind::ConvexSum, 1).ok());
    });
    let fig3_params = Fig3Params::default();
    fig3_params.validate()?;
    time("fig3_grid".into(), &mut || {
        black_box(fig3::compute(&fig3_params, |_| {}).ok());
    });
    Ok(out)
}

/// Times `op` in `plan.batches` batches, each of a number of operations
/// found to last at least `plan.min_batch_s`.
fn time_case(
    name: String,
    plan: TimingPlan,
    now: &dyn Fn() -> f64,
    op: &mut dyn FnMut(),
) -> Timing {
    // Warm up and find a batch size: double until one batch is long enough.
    let mut batch: u64 = 1;
    loop {
        let t0 = now();
        for _ in 0..batch {
            op();
        }
        if now() - t0 >= plan.min_batch_s || batch >= 1 << 30 {
            break;
        }
        batch *= 2;
    }
    let mut per_op_ns: Vec<f64> = (0..plan.batches.max(1))
        .map(|_| {
            let t0 = now();
            for _ in 0..batch {
                op();
            }
            (now() - t0) * 1e9 / batch as f64
        })
        .collect();
    per_op_ns.sort_by(f64::total_cmp);
    Timing {
        name,
        median_ns: per_op_ns[per_op_ns.len() / 2],
        fastest_ns: per_op_ns[0],
        operations: batch * per_op_ns.len() as u64,
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn a_batch_lasts_at_least_the_minimum_on_a_fake_clock() {
        // Each operation advances the fake clock by 1 ms.
        let clock = std::cell::Cell::new(0.0);
        let plan = TimingPlan {
            min_batch_s: 0.01,
            batches: 3,
        };
        let t = time_case("fake".into(), plan, &|| clock.get(), &mut || {
            clock.set(clock.get() + 1e-3)
        });
        assert!((t.median_ns - 1e6).abs() < 1e-3, "{t:?}");
        assert!((t.fastest_ns - 1e6).abs() < 1e-3, "{t:?}");
        // 16 operations per batch is the first power of two over 10 ms.
        assert_eq!(t.operations, 16 * 3);
    }
}
