//! The "Reproduce the paper" panel's work: one table or figure of the
//! paper, run with the core's own code in parts within a per-frame budget,
//! and compared cell by cell with the paper's ([`crate::experiment::compare`]).
//!
//! Table 2 and Fig. 3 compute the Fig. 3 grid a few rows per frame
//! ([`Fig3Job`]); Fig. 4 times decisions batch by batch ([`Fig4Job`]);
//! Table 3, Fig. 5 and Table 4 step one cargo trial at a time
//! ([`TrialRun`]: a part of a learning iteration, or one planning decision,
//! per step; Table 4 then flies each plan on the plant, [`Flight`], one
//! 50 Hz step per step); the rendezvous steps one policy's learning and plan at a time
//! ([`rendezvous::method_run`]).

use super::fig3_job::Fig3Job;
use super::fig4_job::{Fig4Job, Fig4Plan};
use super::timed_learner::decisions_per_call;
use crate::experiment::cargo::{
    self as cargo, CargoExperimentParams, Fig5Row, Flight, FlightParams, Table3Row, Table4Row,
    TrialRecord, TrialRun,
};
use crate::experiment::compare::{self, Comparison};
use crate::experiment::fig3::Fig3Params;
use crate::experiment::fig4::Fig4Row;
use crate::experiment::paper_numbers::Experiment;
use crate::experiment::rendezvous::{self, MethodRecord, RendezvousExperimentParams};
use crate::experiment::stepped::{LearnThenPlan, PlanRule};
use crate::experiment::table2;
use crate::policy::PolicyKind;
use crate::system::cargo::INPUT_DIM;
use crate::task::rendezvous::RendezvousTask;
use crate::task::rollout::Trajectory;
use web_time::{Duration, Instant};

/// Fig. 4 here: the axial policies up to d_u = 64, the grids while a
/// decision takes at most 10^6 samples (as `cafvi fig4`), seed 0.
const FIG4_MAX_DIM: usize = 64;
const FIG4_MAX_SAMPLES: u64 = 1_000_000;

/// What a run asks for.
#[derive(Clone, Debug, PartialEq)]
pub struct RunRequest {
    /// Which table or figure.
    pub experiment: Experiment,
    /// The policies (Table 3, Fig. 5, Table 4, the rendezvous), in the
    /// paper's order.
    pub policies: Vec<PolicyKind>,
    /// Trials per policy (Table 3, Fig. 5); trial `i` learns with seed `i`.
    pub trials: usize,
}

/// One cargo trial done, with its plan.
type TrialDone = (PolicyKind, TrialRecord, Option<Trajectory>);

/// Cargo trials one after the other (Table 3, Fig. 5, Table 4).
struct Trials {
    params: CargoExperimentParams,
    rule: PlanRule,
    units: Vec<(PolicyKind, u64)>,
    current: Option<TrialRun>,
    done: Vec<TrialDone>,
    /// Table 4: each finished trial's plan flown on the plant, one 50 Hz
    /// step of the flight per step (`None` for Table 3 and Fig. 5).
    flights: Option<Vec<Table4Row>>,
    /// The flight under way.
    flying: Option<Flight>,
}

/// Rendezvous methods one after the other.
struct Meetings {
    params: RendezvousExperimentParams,
    kinds: Vec<PolicyKind>,
    current: Option<(PolicyKind, LearnThenPlan<RendezvousTask>)>,
    done: Vec<MethodRecord>,
}

enum Work {
    Grid(Fig3Job),
    Fig4(Box<Fig4Job>),
    Trials(Box<Trials>),
    Meetings(Box<Meetings>),
}

/// A table or figure being reproduced.
pub struct ReproduceJob {
    experiment: Experiment,
    work: Work,
    clock: Instant,
    /// Compute time spent, in s.
    pub compute_s: f64,
}

impl ReproduceJob {
    /// Sets up `request`.
    ///
    /// # Errors
    /// A reason for a person: no policy chosen, no trial, refused settings.
    pub fn new(request: &RunRequest) -> Result<Self, String> {
        let experiment = request.experiment;
        let cargo_policies = || -> Result<Vec<PolicyKind>, String> {
            let kinds: Vec<PolicyKind> = PolicyKind::PAPER
                .into_iter()
                .filter(|k| request.policies.contains(k))
                .collect();
            if kinds.is_empty() {
                return Err("choose at least one policy".to_owned());
            }
            Ok(kinds)
        };
        let trials = |rule: PlanRule, count: usize| -> Result<Work, String> {
            let flights = (experiment == Experiment::Table4).then(Vec::new);
            if count == 0 {
                return Err("at least one trial is needed".to_owned());
            }
            let kinds = cargo_policies()?;
            Ok(Work::Trials(Box::new(Trials {
                params: CargoExperimentParams::default(),
                rule,
                units: kinds
                    .iter()
                    .flat_map(|&k| (0..count as u64).map(move |seed| (k, seed)))
                    .rev()
                    .collect(),
                current: None,
                done: Vec::new(),
                flights,
                flying: None,
            })))
        };
        let work = match experiment {
            Experiment::Table2 | Experiment::Fig3 => {
                Work::Grid(Fig3Job::new(&Fig3Params::default()).map_err(|e| e.to_string())?)
            }
            Experiment::Fig4 => Work::Fig4(Box::new(Fig4Job::new(Fig4Plan {
                policies: PolicyKind::PAPER.to_vec(),
                max_dim: FIG4_MAX_DIM,
                max_samples: FIG4_MAX_SAMPLES,
                seed: 0,
                frame_budget: super::frame_stats::MAX_WORK_BUDGET,
            }))),
            Experiment::Table3 => trials(
                cargo::table3_rule(&CargoExperimentParams::default()),
                request.trials,
            )?,
            Experiment::Fig5 => trials(PlanRule::Never, request.trials)?,
            Experiment::Table4 => trials(PlanRule::UnlessDiverged, 1)?,
            Experiment::Rendezvous => {
                let kinds: Vec<PolicyKind> = PolicyKind::AXIAL
                    .into_iter()
                    .filter(|k| request.policies.contains(k))
                    .rev()
                    .collect();
                if kinds.is_empty() {
                    return Err(
                        "the rendezvous here runs the axial policies: choose one".to_owned()
                    );
                }
                Work::Meetings(Box::new(Meetings {
                    params: RendezvousExperimentParams::default(),
                    kinds,
                    current: None,
                    done: Vec::new(),
                }))
            }
        };
        Ok(Self {
            experiment,
            work,
            clock: Instant::now(),
            compute_s: 0.0,
        })
    }

    /// Which table or figure.
    pub fn experiment(&self) -> Experiment {
        self.experiment
    }

    /// The share done, in `[0, 1]`, and what is under way, for a person.
    pub fn progress(&self) -> (f32, String) {
        match &self.work {
            Work::Grid(job) => {
                let (done, all) = job.progress();
                (
                    done as f32 / all.max(1) as f32,
                    format!("grid row {done} of {all}"),
                )
            }
            Work::Fig4(job) => {
                let (done, all) = job.progress();
                (
                    done as f32 / all.max(1) as f32,
                    format!("measurement {done} of {all}"),
                )
            }
            Work::Trials(t) => {
                if let (Some(flights), true) =
                    (&t.flights, t.units.is_empty() && t.current.is_none())
                {
                    let all = t.done.len();
                    let part = t.flying.as_ref().map_or(0.0, Flight::progress);
                    return (
                        ((flights.len() as f64 + part) / all.max(1) as f64) as f32,
                        format!(
                            "flight {} of {all} on the plant",
                            (flights.len() + 1).min(all)
                        ),
                    );
                }
                let all = t.done.len() + t.units.len() + usize::from(t.current.is_some());
                let current = t.current.as_ref();
                let part = current.map_or(0.0, |r| r.stepper().progress());
                let what = current.map_or(String::new(), |r| {
                    format!(
                        ": {} seed {}, learning iteration {}",
                        r.kind.label(),
                        r.seed,
                        r.stepper().learner().iteration()
                    )
                });
                (
                    ((t.done.len() as f64 + part) / all.max(1) as f64) as f32,
                    format!("trial {} of {all}{what}", (t.done.len() + 1).min(all)),
                )
            }
            Work::Meetings(m) => {
                let all = m.done.len() + m.kinds.len() + usize::from(m.current.is_some());
                let part = m.current.as_ref().map_or(0.0, |(_, r)| r.progress());
                let what = m.current.as_ref().map_or(String::new(), |(k, r)| {
                    format!(
                        ": {}, learning iteration {}",
                        k.label(),
                        r.learner().iteration()
                    )
                });
                (
                    ((m.done.len() as f64 + part) / all.max(1) as f64) as f32,
                    format!("policy {} of {all}{what}", (m.done.len() + 1).min(all)),
                )
            }
        }
    }

    /// Works until `budget` is spent (at least one step); returns the
    /// comparison once all is done.
    ///
    /// # Errors
    /// The core's reason when a step is refused.
    pub fn work(&mut self, budget: Duration) -> Result<Option<Comparison>, String> {
        let start = Instant::now();
        let clock = self.clock;
        let now = move || clock.elapsed().as_secs_f64();
        let result = loop {
            let done = match &mut self.work {
                Work::Grid(job) => job.step(budget),
                Work::Fig4(job) => job.step(),
                Work::Trials(t) => t.step(&now)?,
                Work::Meetings(m) => m.step(&now)?,
            };
            if done {
                break Some(self.comparison()?);
            }
            if start.elapsed() >= budget {
                break None;
            }
        };
        self.compute_s += start.elapsed().as_secs_f64();
        Ok(result)
    }

    /// The comparison of the finished work.
    fn comparison(&self) -> Result<Comparison, String> {
        Ok(match (&self.work, self.experiment) {
            (Work::Grid(job), experiment) => {
                let grid = job
                    .snapshot()
                    .ok_or_else(|| "the grid is not complete".to_owned())?;
                if experiment == Experiment::Fig3 {
                    compare::fig3(&grid)
                } else {
                    compare::table2(table2::table2(&grid).as_ref())
                }
            }
            (Work::Fig4(job), _) => {
                let points: Vec<Fig4Row> = job
                    .measurements()
                    .iter()
                    .map(|m| Fig4Row {
                        policy: m.kind,
                        d_u: m.d_u,
                        decision_time_s: m.time_s().unwrap_or(f64::NAN),
                        samples: m.samples.unwrap_or(0),
                    })
                    .collect();
                compare::fig4(&points)
            }
            (Work::Trials(t), Experiment::Table3) => compare::table3(
                &t.per_policy()
                    .map(|(k, trials)| {
                        let records: Vec<TrialRecord> =
                            trials.iter().map(|(_, r, _)| r.clone()).collect();
                        Table3Row::summarize(k, &records)
                    })
                    .collect::<Vec<_>>(),
            ),
            (Work::Trials(t), Experiment::Fig5) => compare::fig5(
                &t.per_policy()
                    .map(|(k, trials)| {
                        let runs: Vec<_> = trials
                            .iter()
                            .map(|(_, r, _)| (r.learning.clone(), r.learning_time_s))
                            .collect();
                        Fig5Row::summarize(k, &runs)
                    })
                    .collect::<Vec<_>>(),
            ),
            (Work::Trials(t), _) => compare::table4(t.flights.as_deref().unwrap_or_default()),
            (Work::Meetings(m), _) => compare::rendezvous(&m.done),
        })
    }
}

impl Trials {
    /// One step of the trial under way (starting the next one); returns
    /// whether all trials are done.
    fn step(&mut self, now: &dyn Fn() -> f64) -> Result<bool, String> {
        if let Some(flights) = &mut self.flights {
            if let Some((kind, record, trajectory)) = self.done.get(flights.len()) {
                let Some(planned) = trajectory else {
                    return Err(format!(
                        "{}: learning diverged; nothing to fly",
                        kind.label()
                    ));
                };
                let flight = match &mut self.flying {
                    Some(flight) => flight,
                    None => self.flying.insert(
                        Flight::new(
                            &self.params,
                            &FlightParams::default(),
                            *kind,
                            &record.learning.theta,
                            planned,
                            record.seed,
                        )
                        .map_err(|e| e.to_string())?,
                    ),
                };
                if !flight.step() {
                    let flown = self.flying.take().expect("a flight under way").finish();
                    flights.push(Table4Row::of(*kind, record, planned, &flown));
                }
                return Ok(false);
            }
        }
        let run = match &mut self.current {
            Some(run) => run,
            None => {
                let Some((kind, seed)) = self.units.pop() else {
                    return Ok(true);
                };
                let run = TrialRun::new(&self.params, kind, seed, self.rule)
                    .map_err(|e| e.to_string())?;
                self.current.insert(run)
            }
        };
        let decisions = decisions_per_call(&self.params.policy(run.kind), INPUT_DIM);
        let phase = run.step(decisions, now).map_err(|e| e.to_string())?;
        if phase == crate::experiment::stepped::Phase::Done {
            let run = self.current.take().expect("a trial under way");
            let kind = run.kind;
            let (record, trajectory) = run.finish();
            self.done.push((kind, record, trajectory));
        }
        let flown = self
            .flights
            .as_ref()
            .is_none_or(|f| f.len() == self.done.len());
        Ok(self.current.is_none() && self.units.is_empty() && flown)
    }

    /// The trials done, grouped by policy in the paper's order.
    fn per_policy(&self) -> impl Iterator<Item = (PolicyKind, Vec<&TrialDone>)> + '_ {
        PolicyKind::PAPER.into_iter().filter_map(|k| {
            let mine: Vec<&TrialDone> = self.done.iter().filter(|(p, _, _)| *p == k).collect();
            (!mine.is_empty()).then_some((k, mine))
        })
    }
}

impl Meetings {
    /// One step of the policy under way (starting the next one); returns
    /// whether all are done.
    fn step(&mut self, now: &dyn Fn() -> f64) -> Result<bool, String> {
        let (kind, run) = match &mut self.current {
            Some(current) => current,
            None => {
                let Some(kind) = self.kinds.pop() else {
                    return Ok(true);
                };
                let run =
                    rendezvous::method_run(&self.params, kind, 0).map_err(|e| e.to_string())?;
                self.current.insert((kind, run))
            }
        };
        let decisions = decisions_per_call(&self.params.policy(*kind), self.params.input_dim());
        let phase = run.step(decisions, now).map_err(|e| e.to_string())?;
        if phase == crate::experiment::stepped::Phase::Done {
            let (kind, run) = self.current.take().expect("a method under way");
            self.done.push(
                rendezvous::method_of_run(&self.params, kind, run).map_err(|e| e.to_string())?,
            );
        }
        Ok(self.current.is_none() && self.kinds.is_empty())
    }
}
