//! The theta the Learner panel hands to the Cargo delivery panel: one small
//! shared cell, wired up by the registry (both panels hold a clone).

use crate::learn::LearnStatus;
use crate::policy::PolicyKind;
use crate::task::cargo::CargoTaskParams;
use std::cell::RefCell;
use std::rc::Rc;

/// A theta learned with Algorithm 1 (Sec. 3.3) and what it was learned with,
/// so that a plan made with it can say so.
#[derive(Clone, Debug, PartialEq)]
pub struct LearnedTheta {
    /// The theta components, in the basis order `[|p|^2, |v|^2, |eta|^2, |eta_dot|^2]`.
    pub theta: Vec<f64>,
    /// The policy it was learned with.
    pub policy: PolicyKind,
    /// The learning seed.
    pub seed: u64,
    /// Iterations done.
    pub iteration: usize,
    /// How learning stood when it was handed over.
    pub status: LearnStatus,
    /// Every component negative and not diverged (Theorem 3.2, Sec. 3.4).
    pub viable: bool,
    /// The task it was learned on (plans must use the same model and goal).
    pub task: CargoTaskParams,
}

impl LearnedTheta {
    /// A one-line description for labels: policy, seed, iteration, verdict.
    pub fn describe(&self) -> String {
        format!(
            "θ from the Learner panel ({}, seed {}, iteration {}, {})",
            self.policy.label(),
            self.seed,
            self.iteration,
            if self.viable { "viable" } else { "NOT viable" }
        )
    }
}

/// What the Learner panel hands to the Cargo delivery panel.
#[derive(Clone, Debug, Default, PartialEq)]
pub struct Handover {
    /// The Learner panel's current theta; `None` when it has no learner
    /// (refused settings).
    pub learned: Option<LearnedTheta>,
    /// Set by the Learner panel's "Plan with this θ" button: the Cargo
    /// delivery panel then switches to the Learner panel's theta and clears it.
    pub plan_requested: bool,
}

/// The cell both panels share.
pub type SharedTheta = Rc<RefCell<Handover>>;

/// A shared cell holding `learned` (for tests and set-ups).
pub fn shared_with(learned: Option<LearnedTheta>) -> SharedTheta {
    Rc::new(RefCell::new(Handover {
        learned,
        plan_requested: false,
    }))
}
