//! Table 2: the smallest and largest gain `dQ = Q(h) - Q(0)` and distance
//! from the optimum `du = |h - u*|` of each axial policy over the elliptic
//! quadratics of the Fig. 3 grid.

use super::fig3::{Fig3, FIG3_POLICIES};
use crate::policy::PolicyKind;
use serde::{Deserialize, Serialize};

/// One row of Table 2.
#[derive(Clone, Copy, Debug, PartialEq, Serialize, Deserialize)]
pub struct Table2Row {
    /// The policy.
    pub policy: PolicyKind,
    /// Smallest gain over the grid.
    pub min_dq: f64,
    /// Largest gain over the grid.
    pub max_dq: f64,
    /// Smallest distance from the optimum.
    pub min_du: f64,
    /// Largest distance from the optimum.
    pub max_du: f64,
}

/// The paper's Table 2, in [`FIG3_POLICIES`] order.
pub const PAPER_TABLE2: [Table2Row; 3] = [
    Table2Row {
        policy: PolicyKind::Manhattan,
        min_dq: 5.00,
        max_dq: 168.74,
        min_du: 0.00,
        max_du: 4.32,
    },
    Table2Row {
        policy: PolicyKind::AxialSum,
        min_dq: 3.40,
        max_dq: 163.76,
        min_du: 0.00,
        max_du: 4.37,
    },
    Table2Row {
        policy: PolicyKind::ConvexSum,
        min_dq: 3.40,
        max_dq: 103.42,
        min_du: 0.10,
        max_du: 4.37,
    },
];

/// Table 2 over the elliptic cells of `fig3`; `None` if no cell is elliptic.
pub fn table2(fig3: &Fig3) -> Option<[Table2Row; 3]> {
    let cells: Vec<_> = fig3.cells.iter().flatten().collect();
    if cells.is_empty() {
        return None;
    }
    Some(std::array::from_fn(|k| {
        let (mut min_dq, mut max_dq, mut min_du, mut max_du) = (
            f64::INFINITY,
            f64::NEG_INFINITY,
            f64::INFINITY,
            f64::NEG_INFINITY,
        );
        for cell in &cells {
            let o = cell.outcomes[k];
            min_dq = min_dq.min(o.dq);
            max_dq = max_dq.max(o.dq);
            min_du = min_du.min(o.du);
            max_du = max_du.max(o.du);
        }
        Table2Row {
            policy: FIG3_POLICIES[k],
            min_dq,
            max_dq,
            min_du,
            max_du,
        }
    }))
}
