//! Fig. 3's grid computed a few rows per frame within a time budget
//! ([`crate::experiment::fig3::row`]), so that moving a slider never makes a
//! frame hitch, in a debug build or in the browser.

use crate::experiment::fig3::{self, Fig3, Fig3Cell, Fig3Params};
use crate::policy::{InputBox, PolicyError};
use web_time::{Duration, Instant};

/// A Fig. 3 grid being computed.
pub struct Fig3Job {
    params: Fig3Params,
    bounds: InputBox,
    cells: Vec<Option<Fig3Cell>>,
    rows_done: usize,
}

impl Fig3Job {
    /// Starts a grid for `params`.
    ///
    /// # Errors
    /// [`Fig3Params::validate`]'s reason, when a parameter is out of range.
    pub fn new(params: &Fig3Params) -> Result<Self, PolicyError> {
        let bounds = params.validate()?;
        Ok(Self {
            params: params.clone(),
            bounds,
            cells: Vec::with_capacity(params.x.steps * params.y.steps),
            rows_done: 0,
        })
    }

    /// The parameters being computed.
    pub fn params(&self) -> &Fig3Params {
        &self.params
    }

    /// Computes rows until `budget` has passed (at least one row); returns
    /// whether the grid is complete.
    pub fn step(&mut self, budget: Duration) -> bool {
        let start = Instant::now();
        while !self.is_done() {
            self.cells
                .extend(fig3::row(&self.params, &self.bounds, self.rows_done));
            self.rows_done += 1;
            if start.elapsed() >= budget {
                break;
            }
        }
        self.is_done()
    }

    /// Whether every row is computed.
    pub fn is_done(&self) -> bool {
        self.rows_done >= self.params.y.steps
    }

    /// Rows computed and rows in all.
    pub fn progress(&self) -> (usize, usize) {
        (self.rows_done, self.params.y.steps)
    }

    /// A copy of the grid, once [`Fig3Job::is_done`], keeping the job.
    pub fn snapshot(&self) -> Option<Fig3> {
        self.is_done().then(|| Fig3 {
            params: self.params.clone(),
            cells: self.cells.clone(),
        })
    }

    /// The grid, once [`Fig3Job::is_done`].
    pub fn finish(self) -> Option<Fig3> {
        let done = self.is_done();
        done.then_some(Fig3 {
            params: self.params,
            cells: self.cells,
        })
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::experiment::fig3::GridAxis;

    #[test]
    fn stepping_gives_the_core_grid() {
        let params = Fig3Params {
            x: GridAxis {
                min: -8.0,
                max: 8.0,
                steps: 21,
            },
            y: GridAxis {
                min: -1.5,
                max: 1.5,
                steps: 13,
            },
            ..Fig3Params::default()
        };
        let mut job = Fig3Job::new(&params).unwrap();
        let mut frames = 0;
        while !job.step(Duration::ZERO) {
            frames += 1;
        }
        // A zero budget still computes one row per step.
        assert_eq!(frames, 12);
        let grid = job.finish().unwrap();
        assert_eq!(grid, fig3::compute(&params, |_| ()).unwrap());
    }

    #[test]
    fn bad_parameters_are_refused_with_a_reason() {
        let params = Fig3Params {
            a: f64::NAN,
            ..Fig3Params::default()
        };
        let error = Fig3Job::new(&params).err().unwrap();
        assert!(error.to_string().contains('a'), "{error}");
    }
}
