//! The paper's numbers (SPEC section 6), in one place, and the judgement of
//! whether one of ours falls within the paper's spread.
//!
//! The spread of a number is the paper's mean plus or minus its standard
//! deviation where the paper gives one (Table 3). Where it gives none
//! (Tables 2 and 4, the rendezvous) the spread is the value plus or minus
//! [`RELATIVE_TOLERANCE`] of it, at least [`ABSOLUTE_TOLERANCE`] (half the
//! last digit the paper prints), see [`PaperNumber::band`]. Statements
//! without a number (Figs. 3-5, "HOOT fails") are judged as claims that
//! hold or not.
//!
//! Where ours differ, [`why_ours_differ`] gives the reason from
//! REPRODUCTION.md itself (the file is compiled in), so the reason is
//! written once.

use crate::policy::PolicyKind;

pub use super::table2::PAPER_TABLE2;

/// Where the paper gives no standard deviation, ours is within its spread
/// when within this share of the paper's value (10 %).
pub const RELATIVE_TOLERANCE: f64 = 0.10;

/// The least half-width of a spread without a standard deviation: half the
/// last digit of a number printed with two decimals.
pub const ABSOLUTE_TOLERANCE: f64 = 0.005;

/// The spread rule in words, for a person (the lab shows it).
pub const SPREAD_RULE: &str = "Within: inside the paper's mean +- its standard deviation \
     where the paper gives one (Table 3); elsewhere inside the paper's value +- 10 % \
     (at least +- 0.005). Statements without a number are judged as stated.";

/// A number of the paper: a mean and, where it gives one, a standard deviation.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct PaperNumber {
    /// The value (a mean where `sd` is given).
    pub mean: f64,
    /// The standard deviation, where the paper gives one.
    pub sd: Option<f64>,
}

/// Whether ours falls within the paper's spread.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Verdict {
    /// Inside the spread, or the claim holds.
    Within,
    /// Outside the spread, or the claim fails.
    Outside,
    /// Nothing of ours to judge (no completed trial, a skipped policy).
    NotMeasured,
    /// The paper gives nothing for this cell.
    NoPaperValue,
}

impl Verdict {
    /// A claim's verdict.
    pub fn of_claim(holds: bool) -> Self {
        if holds {
            Self::Within
        } else {
            Self::Outside
        }
    }

    /// The mark shown beside a cell (none where the paper has no value).
    pub fn mark(self) -> &'static str {
        match self {
            Self::Within => "within",
            Self::Outside => "outside",
            Self::NotMeasured => "not measured",
            Self::NoPaperValue => "",
        }
    }
}

impl PaperNumber {
    /// A value with no standard deviation.
    pub const fn value(mean: f64) -> Self {
        Self { mean, sd: None }
    }

    /// A mean with its standard deviation.
    pub const fn mean_sd(mean: f64, sd: f64) -> Self {
        Self { mean, sd: Some(sd) }
    }

    /// The spread `[low, high]`: mean +- sd, or the value +- max(10 % of
    /// it, 0.005).
    pub fn band(&self) -> (f64, f64) {
        let half = self
            .sd
            .unwrap_or_else(|| (RELATIVE_TOLERANCE * self.mean.abs()).max(ABSOLUTE_TOLERANCE));
        (self.mean - half, self.mean + half)
    }

    /// Whether `ours` lies in [`Self::band`] (ends included); a non-finite
    /// `ours` is not measured.
    pub fn judge(&self, ours: f64) -> Verdict {
        if !ours.is_finite() {
            return Verdict::NotMeasured;
        }
        let (low, high) = self.band();
        Verdict::of_claim(low <= ours && ours <= high)
    }

    /// `"10.81 (3.12)"` or `"168.74"`, with `decimals` decimals.
    pub fn text(&self, decimals: usize) -> String {
        match self.sd {
            Some(sd) => format!("{:.decimals$} ({sd:.decimals$})", self.mean),
            None => format!("{:.decimals$}", self.mean),
        }
    }
}

/// One row of the paper's Table 3 (100 trials from 3 m away).
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct PaperTable3Row {
    /// The policy.
    pub policy: PolicyKind,
    /// Trials that reached the goal, in %.
    pub completed_percent: f64,
    /// Time to the goal, in s.
    pub t_s: PaperNumber,
    /// Final distance, in cm.
    pub p_cm: PaperNumber,
    /// Final swing, in deg.
    pub eta_deg: PaperNumber,
    /// Largest swing, in deg.
    pub max_eta_deg: PaperNumber,
    /// Planning time per trajectory, in s (Matlab, one i7 core).
    pub comp_time_s: PaperNumber,
}

const fn t3(
    policy: PolicyKind,
    completed_percent: f64,
    [t, t_sd, p, p_sd, e, e_sd, m, m_sd, c, c_sd]: [f64; 10],
) -> PaperTable3Row {
    PaperTable3Row {
        policy,
        completed_percent,
        t_s: PaperNumber::mean_sd(t, t_sd),
        p_cm: PaperNumber::mean_sd(p, p_sd),
        eta_deg: PaperNumber::mean_sd(e, e_sd),
        max_eta_deg: PaperNumber::mean_sd(m, m_sd),
        comp_time_s: PaperNumber::mean_sd(c, c_sd),
    }
}

/// The paper's Table 3, in its order (SPEC section 6).
pub const PAPER_TABLE3: [PaperTable3Row; 5] = [
    t3(
        PolicyKind::Discrete,
        70.0,
        [10.81, 3.12, 0.98, 0.33, 0.16, 0.14, 11.96, 1.63, 0.81, 0.23],
    ),
    t3(
        PolicyKind::Hoot,
        100.0,
        [8.49, 1.33, 0.83, 0.27, 0.18, 0.20, 12.93, 1.49, 0.48, 0.07],
    ),
    t3(
        PolicyKind::Manhattan,
        100.0,
        [8.66, 1.68, 0.89, 0.19, 0.15, 0.16, 12.24, 1.58, 0.24, 0.05],
    ),
    t3(
        PolicyKind::AxialSum,
        100.0,
        [8.55, 1.56, 0.85, 0.22, 0.20, 0.18, 12.61, 1.55, 0.17, 0.03],
    ),
    t3(
        PolicyKind::ConvexSum,
        100.0,
        [9.61, 1.62, 0.97, 0.07, 0.03, 0.06, 9.52, 1.29, 0.14, 0.02],
    ),
];

/// One row of the paper's Table 4 (flights).
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct PaperTable4Row {
    /// The policy.
    pub policy: PolicyKind,
    /// The largest swing in flight, in deg.
    pub max_eta_deg: f64,
    /// The energy of the load's motion, in J.
    pub energy_j: f64,
}

/// The paper's Table 4 (SPEC section 6).
pub const PAPER_TABLE4: [PaperTable4Row; 5] = [
    PaperTable4Row {
        policy: PolicyKind::Discrete,
        max_eta_deg: 15.21,
        energy_j: 0.0070,
    },
    PaperTable4Row {
        policy: PolicyKind::Hoot,
        max_eta_deg: 15.61,
        energy_j: 0.0087,
    },
    PaperTable4Row {
        policy: PolicyKind::Manhattan,
        max_eta_deg: 15.95,
        energy_j: 0.0105,
    },
    PaperTable4Row {
        policy: PolicyKind::AxialSum,
        max_eta_deg: 14.20,
        energy_j: 0.0086,
    },
    PaperTable4Row {
        policy: PolicyKind::ConvexSum,
        max_eta_deg: 12.36,
        energy_j: 0.0031,
    },
];

/// Rendezvous: Convex Sum's trajectory, in s.
pub const PAPER_RENDEZVOUS_CONVEX_SUM_T_S: f64 = 8.54;
/// Rendezvous: the time Convex Sum took to plan it, in s (Matlab).
pub const PAPER_RENDEZVOUS_CONVEX_SUM_COMP_S: f64 = 0.12;
/// Rendezvous: where HOOT stopped without meeting, in s.
pub const PAPER_RENDEZVOUS_HOOT_STOP_S: f64 = 101.44;

/// Fig. 5: learning curves settle by this iteration.
pub const PAPER_FIG5_SETTLED_BY: usize = 300;
/// Fig. 5: the axial policies learn at least this many times faster than
/// Discrete and HOOT ("an order of magnitude").
pub const PAPER_FIG5_SPEED_UP: f64 = 10.0;

/// A table or figure of the paper.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash, PartialOrd, Ord)]
pub enum Experiment {
    /// Table 2: gains and distances of the axial policies.
    Table2,
    /// Fig. 3: gain ratios over the quadratics' grid.
    Fig3,
    /// Fig. 4: decision time against d_u.
    Fig4,
    /// Table 3: cargo delivery from 3 m away.
    Table3,
    /// Fig. 5: learning time and curves.
    Fig5,
    /// Table 4: the flights.
    Table4,
    /// Sec. 4.3: the rendezvous.
    Rendezvous,
}

impl Experiment {
    /// Every one, in the paper's order.
    pub const ALL: [Experiment; 7] = [
        Self::Table2,
        Self::Fig3,
        Self::Fig4,
        Self::Table3,
        Self::Fig5,
        Self::Table4,
        Self::Rendezvous,
    ];

    /// The paper's name, `"Table 2"`, ...
    pub fn label(self) -> &'static str {
        match self {
            Self::Table2 => "Table 2",
            Self::Fig3 => "Fig. 3",
            Self::Fig4 => "Fig. 4",
            Self::Table3 => "Table 3",
            Self::Fig5 => "Fig. 5",
            Self::Table4 => "Table 4",
            Self::Rendezvous => "Rendezvous",
        }
    }

    /// The command that prints the same experiment.
    pub fn command(self) -> &'static str {
        match self {
            Self::Table2 => "cafvi table2",
            Self::Fig3 => "cafvi fig3 --out DIR",
            Self::Fig4 => "cafvi fig4",
            Self::Table3 => "cafvi table3 --trials N --seed 0 --policies P",
            Self::Fig5 => "cafvi fig5 --trials N --seed 0 --policies P --out DIR",
            Self::Table4 => "cafvi table4 --seed 0 --policies P",
            Self::Rendezvous => "cafvi rendezvous --seed 0 --policies P",
        }
    }

    /// The section of REPRODUCTION.md and the words that open its account
    /// of where ours differ.
    fn reproduction_passage(self) -> (&'static str, &'static str) {
        match self {
            Self::Table2 => ("### Table 2", "What does not:"),
            Self::Fig3 => ("### Fig. 3", "As in the paper:"),
            Self::Fig4 => ("### Fig. 4", "The time per decision is"),
            Self::Table3 => ("## Cargo delivery: Table 3", "What does not:"),
            Self::Fig5 => (
                "## Cargo delivery: Fig. 5 (learning)",
                "What does not reproduce:",
            ),
            Self::Table4 => (
                "## Cargo delivery: Table 4 (flight analogue)",
                "What does not:",
            ),
            Self::Rendezvous => (
                "## Rendezvous (Sec. 4.3, Figs. 8-9)",
                "What does not reproduce:",
            ),
        }
    }
}

/// REPRODUCTION.md, compiled in.
const REPRODUCTION_MD: &str = include_str!("../../REPRODUCTION.md");

/// Why ours differ from the paper in `experiment`: the passage of
/// REPRODUCTION.md that says so (from its opening words to the end of the
/// paragraph, markdown escapes and line breaks undone); `None` if the
/// section or the words are gone (a unit test checks they are there).
pub fn why_ours_differ(experiment: Experiment) -> Option<String> {
    let (heading, opening) = experiment.reproduction_passage();
    let level = heading.split(' ').next().unwrap_or("#");
    let start = REPRODUCTION_MD
        .lines()
        .position(|l| l.trim_end() == heading)?;
    let section: Vec<&str> = REPRODUCTION_MD
        .lines()
        .skip(start + 1)
        .take_while(|l| {
            !(l.starts_with('#') && l.split(' ').next().is_some_and(|h| h.len() <= level.len()))
        })
        .collect();
    let text = section.join("\n");
    text.split("\n\n").find_map(|paragraph| {
        let flat = paragraph
            .lines()
            .map(|l| match l.trim().strip_prefix("- ") {
                Some(item) => format!("\n* {item}"),
                None => format!(" {}", l.trim()),
            })
            .collect::<String>()
            .replace("\\|", "|")
            .replace('`', "");
        let from = flat.find(opening)?;
        Some(flat[from..].trim_end().to_owned())
    })
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn the_spread_is_mean_plus_minus_sd_where_given() {
        // Table 3, Convex Sum's time: 9.61 (1.62) s.
        let t = PaperNumber::mean_sd(9.61, 1.62);
        assert_eq!(t.judge(9.61), Verdict::Within);
        assert_eq!(t.judge(11.23), Verdict::Within);
        assert_eq!(t.judge(7.99), Verdict::Within);
        assert_eq!(t.judge(12.08), Verdict::Outside);
        assert_eq!(t.judge(7.98), Verdict::Outside);
        assert_eq!(t.judge(f64::NAN), Verdict::NotMeasured);
    }

    #[test]
    fn without_an_sd_the_spread_is_ten_percent_at_least_half_a_digit() {
        // The rendezvous' 8.54 s: [7.686, 9.394].
        let t = PaperNumber::value(PAPER_RENDEZVOUS_CONVEX_SUM_T_S);
        assert_eq!(t.judge(7.90), Verdict::Within);
        assert_eq!(t.judge(9.40), Verdict::Outside);
        assert_eq!(t.judge(7.68), Verdict::Outside);
        // Table 2's min du of 0.00: +- 0.005, not +- 0.
        let zero = PaperNumber::value(0.0);
        assert_eq!(zero.judge(0.004), Verdict::Within);
        assert_eq!(zero.judge(-0.004), Verdict::Within);
        assert_eq!(zero.judge(0.006), Verdict::Outside);
        // Table 2's max dQ: ours 24.83 against 168.74.
        assert_eq!(
            PaperNumber::value(PAPER_TABLE2[0].max_dq).judge(24.83),
            Verdict::Outside
        );
        assert_eq!(
            PaperNumber::value(PAPER_TABLE2[0].min_dq).judge(5.00),
            Verdict::Within
        );
        assert_eq!(
            PaperNumber::value(f64::INFINITY).judge(1.0),
            Verdict::Outside
        );
    }

    #[test]
    fn every_experiment_has_its_reason_in_reproduction_md() {
        for experiment in Experiment::ALL {
            let why = why_ours_differ(experiment)
                .unwrap_or_else(|| panic!("{experiment:?}: passage not found"));
            let (_, opening) = experiment.reproduction_passage();
            assert!(why.starts_with(opening), "{why}");
            assert!(why.len() > 60, "{experiment:?}: {why}");
            assert!(!why.contains("\\|") && !why.contains("\n\n"), "{why}");
        }
        // The passage stops at its paragraph's end, inside its section.
        let table3 = why_ours_differ(Experiment::Table3).unwrap();
        assert!(table3.contains("Times are longer"), "{table3}");
        assert!(table3.contains("Our sds of max swing"), "{table3}");
        assert!(!table3.contains("Fig. 5 (learning)"), "{table3}");
    }

    #[test]
    fn the_tables_hold_spec_section_6() {
        assert_eq!(PAPER_TABLE3.map(|r| r.policy), PolicyKind::PAPER);
        assert_eq!(PAPER_TABLE4.map(|r| r.policy), PolicyKind::PAPER);
        assert_eq!(PAPER_TABLE3[0].t_s.text(2), "10.81 (3.12)");
        assert_eq!(PAPER_TABLE3[4].max_eta_deg.text(2), "9.52 (1.29)");
        assert_eq!(PAPER_TABLE4[4].energy_j, 0.0031);
    }
}
