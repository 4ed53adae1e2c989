//! Fuzzing by proptest (issue 7): what a user or a script hands the lab
//! never panics. `cafvi quadratic`'s input: arbitrary text, mutations of a
//! valid file and structurally valid JSON with hostile numbers and shapes;
//! whatever parses is evaluated by every policy without a panic.
//!
//! More cases: `PROPTEST_CASES=100000 cargo test --release --no-default-features --test fuzz_inputs`.

use cafvi_lab::experiment::quadratic_problems::{evaluate, parse};
use proptest::prelude::*;
use rand::rngs::StdRng;
use rand::SeedableRng;

const VALID: &str = r#"{"problems":[{"hessian":[[-2.0,0.5],[0.5,-1.0]],"gradient":[1.0,-0.5],"constant":0.25,"lower":[-3.0,-3.0],"upper":[3.0,3.0]}]}"#;

/// Parses `text`; evaluates what parsed. Panics only on a bug.
fn exercise(text: &str) {
    if let Ok(problems) = parse(text) {
        let mut rng = StdRng::seed_from_u64(0);
        for p in &problems {
            let result = evaluate(p, &mut rng);
            assert!(result.get("policies").is_some(), "{result}");
        }
    }
}

/// Numbers a hostile file holds (JSON has no NaN; 1e400 is out of range),
/// mostly finite ones in `range`.
fn number_in(range: std::ops::Range<f64>) -> impl Strategy<Value = String> {
    prop_oneof![
        400 => range.prop_map(|v| format!("{v}")),
        1 => Just("0".to_owned()),
        1 => Just("-0.0".to_owned()),
        1 => Just("1e308".to_owned()),
        1 => Just("-1e308".to_owned()),
        1 => Just("1e-320".to_owned()),
        1 => Just("1e400".to_owned()),
        1 => Just("null".to_owned()),
        1 => Just("\"3\"".to_owned()),
        1 => Just("[]".to_owned()),
    ]
}

/// A size: mostly `d`, sometimes one off.
fn near(d: usize) -> impl Strategy<Value = usize> {
    prop_oneof![8 => Just(d), 1 => Just(d + 1), 1 => Just(d.saturating_sub(1))]
}

fn number() -> impl Strategy<Value = String> {
    number_in(-10.0..10.0)
}

fn array_in(
    len: impl Strategy<Value = usize>,
    range: std::ops::Range<f64>,
) -> impl Strategy<Value = String> {
    len.prop_flat_map(move |n| prop::collection::vec(number_in(range.clone()), n))
        .prop_map(|v| format!("[{}]", v.join(",")))
}

/// A problem whose parts may disagree in size or hold bad numbers; the
/// Hessian is mostly symmetric, so that many problems parse.
fn problem() -> impl Strategy<Value = String> {
    (1usize..4).prop_flat_map(|d| {
        (
            prop::collection::vec(number(), d * d),
            prop::bool::weighted(0.1),
            near(d),
            array_in(near(d), -10.0..10.0),
            number(),
            array_in(near(d), -10.0..0.5),
            array_in(near(d), -0.5..10.0),
        )
            .prop_map(move |(h, asymmetric, rows, g, c, l, u)| {
                let entry = |i: usize, j: usize| {
                    let (a, b) = if asymmetric {
                        (i, j)
                    } else {
                        (i.min(j), i.max(j))
                    };
                    h[(a * d + b) % h.len()].clone()
                };
                let hessian: Vec<String> = (0..rows)
                    .map(|i| {
                        format!(
                            "[{}]",
                            (0..d).map(|j| entry(i, j)).collect::<Vec<_>>().join(",")
                        )
                    })
                    .collect();
                format!(
                    r#"{{"hessian":[{}],"gradient":{g},"constant":{c},"lower":{l},"upper":{u}}}"#,
                    hessian.join(",")
                )
            })
    })
}

proptest! {
    #![proptest_config(ProptestConfig::with_cases(2000))]

    #[test]
    fn arbitrary_text_never_panics(text in ".{0,200}") {
        exercise(&text);
    }

    #[test]
    fn a_mutated_valid_file_never_panics(
        edits in prop::collection::vec((0usize..VALID.len(), any::<char>(), any::<bool>()), 1..6)
    ) {
        let mut text: Vec<char> = VALID.chars().collect();
        for (at, c, insert) in edits {
            let at = at.min(text.len().saturating_sub(1));
            if insert || text.is_empty() {
                text.insert(at, c);
            } else {
                text.remove(at);
            }
        }
        exercise(&text.into_iter().collect::<String>());
    }
}

proptest! {
    #![proptest_config(ProptestConfig::with_cases(300))]

    // Every policy evaluates what parses (HOOT and HOO take thousands of
    // samples each at d_u = 3): fewer cases than the parser-only tests.
    #[test]
    fn hostile_shapes_and_numbers_never_panic(problems in prop::collection::vec(problem(), 0..4)) {
        exercise(&format!(r#"{{"problems":[{}]}}"#, problems.join(",")));
    }
}

#[test]
fn the_valid_file_parses_and_a_bad_one_says_where() {
    assert_eq!(parse(VALID).unwrap().len(), 1);
    let bad = VALID.replace("[-3.0,-3.0]", "[-3.0]");
    let err = parse(&bad).unwrap_err();
    assert!(err.starts_with("problem 0:"), "{err}");
}
