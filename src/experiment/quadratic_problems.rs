//! `cafvi quadratic`'s input and output (SPEC section 7): problems
//! `Q(u) = 0.5 u^T H u + g^T u + c` on boxes, read from JSON and validated,
//! and every policy's pick with its gain ratio against the exact
//! box-constrained optimum. In the library so that the parser is fuzzed
//! (`tests/fuzz_inputs.rs`).

use crate::policy::{InputBox, Policy, PolicyError, PolicyKind};
use crate::quadratic::{Concavity, Quadratic};
use rand::rngs::StdRng;
use serde::Deserialize;
use serde_json::{json, Value};

/// The most samples a baseline may take per decision in `quadratic` and
/// `fig4`; beyond it the policy is skipped, with the reason.
pub const MAX_BASELINE_SAMPLES: u64 = 1_000_000;

/// One problem: a quadratic and its input box, of the same dimension.
#[derive(Clone, Debug)]
pub struct Problem {
    /// `Q`.
    pub q: Quadratic,
    /// The box `U`.
    pub bounds: InputBox,
}

#[derive(Deserialize)]
#[serde(deny_unknown_fields)]
struct ProblemsFile {
    problems: Vec<ProblemJson>,
}

#[derive(Deserialize)]
#[serde(deny_unknown_fields)]
struct ProblemJson {
    hessian: Vec<Vec<f64>>,
    gradient: Vec<f64>,
    #[serde(default)]
    constant: f64,
    lower: Vec<f64>,
    upper: Vec<f64>,
}

/// Reads `{"problems":[{"hessian":[[..]],"gradient":[..],"constant":c,"lower":[..],"upper":[..]}]}`;
/// any bad field is refused with where it is.
pub fn parse(text: &str) -> Result<Vec<Problem>, String> {
    let file: ProblemsFile = serde_json::from_str(text).map_err(|e| e.to_string())?;
    file.problems
        .iter()
        .enumerate()
        .map(|(k, p)| {
            let at = |e: PolicyError| format!("problem {k}: {e}");
            let q = Quadratic::new(&p.hessian, &p.gradient, p.constant).map_err(at)?;
            let bounds = InputBox::new(p.lower.clone(), p.upper.clone()).map_err(at)?;
            if bounds.dim() != q.dim() {
                return Err(format!(
                    "problem {k}: the box has {} dimensions, the quadratic {}",
                    bounds.dim(),
                    q.dim()
                ));
            }
            Ok(Problem { q, bounds })
        })
        .collect()
}

/// Every policy's pick, `Q` there and its gain ratio; the exact optimum
/// (null where `Q` is not strictly concave); the policies skipped.
pub fn evaluate(problem: &Problem, rng: &mut StdRng) -> Value {
    let (q, bounds) = (&problem.q, &problem.bounds);
    let concavity = q.concavity();
    let q0 = q.value(&vec![0.0; q.dim()]);
    let optimum = q.box_maximum(bounds).map(|u| (q.value(&u), u));
    let mut policies = serde_json::Map::new();
    let mut skipped = Vec::new();
    let order = [
        PolicyKind::Manhattan,
        PolicyKind::ConvexSum,
        PolicyKind::AxialSum,
        PolicyKind::Hoot,
        PolicyKind::Discrete,
        PolicyKind::Hoo,
    ];
    for kind in order {
        let policy = Policy::new(kind);
        match policy.params.samples_per_decision(kind, q.dim()) {
            Some(n) if n <= MAX_BASELINE_SAMPLES => {}
            _ => {
                skipped.push(format!(
                    "{}: more than {MAX_BASELINE_SAMPLES} samples at d_u = {}",
                    kind.key(),
                    q.dim()
                ));
                continue;
            }
        }
        let d = policy.decide(&mut |u| q.value(u), bounds, rng);
        let gain_ratio = optimum.as_ref().and_then(|(q_star, _)| {
            let best = q_star - q0;
            (best > 1e-12 * q0.abs().max(1.0)).then(|| (d.q - q0) / best)
        });
        policies.insert(
            kind.key().into(),
            json!({ "u": d.u, "q": d.q, "gain_ratio": gain_ratio, "samples": d.samples }),
        );
    }
    json!({
        "concave": concavity == Concavity::Strict,
        "concavity": concavity,
        "optimum": optimum.map(|(value, u)| json!({ "u": u, "q": value })),
        "policies": policies,
        "skipped": skipped,
    })
}
