//! Fig. 4 measured in the running lab: the time of one decision of each
//! policy against the input dimension d_u, on the core's random concave
//! quadratics ([`crate::experiment::fig4`]). The core never reads the clock;
//! this module times batches of decisions with `web_time` (the browser's
//! `performance.now()` on wasm32), a few batches per frame within a budget.
//! A dimension whose single decision would not fit in a frame's budget is
//! skipped, with the reason, and so are the larger ones of that policy.
//!
//! A browser's clock is coarse (Chromium's `performance.now()` ticks in
//! steps of about 0.1 ms without cross-origin isolation), so a batch is
//! grown until it takes [`BATCH_TIME`]; shorter batches only calibrate its
//! size and are not reported.

use crate::experiment::fig4::{self, RankOneQuadratic};
use crate::policy::{DecisionPlan, Policy, PolicyKind, PolicyParams};
use rand::rngs::StdRng;
use rand::SeedableRng;
use web_time::{Duration, Instant};

/// Random problems per dimension, decided in turn.
const PROBLEMS: usize = 8;
/// Decision time gathered per measurement before it is reported.
const MEASURE_TIME: Duration = Duration::from_millis(20);
/// Batches per measurement at least (the reported time is their median).
const MIN_BATCHES: usize = 5;
/// A batch is grown until it takes at least this long: twenty ticks of a
/// browser's coarsest clock.
pub const BATCH_TIME: Duration = Duration::from_millis(2);
/// The largest batch, so that even a clock that never ticks cannot make a
/// batch run for long.
const MAX_BATCH: u64 = 1 << 20;

/// Where one (policy, d_u) measurement stands.
#[derive(Clone, Debug, PartialEq)]
pub enum Status {
    /// Not started.
    Waiting,
    /// Batches are being timed.
    Measuring,
    /// The median time of one decision over the batches (s).
    Done(f64),
    /// Not measured, and why.
    Skipped(String),
}

/// One point of Fig. 4.
#[derive(Clone, Debug)]
pub struct Measurement {
    /// The policy.
    pub kind: PolicyKind,
    /// The input dimension.
    pub d_u: usize,
    /// Samples of Q one decision takes (from the core's formula until a
    /// decision has run, then as counted by the decision).
    pub samples: Option<u64>,
    /// Decisions timed so far.
    pub decisions: u64,
    /// Where it stands.
    pub status: Status,
    batches: Vec<f64>,
    /// Time of the reported batches.
    measured: Duration,
    /// Time of all batches, calibration included.
    spent: Duration,
    batch_size: u64,
}

impl Measurement {
    /// The time of one decision, once measured (s).
    pub fn time_s(&self) -> Option<f64> {
        match self.status {
            Status::Done(t) => Some(t),
            _ => None,
        }
    }

    /// The time of one decision over its samples and d_u (s), as the last
    /// column of `cafvi fig4`: flat where the time is linear in the samples.
    pub fn time_per_sample_and_dim_s(&self) -> Option<f64> {
        Some(self.time_s()? / (self.samples? as f64 * self.d_u as f64))
    }
}

/// What is measured.
#[derive(Clone, Debug, PartialEq)]
pub struct Fig4Plan {
    /// The policies, in order.
    pub policies: Vec<PolicyKind>,
    /// The largest d_u for the axial policies (powers of two up to it).
    pub max_dim: usize,
    /// Grids (Discrete, HOOT, HOO) are planned while a decision takes at
    /// most this many samples.
    pub max_samples: u64,
    /// Seed of the random quadratics.
    pub seed: u64,
    /// Time measurement may take per frame.
    pub frame_budget: Duration,
}

/// Fig. 4's measurements, advanced a frame at a time.
pub struct Fig4Job {
    plan: Fig4Plan,
    measurements: Vec<Measurement>,
    current: usize,
    /// The current measurement's policy, fixed to its problems' shared box,
    /// and their quadratics.
    problems: Option<(DecisionPlan, Vec<RankOneQuadratic>)>,
    next_problem: usize,
    rng: StdRng,
}

impl Fig4Job {
    /// The measurements of `plan`, none taken yet: for each policy the
    /// dimensions of [`fig4::dimensions`].
    pub fn new(plan: Fig4Plan) -> Self {
        let params = PolicyParams::default();
        let measurements = plan
            .policies
            .iter()
            .flat_map(|&kind| {
                fig4::dimensions(kind, plan.max_dim, plan.max_samples)
                    .into_iter()
                    .map(move |d_u| (kind, d_u))
            })
            .map(|(kind, d_u)| Measurement {
                kind,
                d_u,
                samples: params.samples_per_decision(kind, d_u),
                decisions: 0,
                status: Status::Waiting,
                batches: Vec::new(),
                measured: Duration::ZERO,
                spent: Duration::ZERO,
                batch_size: 1,
            })
            .collect();
        let rng = StdRng::seed_from_u64(plan.seed);
        Self {
            plan,
            measurements,
            current: 0,
            problems: None,
            next_problem: 0,
            rng,
        }
    }

    /// The plan measured.
    pub fn plan(&self) -> &Fig4Plan {
        &self.plan
    }

    /// Every measurement, in plan order.
    pub fn measurements(&self) -> &[Measurement] {
        &self.measurements
    }

    /// Whether every measurement is done or skipped.
    pub fn is_done(&self) -> bool {
        self.current >= self.measurements.len()
    }

    /// Measurements finished (done or skipped) and planned.
    pub fn progress(&self) -> (usize, usize) {
        (
            self.current.min(self.measurements.len()),
            self.measurements.len(),
        )
    }

    /// The time one decision of `kind` at `d_u` should take, from the last
    /// measured dimension of the same policy: its time per sample and
    /// dimension (each sample reads a d_u-long input) times this one's
    /// samples and d_u.
    fn predicted_s(&self, index: usize) -> Option<f64> {
        let m = &self.measurements[index];
        let work = m.samples? as f64 * m.d_u as f64;
        self.measurements[..index]
            .iter()
            .rev()
            .filter(|p| p.kind == m.kind)
            .find_map(|p| Some(p.time_per_sample_and_dim_s()? * work))
    }

    /// Measures for about the frame budget (at least one batch); returns
    /// whether all is done.
    pub fn step(&mut self) -> bool {
        let start = Instant::now();
        let budget = self.plan.frame_budget;
        let mut first = true;
        while !self.is_done() {
            let left = budget.saturating_sub(start.elapsed());
            if !self.advance(left, first) || start.elapsed() >= budget {
                break;
            }
            first = false;
        }
        self.is_done()
    }

    /// Starts the current measurement, or skips it with the reason.
    fn start_current(&mut self) {
        let index = self.current;
        let kind = self.measurements[index].kind;
        let earlier_skip = self.measurements[..index]
            .iter()
            .any(|p| p.kind == kind && matches!(p.status, Status::Skipped(_)));
        let budget_s = self.plan.frame_budget.as_secs_f64();
        let reason = if earlier_skip {
            Some("a smaller d_u was already over the frame budget".to_owned())
        } else {
            self.predicted_s(index).filter(|&t| t > budget_s).map(|t| {
                format!(
                    "one decision: about {:.0} ms, over the {:.0} ms frame budget",
                    t * 1e3,
                    budget_s * 1e3
                )
            })
        };
        if let Some(reason) = reason {
            self.measurements[index].status = Status::Skipped(reason);
            self.current += 1;
            return;
        }
        let d_u = self.measurements[index].d_u;
        match fig4::problems(d_u, PROBLEMS, &mut self.rng) {
            Ok((bounds, quadratics)) => {
                self.problems = Some((Policy::new(kind).plan(&bounds), quadratics));
                self.next_problem = 0;
                self.measurements[index].status = Status::Measuring;
            }
            Err(e) => {
                self.measurements[index].status = Status::Skipped(e.to_string());
                self.current += 1;
            }
        }
    }

    /// One batch of the current measurement (or its start or skip). A batch
    /// that would overrun what is `left` of the frame waits for the next
    /// frame, unless it is the frame's `first`; returns whether it ran.
    fn advance(&mut self, left: Duration, first: bool) -> bool {
        if self.measurements[self.current].status == Status::Waiting {
            self.start_current();
            return true;
        }
        let index = self.current;
        let m = &self.measurements[index];
        let per_decision = if m.decisions > 0 {
            Some(m.spent.as_secs_f64() / m.decisions as f64)
        } else {
            self.predicted_s(index)
        };
        let fits = per_decision.map_or(u64::MAX, |t| (left.as_secs_f64() / t.max(1e-9)) as u64);
        if fits < m.batch_size && !first {
            return false;
        }
        let n = m.batch_size.min(fits).max(1);
        let Some((plan, problems)) = &self.problems else {
            return false;
        };
        let mut u = vec![0.0; plan.bounds().dim()];
        let mut samples = 0;
        let begin = Instant::now();
        for _ in 0..n {
            let q = &problems[self.next_problem];
            samples = fig4::decide(plan, q, &mut self.rng, &mut u).samples;
            self.next_problem = (self.next_problem + 1) % problems.len();
        }
        let took = begin.elapsed();

        let m = &mut self.measurements[index];
        m.samples = Some(samples);
        m.decisions += n;
        m.spent += took;
        let full_size = n == m.batch_size;
        if took < BATCH_TIME && full_size && m.batch_size < MAX_BATCH {
            // Too short to time on a coarse clock: a calibration batch.
            m.batch_size *= 2;
            return true;
        }
        if took > Duration::ZERO {
            m.measured += took;
            m.batches.push(took.as_secs_f64() / n as f64);
        }
        if m.batches.len() >= MIN_BATCHES && m.measured >= MEASURE_TIME
            || m.batches.len() >= 1000
            || m.decisions >= 1000 * MAX_BATCH
        {
            let mut times = std::mem::take(&mut m.batches);
            times.sort_by(f64::total_cmp);
            m.status = match times.get(times.len() / 2) {
                Some(&t) => Status::Done(t),
                None => Status::Skipped("faster than the clock can time".to_owned()),
            };
            self.current += 1;
        }
        true
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn plan(policies: Vec<PolicyKind>, frame_budget: Duration) -> Fig4Plan {
        Fig4Plan {
            policies,
            max_dim: 8,
            max_samples: 1_000_000,
            seed: 1,
            frame_budget,
        }
    }

    #[test]
    fn every_planned_point_is_measured_with_the_core_sample_count() {
        let mut job = Fig4Job::new(plan(
            vec![PolicyKind::Manhattan, PolicyKind::ConvexSum],
            Duration::from_millis(50),
        ));
        let mut frames = 0;
        while !job.step() {
            frames += 1;
            assert!(frames < 10_000);
        }
        let params = PolicyParams::default();
        assert_eq!(job.measurements().len(), 8);
        for m in job.measurements() {
            assert!(m.time_s().is_some_and(|t| t > 0.0), "{m:?}");
            assert_eq!(m.samples, params.samples_per_decision(m.kind, m.d_u));
        }
    }

    #[test]
    fn a_decision_over_the_budget_is_skipped_with_the_reason() {
        // Discrete at d_u = 5 takes 13^5 = 371 293 samples: far more than a
        // zero-length budget allows once d_u = 1 is measured.
        let mut job = Fig4Job::new(plan(vec![PolicyKind::Discrete], Duration::from_nanos(1)));
        let mut frames = 0;
        while !job.step() {
            frames += 1;
            assert!(frames < 100_000);
        }
        let m = job.measurements();
        assert!(m[0].time_s().is_some());
        let skipped: Vec<_> = m
            .iter()
            .filter(|m| matches!(m.status, Status::Skipped(_)))
            .collect();
        assert!(!skipped.is_empty());
        assert!(skipped.iter().all(|m| m.d_u > 1));
    }
}
