//! The Robustness panel's work: the units of
//! [`crate::experiment::robustness`] one after the other, each stepped
//! within a per-frame time budget, with the report over the units done so
//! far.

use crate::experiment::robustness::{
    RobustnessParams, RobustnessReport, Unit, UnitRecord, UnitRun,
};
use web_time::{Duration, Instant};

/// Unit steps between two looks at the clock (a step is at most
/// [`crate::experiment::robustness::DECISIONS_PER_STEP`] learning decisions
/// or one planning decision).
const STEPS_PER_CHECK: usize = 2;

/// The experiment in progress (or done).
pub struct RobustnessJob {
    params: RobustnessParams,
    units: Vec<Unit>,
    next: usize,
    current: Option<UnitRun>,
    records: Vec<UnitRecord>,
    /// The report over the units done so far.
    pub report: RobustnessReport,
    /// Compute time spent, in s.
    pub compute_s: f64,
}

impl RobustnessJob {
    /// Sets up the work; refuses invalid settings with the core's reason.
    pub fn new(params: RobustnessParams) -> Result<Self, String> {
        params.validate().map_err(|e| e.0)?;
        let units = params.units();
        let report = RobustnessReport::summarize(&params, &[]);
        Ok(Self {
            params,
            units,
            next: 0,
            current: None,
            records: Vec::new(),
            report,
            compute_s: 0.0,
        })
    }

    /// Units done and in all.
    pub fn progress(&self) -> (usize, usize) {
        (self.records.len(), self.units.len())
    }

    /// Whether every unit is done.
    pub fn is_finished(&self) -> bool {
        self.records.len() == self.units.len()
    }

    /// Works until `budget` is spent or all is done.
    pub fn work(&mut self, budget: Duration) -> Result<(), String> {
        let start = Instant::now();
        while !self.is_finished() && start.elapsed() < budget {
            let run = match &mut self.current {
                Some(run) => run,
                None => {
                    let unit = self.units[self.next];
                    self.next += 1;
                    self.current
                        .insert(UnitRun::new(&self.params, unit).map_err(|e| e.0)?)
                }
            };
            let mut more = true;
            for _ in 0..STEPS_PER_CHECK {
                more = run.step().map_err(|e| e.0)?;
                if !more {
                    break;
                }
            }
            if !more {
                let done = self.current.take().expect("a unit in progress");
                self.records.push(done.finish());
                self.report = RobustnessReport::summarize(&self.params, &self.records);
            }
        }
        self.compute_s += start.elapsed().as_secs_f64();
        Ok(())
    }
}
