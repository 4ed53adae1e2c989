//! The inner loop is allocation-free: once a [`Decider`] is made, a decision
//! allocates nothing, on the paper's deterministic eq. (12) and on the
//! stochastic model (process noise on every sample of Q, the least-squares
//! axis maximum over k = 7 samples) alike, counted by a global allocator
//! per thread (the test harness's own thread may allocate meanwhile, for
//! instance when it first waits on its channel).

use cafvi_lab::experiment::cargo::CargoExperimentParams;
use cafvi_lab::policy::PolicyKind;
use cafvi_lab::system::cargo::STATE_DIM;
use cafvi_lab::system::noise::NoiseModel;
use cafvi_lab::system::ControlAffine;
use cafvi_lab::task::{Decider, Task};
use rand::rngs::StdRng;
use rand::SeedableRng;
use std::alloc::{GlobalAlloc, Layout, System};
use std::cell::Cell;

struct Counting;

thread_local! {
    /// This thread's allocations so far (const-initialised: reading it
    /// allocates nothing).
    static ALLOCATIONS: Cell<usize> = const { Cell::new(0) };
}

/// The allocations this thread has made so far.
fn allocations() -> usize {
    ALLOCATIONS.with(Cell::get)
}

unsafe impl GlobalAlloc for Counting {
    unsafe fn alloc(&self, layout: Layout) -> *mut u8 {
        // A thread being torn down has no counter left; it is not counted.
        let _ = ALLOCATIONS.try_with(|n| n.set(n.get() + 1));
        unsafe { System.alloc(layout) }
    }
    unsafe fn dealloc(&self, ptr: *mut u8, layout: Layout) {
        unsafe { System.dealloc(ptr, layout) }
    }
}

#[global_allocator]
static GLOBAL: Counting = Counting;

#[test]
fn a_decision_allocates_nothing_exact_or_noisy() {
    let p = CargoExperimentParams::default();
    let task = p.task().unwrap();
    let theta = [-23.3, -0.45, -47.3, -0.58];
    let mut x = vec![0.0; STATE_DIM];
    x[0] = -2.0;
    x[1] = 1.5;
    x[6] = 0.1;
    let prepared = task.system().prepare(&x);
    let noise = NoiseModel::uniform(STATE_DIM, 1e-3, 0.0);
    // The counter counts: one boxed value is one allocation.
    let probe = allocations();
    drop(std::hint::black_box(Box::new(1u64)));
    assert_eq!(allocations() - probe, 1, "the allocator counts this thread");
    for kind in PolicyKind::AXIAL {
        let count = |noisy: bool| {
            let mut policy = p.policy(kind);
            let mut noise_rng = StdRng::seed_from_u64(1);
            let mut rng = StdRng::seed_from_u64(2);
            if noisy {
                policy.params.axis_samples = 7;
            }
            let plan = policy.plan(task.system().input_bounds());
            let mut decider = Decider::new(&task, &plan, &theta);
            let mut u = [0.0; 3];
            let before = allocations();
            let decision = decider.decide_into(
                &prepared,
                noisy.then_some((&noise, &mut noise_rng)),
                &mut rng,
                &mut u,
            );
            let after = allocations();
            (after - before, decision.samples)
        };
        let (plain, plain_samples) = count(false);
        let (noisy, noisy_samples) = count(true);
        assert!(noisy_samples > plain_samples, "{kind}: k = 7 samples more");
        assert_eq!(plain, 0, "{kind}: allocations per exact decision");
        assert_eq!(noisy, 0, "{kind}: allocations per noisy decision");
    }
}
