//! The map from the paper to the code: every equation, algorithm, table and
//! figure, with the module that implements it and the panel that shows it.
//!
//! This is the one place the map is kept. The Paper panel draws it, and the
//! README's section "The paper in code" must list every row (a test checks
//! that each row's paper item and module appear there).

/// What kind of thing a row of the map is, for the Paper panel's filter.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Kind {
    /// An equation, proposition or algorithm of the method (Sec. 3).
    Method,
    /// A policy the paper compares against (Sec. 4).
    Baseline,
    /// A table or figure of results (Sec. 4).
    Result,
}

/// Where a row stands in the code.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Code {
    /// Implemented here: the module path, and its main item where one
    /// stands out.
    Module {
        /// The file, relative to the repository, e.g. `src/value.rs`.
        path: &'static str,
        /// The main item, e.g. `system::ControlAffine`.
        item: Option<&'static str>,
    },
    /// Not built yet.
    Planned,
}

/// One row of the map.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub struct MapRow {
    /// The paper's name for it, e.g. `"Eq. (12)"`.
    pub paper: &'static str,
    /// What it is, in a few words.
    pub what: &'static str,
    /// Its kind, for filtering.
    pub kind: Kind,
    /// Where it is in the code.
    pub code: Code,
    /// The tab label of the panel that shows it; shown as "(coming)" until
    /// a panel of that name is registered. `None`: no panel planned.
    pub panel: Option<&'static str>,
}

const fn module(path: &'static str) -> Code {
    Code::Module { path, item: None }
}

/// The map, in the paper's order.
pub const PAPER_MAP: &[MapRow] = &[
    MapRow {
        paper: "Eq. (1)",
        what: "control-affine system x' = f(x) + g(x) u",
        kind: Kind::Method,
        code: Code::Module {
            path: "src/system/mod.rs",
            item: Some("system::ControlAffine"),
        },
        panel: Some("Cargo delivery"),
    },
    MapRow {
        paper: "Eq. (6)-(7)",
        what: "quadratic features F, value V = θ^T F",
        kind: Kind::Method,
        code: module("src/value.rs"),
        panel: Some("Learner"),
    },
    MapRow {
        paper: "Prop. 3.1",
        what: "Q quadratic in u; exact box-constrained optimum",
        kind: Kind::Method,
        code: module("src/quadratic.rs"),
        panel: Some("Policies"),
    },
    MapRow {
        paper: "Eq. (12)",
        what: "axis maximum by 3-point Lagrange interpolation",
        kind: Kind::Method,
        code: module("src/policy/axis.rs"),
        panel: Some("Policies"),
    },
    MapRow {
        paper: "Eq. (13)-(15)",
        what: "Manhattan, Convex Sum, Axial Sum policies",
        kind: Kind::Method,
        code: module("src/policy/axial.rs"),
        panel: Some("Policies"),
    },
    MapRow {
        paper: "Alg. 1",
        what: "CAFVI, one iteration per step",
        kind: Kind::Method,
        code: module("src/learn.rs"),
        panel: Some("Learner"),
    },
    MapRow {
        paper: "Eq. (16)",
        what: "quadrotor with suspended load (corrected model)",
        kind: Kind::Method,
        code: module("src/system/cargo.rs"),
        panel: Some("Cargo delivery"),
    },
    MapRow {
        paper: "Discrete, HOOT",
        what: "grid and hierarchical-grid greedy baselines",
        kind: Kind::Baseline,
        code: module("src/policy/grid.rs"),
        panel: Some("Scaling"),
    },
    MapRow {
        paper: "HOO",
        what: "hierarchical optimistic optimisation (option)",
        kind: Kind::Baseline,
        code: module("src/policy/hoo.rs"),
        panel: Some("Scaling"),
    },
    MapRow {
        paper: "Table 2",
        what: "gain and distance to the optimum, known quadratics",
        kind: Kind::Result,
        code: module("src/experiment/table2.rs"),
        panel: Some("Policies"),
    },
    MapRow {
        paper: "Fig. 3",
        what: "gain ratio over eccentricity and rotation",
        kind: Kind::Result,
        code: module("src/experiment/fig3.rs"),
        panel: Some("Policies"),
    },
    MapRow {
        paper: "Fig. 4",
        what: "time per decision against input dimension",
        kind: Kind::Result,
        code: module("src/experiment/fig4.rs"),
        panel: Some("Scaling"),
    },
    MapRow {
        paper: "Table 3, Fig. 5-6",
        what: "cargo delivery: Table 3's metrics and Fig. 6 per policy from one start \
               (100 trials: `cafvi table3`); Fig. 5's curve in the Learner panel",
        kind: Kind::Result,
        code: module("src/experiment/cargo.rs"),
        panel: Some("Cargo delivery"),
    },
    MapRow {
        paper: "Table 4",
        what: "cargo delivery on a higher-fidelity plant (`cafvi table4`; run beside the paper's in Reproduce)",
        kind: Kind::Result,
        code: module("src/experiment/cargo.rs"),
        panel: Some("Reproduce"),
    },
    MapRow {
        paper: "Sec. 3.2, 5 (stochastic case)",
        what: "beyond the paper: noise, gusts, lag, cable mismatch; least-squares axis maximum (`cafvi robustness`)",
        kind: Kind::Result,
        code: module("src/experiment/robustness.rs"),
        panel: Some("Robustness"),
    },
    MapRow {
        paper: "Fig. 8-9",
        what: "rendezvous of a quadrotor and a ground robot, and of N vehicles and M robots \
               (`cafvi rendezvous`)",
        kind: Kind::Result,
        code: module("src/experiment/rendezvous.rs"),
        panel: Some("Rendezvous"),
    },
    MapRow {
        paper: "Sec. 4 (all results)",
        what: "every table and figure run in the lab, ours beside the paper's numbers, \
               cell by cell within or outside the paper's spread",
        kind: Kind::Result,
        code: module("src/experiment/compare.rs"),
        panel: Some("Reproduce"),
    },
];

#[cfg(test)]
mod tests {
    use super::*;

    /// The README's section "The paper in code", up to the next heading.
    fn readme_map_section() -> &'static str {
        let readme = include_str!("../../README.md");
        let start = readme
            .find("## The paper in code")
            .expect("README.md has a section \"## The paper in code\"");
        let rest = &readme[start + 2..];
        let end = rest.find("\n## ").map_or(rest.len(), |end| end);
        &rest[..end]
    }

    #[test]
    fn the_readme_lists_every_row() {
        let section = readme_map_section();
        for row in PAPER_MAP {
            assert!(
                section.contains(row.paper),
                "README's map lacks {}",
                row.paper
            );
            if let Code::Module { path, .. } = row.code {
                assert!(section.contains(path), "README's map lacks {path}");
            }
        }
    }

    #[test]
    fn rows_are_complete() {
        for row in PAPER_MAP {
            assert!(!row.paper.is_empty() && !row.what.is_empty());
            if let Code::Module { path, .. } = row.code {
                assert!(path.starts_with("src/") && path.ends_with(".rs"), "{path}");
            }
        }
    }
}
