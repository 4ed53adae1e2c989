//! Ours beside the paper's, cell by cell, each cell judged against the
//! paper's spread ([`super::paper_numbers`]): what the lab's "Reproduce the
//! paper" panel shows for each table and figure.

use super::cargo::{Fig5Row, Stat, Table3Row, Table4Row};
use super::fig3::{Fig3, FIG3_POLICIES};
use super::fig4::Fig4Row;
use super::paper_numbers::{
    Experiment, PaperNumber, Verdict, PAPER_FIG5_SETTLED_BY, PAPER_FIG5_SPEED_UP,
    PAPER_RENDEZVOUS_CONVEX_SUM_COMP_S, PAPER_RENDEZVOUS_CONVEX_SUM_T_S,
    PAPER_RENDEZVOUS_HOOT_STOP_S, PAPER_TABLE2, PAPER_TABLE3, PAPER_TABLE4,
};
use super::rendezvous::MethodRecord;
use super::table2::Table2Row;
use crate::policy::PolicyKind;

/// One cell: ours, the paper's, and whether ours is within its spread.
#[derive(Clone, Debug, PartialEq)]
pub struct ComparedCell {
    /// The column, e.g. `"t s"`.
    pub column: &'static str,
    /// Ours, as shown.
    pub ours: String,
    /// The paper's, as shown.
    pub paper: String,
    /// The judgement.
    pub verdict: Verdict,
}

/// One row (a policy, mostly).
#[derive(Clone, Debug, PartialEq)]
pub struct ComparedRow {
    /// The policy, where the row is one.
    pub policy: Option<PolicyKind>,
    /// The row's label where it is not a policy.
    pub label: String,
    /// Its cells.
    pub cells: Vec<ComparedCell>,
}

/// A table or figure, ours beside the paper's.
#[derive(Clone, Debug, PartialEq)]
pub struct Comparison {
    /// Which.
    pub experiment: Experiment,
    /// The rows.
    pub rows: Vec<ComparedRow>,
}

impl Comparison {
    /// One line per cell (row, column, ours, the paper's, verdict): the
    /// lab's CSV/JSON export of a result.
    pub fn table(&self) -> crate::table::Table {
        let mut table =
            crate::table::Table::new(&["experiment", "row", "column", "ours", "paper", "verdict"]);
        for row in &self.rows {
            for cell in &row.cells {
                table.push(
                    [
                        self.experiment.label(),
                        &row.label,
                        cell.column,
                        &cell.ours,
                        &cell.paper,
                        cell.verdict.mark(),
                    ]
                    .map(|s| serde_json::Value::String(s.to_owned()))
                    .to_vec(),
                );
            }
        }
        table
    }

    /// Cells with `verdict`.
    pub fn count(&self, verdict: Verdict) -> usize {
        self.rows
            .iter()
            .flat_map(|r| &r.cells)
            .filter(|c| c.verdict == verdict)
            .count()
    }
}

fn row(policy: PolicyKind, cells: Vec<ComparedCell>) -> ComparedRow {
    ComparedRow {
        policy: Some(policy),
        label: policy.label().to_owned(),
        cells,
    }
}

/// A number of ours against a number of the paper.
fn number(column: &'static str, ours: f64, paper: PaperNumber, decimals: usize) -> ComparedCell {
    ComparedCell {
        column,
        ours: if ours.is_finite() {
            format!("{ours:.decimals$}")
        } else {
            "-".to_owned()
        },
        paper: paper.text(decimals),
        verdict: paper.judge(ours),
    }
}

/// A mean (sd) of ours against the paper's, judged by our mean.
fn stat(column: &'static str, ours: Stat, paper: PaperNumber, decimals: usize) -> ComparedCell {
    ComparedCell {
        ours: if ours.mean.is_finite() {
            format!("{:.decimals$} ({:.decimals$})", ours.mean, ours.sd)
        } else {
            "-".to_owned()
        },
        ..number(column, ours.mean, paper, decimals)
    }
}

/// A statement of the paper and ours; `holds` is `None` when not measured.
fn claim(column: &'static str, ours: String, paper: &str, holds: Option<bool>) -> ComparedCell {
    ComparedCell {
        column,
        ours,
        paper: paper.to_owned(),
        verdict: holds.map_or(Verdict::NotMeasured, Verdict::of_claim),
    }
}

/// Ours where the paper gives nothing.
fn ours_only(column: &'static str, ours: String) -> ComparedCell {
    ComparedCell {
        column,
        ours,
        paper: "not reported".to_owned(),
        verdict: Verdict::NoPaperValue,
    }
}

/// Table 2 (`ours`: [`super::table2::table2`] of the grid; `None` when no
/// cell is elliptic).
pub fn table2(ours: Option<&[Table2Row; 3]>) -> Comparison {
    let rows = PAPER_TABLE2
        .iter()
        .enumerate()
        .map(|(k, paper)| {
            let o = ours.map(|rows| rows[k]);
            let get = |f: fn(&Table2Row) -> f64| o.as_ref().map_or(f64::NAN, f);
            row(
                paper.policy,
                vec![
                    number(
                        "min dQ",
                        get(|r| r.min_dq),
                        PaperNumber::value(paper.min_dq),
                        2,
                    ),
                    number(
                        "max dQ",
                        get(|r| r.max_dq),
                        PaperNumber::value(paper.max_dq),
                        2,
                    ),
                    number(
                        "min du",
                        get(|r| r.min_du),
                        PaperNumber::value(paper.min_du),
                        2,
                    ),
                    number(
                        "max du",
                        get(|r| r.max_du),
                        PaperNumber::value(paper.max_du),
                        2,
                    ),
                ],
            )
        })
        .collect();
    Comparison {
        experiment: Experiment::Table2,
        rows,
    }
}

/// Fig. 3: every gain ratio of each policy positive (admissible) and at
/// most 1, over the grid's cells where u* != 0.
pub fn fig3(grid: &Fig3) -> Comparison {
    let rows = FIG3_POLICIES
        .iter()
        .enumerate()
        .map(|(k, &kind)| {
            let ratios: Vec<f64> = grid
                .cells
                .iter()
                .flatten()
                .filter_map(|c| c.outcomes[k].gain_ratio)
                .collect();
            let min = ratios.iter().copied().fold(f64::INFINITY, f64::min);
            let max = ratios.iter().copied().fold(f64::NEG_INFINITY, f64::max);
            let measured = !ratios.is_empty();
            row(
                kind,
                vec![
                    claim(
                        "min gain ratio",
                        format!("{min:.3}"),
                        "> 0 (every gain positive)",
                        measured.then_some(min > 0.0),
                    ),
                    claim(
                        "max gain ratio",
                        format!("{max:.3}"),
                        "<= 1",
                        measured.then_some(max <= 1.0 + 1e-9),
                    ),
                    ours_only("cells", ratios.len().to_string()),
                ],
            )
        })
        .collect();
    Comparison {
        experiment: Experiment::Fig3,
        rows,
    }
}

/// The least-squares slope of `y` on `x`; `None` with fewer than two
/// distinct `x`.
fn slope(points: &[(f64, f64)]) -> Option<f64> {
    let n = points.len() as f64;
    let (mx, my) = points
        .iter()
        .fold((0.0, 0.0), |(a, b), (x, y)| (a + x / n, b + y / n));
    let sxx: f64 = points.iter().map(|(x, _)| (x - mx) * (x - mx)).sum();
    let sxy: f64 = points.iter().map(|(x, y)| (x - mx) * (y - my)).sum();
    (points.len() >= 2 && sxx > 0.0).then(|| sxy / sxx)
}

/// The band of Fig. 4's "linear in d_u": a log-log slope of the decision
/// time on d_u within [0.5, 1.5].
pub const FIG4_LINEAR_SLOPE: (f64, f64) = (0.5, 1.5);
/// Fig. 4's "exponential in d_u": the time grows at least this many times
/// per added input dimension.
pub const FIG4_EXPONENTIAL_GROWTH: f64 = 2.0;

/// Fig. 4 from measured points (`decision_time_s` finite): the axial
/// policies linear in d_u, Discrete and HOOT exponential.
pub fn fig4(points: &[Fig4Row]) -> Comparison {
    let mut kinds: Vec<PolicyKind> = Vec::new();
    for p in points {
        if !kinds.contains(&p.policy) {
            kinds.push(p.policy);
        }
    }
    let rows = kinds
        .into_iter()
        .map(|kind| {
            let mine: Vec<&Fig4Row> = points
                .iter()
                .filter(|p| p.policy == kind && p.decision_time_s.is_finite())
                .collect();
            let dims = match (mine.first(), mine.last()) {
                (Some(a), Some(b)) => format!("{} to {}", a.d_u, b.d_u),
                _ => "-".to_owned(),
            };
            let time = mine.last().map_or("-".to_owned(), |p| {
                format!("{:.4} ms at d_u = {}", p.decision_time_s * 1e3, p.d_u)
            });
            let growth = if kind.is_axial() {
                let log_log: Vec<(f64, f64)> = mine
                    .iter()
                    .map(|p| ((p.d_u as f64).ln(), p.decision_time_s.ln()))
                    .collect();
                let s = slope(&log_log);
                let (low, high) = FIG4_LINEAR_SLOPE;
                claim(
                    "growth",
                    s.map_or("-".to_owned(), |s| format!("time ~ d_u^{s:.2}")),
                    "linear: d_u^1 (0.5 to 1.5)",
                    s.map(|s| (low..=high).contains(&s)),
                )
            } else {
                let lin_log: Vec<(f64, f64)> = mine
                    .iter()
                    .map(|p| (p.d_u as f64, p.decision_time_s.ln()))
                    .collect();
                let g = slope(&lin_log).map(f64::exp);
                claim(
                    "growth",
                    g.map_or("-".to_owned(), |g| format!("x {g:.1} per d_u")),
                    "exponential: x >= 2 per d_u",
                    g.map(|g| g >= FIG4_EXPONENTIAL_GROWTH),
                )
            };
            row(
                kind,
                vec![
                    ours_only("d_u measured", dims),
                    ours_only("time", time),
                    growth,
                ],
            )
        })
        .collect();
    Comparison {
        experiment: Experiment::Fig4,
        rows,
    }
}

/// Table 3 from our rows (any subset of the policies, any trial count).
pub fn table3(ours: &[Table3Row]) -> Comparison {
    let rows = ours
        .iter()
        .filter_map(|o| {
            let paper = PAPER_TABLE3.iter().find(|p| p.policy == o.policy)?;
            Some(row(
                o.policy,
                vec![
                    number(
                        "done %",
                        o.percent_completed,
                        PaperNumber::value(paper.completed_percent),
                        0,
                    ),
                    stat("t s", o.t_s, paper.t_s, 2),
                    stat("|p| cm", o.p_cm, paper.p_cm, 2),
                    stat("|eta| deg", o.eta_deg, paper.eta_deg, 2),
                    stat("max |eta| deg", o.max_eta_deg, paper.max_eta_deg, 2),
                    stat("comp. s", o.comp_time_s, paper.comp_time_s, 3),
                ],
            ))
        })
        .collect();
    Comparison {
        experiment: Experiment::Table3,
        rows,
    }
}

/// Fig. 5's "settled": the mean of the curve over the [`FIG5_WINDOW`]
/// iterations up to [`PAPER_FIG5_SETTLED_BY`] differs from the mean over the
/// window before by less than this share of it (window means, so that the
/// wobble of the fresh state set of every iteration is not read as drift).
pub const FIG5_SETTLED_CHANGE: f64 = 0.01;
/// The window of [`FIG5_SETTLED_CHANGE`], in iterations.
pub const FIG5_WINDOW: usize = 50;

/// Fig. 5 from our rows: every theta negative (viable), the curve settled
/// by 300 iterations, and Discrete and HOOT at least 10 times slower to
/// learn than the slowest axial policy run.
pub fn fig5(ours: &[Fig5Row]) -> Comparison {
    let slowest_axial = ours
        .iter()
        .filter(|r| r.policy.is_axial())
        .map(|r| r.learning_time_s.mean)
        .fold(f64::NAN, f64::max);
    let rows = ours
        .iter()
        .map(|o| {
            let end = o.mean_curve.len().min(PAPER_FIG5_SETTLED_BY);
            let change = (end >= 2 * FIG5_WINDOW).then(|| {
                let mean = |w: &[f64]| w.iter().sum::<f64>() / w.len() as f64;
                let last = mean(&o.mean_curve[end - FIG5_WINDOW..end]);
                let before = mean(&o.mean_curve[end - 2 * FIG5_WINDOW..end - FIG5_WINDOW]);
                (last - before).abs() / last.abs().max(f64::MIN_POSITIVE)
            });
            let mut cells = vec![
                number("viable %", o.viable_percent, PaperNumber::value(100.0), 0),
                claim(
                    "curve drift",
                    change.map_or("-".to_owned(), |c| {
                        format!("{:.2} % (it. 251-300 against 201-250)", 100.0 * c)
                    }),
                    "settled by 300 iterations (< 1 %)",
                    change.map(|c| c < FIG5_SETTLED_CHANGE),
                ),
            ];
            let time = format!(
                "{:.3} ({:.3})",
                o.learning_time_s.mean, o.learning_time_s.sd
            );
            if o.policy.is_axial() {
                cells.push(ours_only("learning s", time));
            } else {
                let ratio = o.learning_time_s.mean / slowest_axial;
                cells.push(claim(
                    "learning s",
                    if ratio.is_finite() {
                        format!("{time}: {ratio:.0} x the axial")
                    } else {
                        format!("{time} (run an axial policy to compare)")
                    },
                    "an order of magnitude slower than the axial",
                    ratio.is_finite().then_some(ratio >= PAPER_FIG5_SPEED_UP),
                ));
            }
            row(o.policy, cells)
        })
        .collect();
    Comparison {
        experiment: Experiment::Fig5,
        rows,
    }
}

/// Table 4 from our rows.
pub fn table4(ours: &[Table4Row]) -> Comparison {
    let rows = ours
        .iter()
        .filter_map(|o| {
            let paper = PAPER_TABLE4.iter().find(|p| p.policy == o.policy)?;
            Some(row(
                o.policy,
                vec![
                    number(
                        "max |eta| deg",
                        o.max_eta_deg,
                        PaperNumber::value(paper.max_eta_deg),
                        2,
                    ),
                    number(
                        "energy J",
                        o.energy_j,
                        PaperNumber::value(paper.energy_j),
                        4,
                    ),
                ],
            ))
        })
        .collect();
    Comparison {
        experiment: Experiment::Table4,
        rows,
    }
}

/// The rendezvous from our records: Convex Sum's time, planning time and
/// meeting point against the paper's, HOOT and Discrete failing.
pub fn rendezvous(ours: &[MethodRecord]) -> Comparison {
    let rows = ours
        .iter()
        .map(|o| {
            let m = o.metrics.as_ref();
            let met_text = match (m, &o.skipped) {
                (Some(m), _) if m.completed => format!("met in {:.2} s", m.t_s),
                (Some(m), _) => format!("not met ({:.2} s)", m.t_s),
                (None, Some(why)) => format!("not run: {why}"),
                (None, None) => "-".to_owned(),
            };
            let met = m.map(|m| m.completed);
            let t = m.map_or(f64::NAN, |m| m.t_s);
            let comp = o.comp_time_s.unwrap_or(f64::NAN);
            let cells = match o.policy {
                PolicyKind::ConvexSum => vec![
                    claim("met", met_text, "met", met),
                    number(
                        "t s",
                        t,
                        PaperNumber::value(PAPER_RENDEZVOUS_CONVEX_SUM_T_S),
                        2,
                    ),
                    number(
                        "comp. s",
                        comp,
                        PaperNumber::value(PAPER_RENDEZVOUS_CONVEX_SUM_COMP_S),
                        3,
                    ),
                    claim(
                        "meeting point",
                        o.toward_robots.map_or("-".to_owned(), |f| {
                            format!("{f:.2} of the way to the robot")
                        }),
                        "between the starts, nearer the slower robot (> 0.5)",
                        o.toward_robots.map(|f| f > 0.5 && f <= 1.0),
                    ),
                ],
                PolicyKind::Hoot | PolicyKind::Discrete => vec![claim(
                    "met",
                    met_text,
                    &if o.policy == PolicyKind::Hoot {
                        format!("fails: stops at {PAPER_RENDEZVOUS_HOOT_STOP_S:.2} s")
                    } else {
                        "fails, like HOOT".to_owned()
                    },
                    met.map(|met| !met),
                )],
                _ => vec![ours_only("met", met_text)],
            };
            row(o.policy, cells)
        })
        .collect();
    Comparison {
        experiment: Experiment::Rendezvous,
        rows,
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn table2_marks_each_cell_against_the_paper() {
        let ours = [
            Table2Row {
                policy: PolicyKind::Manhattan,
                min_dq: 5.0,
                max_dq: 24.83,
                min_du: 0.0,
                max_du: 3.31,
            },
            Table2Row {
                policy: PolicyKind::AxialSum,
                min_dq: 3.36,
                max_dq: 24.83,
                min_du: 0.0,
                max_du: 4.36,
            },
            Table2Row {
                policy: PolicyKind::ConvexSum,
                min_dq: 3.36,
                max_dq: 12.46,
                min_du: 0.08,
                max_du: 4.36,
            },
        ];
        let c = table2(Some(&ours));
        let verdicts: Vec<Vec<Verdict>> = c
            .rows
            .iter()
            .map(|r| r.cells.iter().map(|c| c.verdict).collect())
            .collect();
        use Verdict::{Outside as O, Within as W};
        assert_eq!(
            verdicts,
            vec![vec![W, O, W, O], vec![W, O, W, W], vec![W, O, O, W]]
        );
        assert_eq!(c.rows[0].cells[1].paper, "168.74");
        assert_eq!(c.rows[0].cells[1].ours, "24.83");
        assert_eq!(table2(None).count(Verdict::NotMeasured), 12);
        let csv = c.table().to_csv();
        assert_eq!(csv.lines().count(), 1 + 12, "{csv}");
        assert!(
            csv.contains("Table 2,Manhattan,max dQ,24.83,168.74,outside"),
            "{csv}"
        );
    }

    #[test]
    fn slopes_tell_linear_from_exponential() {
        let line: Vec<(f64, f64)> = (1..5).map(|x| (x as f64, 2.0 * x as f64 + 1.0)).collect();
        assert!((slope(&line).unwrap() - 2.0).abs() < 1e-12);
        assert_eq!(slope(&[(1.0, 2.0)]), None);
        let point = |policy, d_u: usize, t: f64| Fig4Row {
            policy,
            d_u,
            decision_time_s: t,
            samples: 0,
        };
        let points = [
            point(PolicyKind::ConvexSum, 1, 1e-6),
            point(PolicyKind::ConvexSum, 4, 4e-6),
            point(PolicyKind::Discrete, 1, 1e-6),
            point(PolicyKind::Discrete, 2, 13e-6),
        ];
        let c = fig4(&points);
        assert_eq!(c.rows[0].cells[2].verdict, Verdict::Within);
        assert_eq!(c.rows[1].cells[2].verdict, Verdict::Within);
        assert!(c.rows[1].cells[2].ours.contains("13.0"), "{:?}", c.rows[1]);
    }
}
