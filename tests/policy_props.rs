//! The policies against exact answers, over random concave quadratics
//! (Theorem 3.4's admissibility, Appendix C's optimality, consistency, box
//! constraints), and the baselines against brute force.

use cafvi_lab::policy::{InputBox, Policy, PolicyKind, PolicyParams};
use cafvi_lab::quadratic::Quadratic;
use nalgebra::{DMatrix, DVector};
use proptest::prelude::*;
use rand::rngs::StdRng;
use rand::SeedableRng;

/// A random strictly concave quadratic: `H = -R diag(lambda) R^T` with a
/// random rotation R (or none, `diagonal`), curvatures spread over two orders
/// of magnitude (eccentric), a gradient, and a box whose bounds may or may
/// not be active.
#[derive(Clone, Debug)]
struct Case {
    q: Quadratic,
    bounds: InputBox,
}

fn case(max_dim: usize, diagonal: bool) -> impl Strategy<Value = Case> {
    (1..=max_dim).prop_flat_map(move |d| {
        (
            prop::collection::vec(0.1f64..10.0, d),
            prop::collection::vec(-1.0f64..1.0, d * d),
            prop::collection::vec(-20.0f64..20.0, d),
            prop::collection::vec(0.05f64..8.0, d),
            prop::collection::vec(0.05f64..8.0, d),
            -5.0f64..5.0,
        )
            .prop_map(move |(curv, raw, g, lo, hi, c)| {
                let r = if diagonal {
                    DMatrix::identity(d, d)
                } else {
                    DMatrix::from_column_slice(d, d, &raw).qr().q()
                };
                let h = -(&r * DMatrix::from_diagonal(&DVector::from_vec(curv)) * r.transpose());
                let h = 0.5 * (&h + h.transpose());
                let q = Quadratic::from_parts(h, DVector::from_vec(g), c);
                let bounds = InputBox::new(lo.iter().map(|x| -x).collect(), hi).unwrap();
                Case { q, bounds }
            })
    })
}

fn decide(kind: PolicyKind, params: PolicyParams, case: &Case) -> cafvi_lab::policy::Decision {
    let policy = Policy { kind, params };
    let mut rng = StdRng::seed_from_u64(7);
    policy.decide(&mut |u| case.q.value(u), &case.bounds, &mut rng)
}

/// Whether the gradient at 0 points into the box along some axis, so that
/// some input strictly improves on Q(0).
fn improvable(case: &Case) -> bool {
    let g = case.q.gradient_at(&vec![0.0; case.q.dim()]);
    (0..case.q.dim()).any(|i| {
        (g[i] > 1e-6 && case.bounds.upper()[i] > 0.0)
            || (g[i] < -1e-6 && case.bounds.lower()[i] < 0.0)
    })
}

fn tol(case: &Case) -> f64 {
    1e-9 * (1.0 + case.q.value(&vec![0.0; case.q.dim()]).abs())
}

proptest! {
    #![proptest_config(ProptestConfig::with_cases(256))]

    /// Theorem 3.4: Q(h) >= Q(0), strictly where Q can improve; h in U.
    #[test]
    fn axial_policies_are_admissible_and_stay_in_the_box(case in case(12, false)) {
        let q0 = case.q.value(&vec![0.0; case.q.dim()]);
        for kind in PolicyKind::AXIAL {
            let d = decide(kind, PolicyParams::default(), &case);
            prop_assert!(case.bounds.contains(&d.u), "{kind} left the box: {:?}", d.u);
            prop_assert!((d.q - case.q.value(&d.u)).abs() <= tol(&case));
            prop_assert!(d.q >= q0 - tol(&case), "{kind}: Q(h) = {} < Q(0) = {q0}", d.q);
            if improvable(&case) {
                prop_assert!(d.q > q0, "{kind}: no strict gain where one exists");
            }
            prop_assert_eq!(d.axes_without_maximum, 0);
        }
    }

    /// Appendix C: with a diagonal Hessian (independent inputs), Manhattan
    /// and Axial Sum reach the box-constrained optimum.
    #[test]
    fn manhattan_and_axial_sum_are_optimal_for_independent_inputs(case in case(12, true)) {
        let star = case.q.box_maximum(&case.bounds).unwrap();
        let q_star = case.q.value(&star);
        for kind in [PolicyKind::Manhattan, PolicyKind::AxialSum] {
            let d = decide(kind, PolicyParams::default(), &case);
            prop_assert!((d.q - q_star).abs() <= 1e-9 * (1.0 + q_star.abs()), "{kind}: {} vs {q_star}", d.q);
            for (a, b) in d.u.iter().zip(&star) {
                prop_assert!((a - b).abs() <= 1e-7, "{kind}: {:?} vs {:?}", d.u, star);
            }
        }
    }

    /// Consistency (Sec. 3.2): any three distinct sample points per axis
    /// give the same choice.
    #[test]
    fn the_choice_does_not_depend_on_the_sample_points(
        case in case(12, false),
        mut f in prop::array::uniform3(-1.0f64..1.0),
    ) {
        prop_assume!((f[0] - f[1]).abs() > 0.05 && (f[1] - f[2]).abs() > 0.05 && (f[0] - f[2]).abs() > 0.05);
        f.sort_by(f64::total_cmp);
        for kind in PolicyKind::AXIAL {
            let base = decide(kind, PolicyParams::default(), &case);
            let other = decide(kind, PolicyParams { axis_sample_fractions: f, ..PolicyParams::default() }, &case);
            for (a, b) in base.u.iter().zip(&other.u) {
                prop_assert!((a - b).abs() <= 1e-6 * (1.0 + a.abs()), "{kind}: {:?} vs {:?} with {f:?}", base.u, other.u);
            }
        }
    }

    /// The exact optimum satisfies the KKT conditions of the box.
    #[test]
    fn the_box_maximum_is_a_kkt_point(case in case(12, false)) {
        let star = case.q.box_maximum(&case.bounds).unwrap();
        prop_assert!(case.bounds.contains(&star));
        let g = case.q.gradient_at(&star);
        let scale = 1e-7 * (1.0 + g.amax());
        for i in 0..star.len() {
            let (l, u) = (case.bounds.lower()[i], case.bounds.upper()[i]);
            if star[i] > l + 1e-12 && star[i] < u - 1e-12 {
                prop_assert!(g[i].abs() <= scale, "interior gradient {}", g[i]);
            } else if star[i] >= u - 1e-12 {
                prop_assert!(g[i] >= -scale);
            } else {
                prop_assert!(g[i] <= scale);
            }
        }
        // And no policy beats it.
        for kind in PolicyKind::AXIAL {
            let d = decide(kind, PolicyParams::default(), &case);
            prop_assert!(d.q <= case.q.value(&star) + tol(&case));
        }
    }

    /// Discrete equals brute force over its grid; HOOT and HOO stay in U.
    #[test]
    fn baselines_match_brute_force_and_stay_in_the_box(case in case(3, false)) {
        let n: usize = 13;
        let d = decide(PolicyKind::Discrete, PolicyParams::default(), &case);
        let dim = case.q.dim();
        let mut best = f64::NEG_INFINITY;
        for k in 0..n.pow(dim as u32) {
            let u: Vec<f64> = (0..dim).map(|i| {
                let idx = (k / n.pow((dim - 1 - i) as u32)) % n;
                let (l, h) = (case.bounds.lower()[i], case.bounds.upper()[i]);
                if idx + 1 == n { h } else { l + (h - l) * idx as f64 / (n - 1) as f64 }
            }).collect();
            best = best.max(case.q.value(&u));
        }
        prop_assert_eq!(d.q, best);
        prop_assert_eq!(d.samples, 13u64.pow(dim as u32));
        for kind in [PolicyKind::Hoot, PolicyKind::Hoo] {
            let d = decide(kind, PolicyParams::default(), &case);
            prop_assert!(case.bounds.contains(&d.u), "{kind} left the box: {:?}", d.u);
        }
    }

    /// A decision draws from the generator only where its policy says it
    /// does, which lets learners with one seed share their state sets
    /// (`LearnerGroup`).
    /// A decision's `q` is Q sampled at the input it chose, bit for bit:
    /// the learner takes it for line 9's transition.
    #[test]
    fn every_policy_reports_q_at_its_choice(case in case(3, false), seed in 0u64..100) {
        for kind in PolicyKind::ALL {
            let d = Policy::new(kind).decide(
                &mut |u| case.q.value(u),
                &case.bounds,
                &mut StdRng::seed_from_u64(seed),
            );
            prop_assert_eq!(d.q.to_bits(), case.q.value(&d.u).to_bits(), "{}", kind);
        }
    }

    #[test]
    fn only_the_policies_that_say_so_draw_random_numbers(case in case(3, false)) {
        for kind in PolicyKind::ALL {
            let policy = Policy::new(kind);
            let mut rng = StdRng::seed_from_u64(11);
            policy.decide(&mut |u| case.q.value(u), &case.bounds, &mut rng);
            let untouched = rng == StdRng::seed_from_u64(11);
            prop_assert_eq!(untouched, !kind.draws_random_numbers(), "{}", kind);
        }
    }
}

#[test]
fn hoo_approaches_the_optimum_with_more_budget() {
    let q = Quadratic::new(&[vec![-2.0, 0.5], vec![0.5, -1.0]], &[1.0, -1.5], 0.0).unwrap();
    let bounds = InputBox::symmetric(2, 3.0).unwrap();
    let star = q.box_maximum(&bounds).unwrap();
    let q_star = q.value(&star);
    let regret = |budget: usize| {
        // Mean regret over seeds, so one lucky run does not decide.
        (0..10)
            .map(|seed| {
                let policy = Policy {
                    kind: PolicyKind::Hoo,
                    params: PolicyParams {
                        hoo_budget: Some(budget),
                        ..PolicyParams::default()
                    },
                };
                let mut rng = StdRng::seed_from_u64(seed);
                q_star - policy.decide(&mut |u| q.value(u), &bounds, &mut rng).q
            })
            .sum::<f64>()
            / 10.0
    };
    let (small, large) = (regret(50), regret(5000));
    assert!(
        large < small,
        "regret {large} with 5000 samples, {small} with 50"
    );
    assert!(
        large < 1e-2 * (1.0 + q_star.abs()),
        "regret {large} with 5000 samples"
    );
}

#[test]
fn seeded_hoo_repeats_exactly() {
    let q = Quadratic::new(&[vec![-2.0, 0.5], vec![0.5, -1.0]], &[1.0, -1.5], 0.0).unwrap();
    let bounds = InputBox::symmetric(2, 3.0).unwrap();
    let run = |seed| {
        let mut rng = StdRng::seed_from_u64(seed);
        Policy::new(PolicyKind::Hoo).decide(&mut |u| q.value(u), &bounds, &mut rng)
    };
    assert_eq!(run(3), run(3));
    assert_ne!(run(3).u, run(4).u);
}

#[test]
fn hoot_samples_three_levels_of_eleven_per_axis() {
    let q = Quadratic::new(&[vec![-2.0, 0.0], vec![0.0, -1.0]], &[1.0, -1.5], 0.0).unwrap();
    let bounds = InputBox::symmetric(2, 3.0).unwrap();
    let mut rng = StdRng::seed_from_u64(0);
    let d = Policy::new(PolicyKind::Hoot).decide(&mut |u| q.value(u), &bounds, &mut rng);
    assert_eq!(d.samples, 3 * 121);
    // The finest level spans 6/100 per axis: within its spacing of u* = (0.5, -1.5).
    assert!(
        (d.u[0] - 0.5).abs() <= 0.06 / 10.0 + 1e-12 && (d.u[1] + 1.5).abs() <= 0.06 / 10.0 + 1e-12
    );
}

#[test]
fn axial_sample_counts_are_linear_in_the_input_dimension() {
    for d_u in [1usize, 8, 64] {
        let q = cafvi_lab::experiment::fig4::RankOneQuadratic::random(
            d_u,
            &mut StdRng::seed_from_u64(1),
        );
        let bounds = InputBox::symmetric(d_u, 3.0).unwrap();
        for kind in PolicyKind::AXIAL {
            let policy = Policy::new(kind);
            let d = policy.decide(&mut |u| q.value(u), &bounds, &mut StdRng::seed_from_u64(0));
            assert_eq!(
                Some(d.samples),
                policy.params.samples_per_decision(kind, d_u),
                "{kind} at {d_u}"
            );
        }
    }
}

#[test]
fn a_flat_q_chooses_zero_and_says_so() {
    let bounds = InputBox::symmetric(3, 1.0).unwrap();
    for kind in PolicyKind::AXIAL {
        let d = Policy::new(kind).decide(&mut |_| 4.0, &bounds, &mut StdRng::seed_from_u64(0));
        assert_eq!(d.u, vec![0.0; 3]);
        assert_eq!(d.axes_without_maximum, 3);
    }
}

#[test]
fn bad_settings_are_refused() {
    let p = PolicyParams::default();
    assert!(
        p.validate(PolicyKind::Discrete, 7).is_err(),
        "13^7 samples must be refused"
    );
    assert!(p.validate(PolicyKind::ConvexSum, 4000).is_ok());
    let bad = PolicyParams {
        axis_sample_fractions: [0.0, 0.0, 1.0],
        ..p.clone()
    };
    assert!(bad.validate(PolicyKind::Manhattan, 2).is_err());
    let bad = PolicyParams {
        lambda_weights: Some(vec![0.5, 0.6]),
        ..p.clone()
    };
    assert!(bad.validate(PolicyKind::ConvexSum, 2).is_err());
    let bad = PolicyParams {
        axis_sample_fractions: [f64::NAN, 0.0, 1.0],
        ..p
    };
    assert!(bad.validate(PolicyKind::Manhattan, 2).is_err());
    assert!(InputBox::new(vec![], vec![]).is_err());
    assert!(InputBox::new(vec![1.0], vec![2.0]).is_err());
    assert!(InputBox::new(vec![2.0], vec![-2.0]).is_err());
    assert!(InputBox::new(vec![f64::NEG_INFINITY], vec![2.0]).is_err());
    assert!(InputBox::symmetric(100_000, 1.0).is_err());
}

/// Beyond the paper: the stochastic axis maximum (least squares over k
/// samples per axis) on a noiseless quadratic equals eq. (12)'s choice, and
/// every decision takes the samples `samples_per_decision` promises.
mod regression {
    use super::*;

    proptest! {
        #![proptest_config(ProptestConfig::with_cases(64))]

        #[test]
        fn without_noise_the_fit_is_eq_12(case in case(6, false), k in 4usize..=15) {
            for kind in PolicyKind::AXIAL {
                let exact = decide(kind, PolicyParams::default(), &case);
                let params = PolicyParams { axis_samples: k, ..PolicyParams::default() };
                let fitted = decide(kind, params.clone(), &case);
                let scale = case.bounds.upper().iter().chain(case.bounds.lower()).fold(1.0f64, |a, b| a.max(b.abs()));
                for (a, b) in exact.u.iter().zip(&fitted.u) {
                    prop_assert!((a - b).abs() <= 1e-7 * scale, "{kind} k = {k}: {:?} vs {:?}", exact.u, fitted.u);
                }
                prop_assert_eq!(
                    Some(fitted.samples),
                    params.samples_per_decision(kind, case.bounds.dim()),
                    "{} k = {}", kind, k
                );
            }
        }

        #[test]
        fn with_three_samples_the_regression_path_is_eq_12_bit_for_bit(case in case(6, false)) {
            for kind in PolicyKind::AXIAL {
                let params = PolicyParams { axis_samples: 3, axis_sample_weights: Some(vec![1.0, 2.0, 3.0]), ..PolicyParams::default() };
                prop_assert_eq!(decide(kind, PolicyParams::default(), &case), decide(kind, params, &case));
            }
        }
    }

    /// The RMS error of the fitted vertex of `-(t - 0.7)^2 + 2` on [-3, 3]
    /// under sample noise of sd 0.5, over 2000 seeded repetitions.
    fn vertex_rms_error(k: usize) -> f64 {
        use cafvi_lab::policy::axis::axis_maximum_regression;
        use cafvi_lab::system::noise::standard_normal;
        let mut rng = StdRng::seed_from_u64(k as u64);
        let t: Vec<f64> = (0..k)
            .map(|j| -3.0 + 6.0 * j as f64 / (k - 1) as f64)
            .collect();
        let reps = 2000;
        let sum: f64 = (0..reps)
            .map(|_| {
                let q: Vec<f64> = t
                    .iter()
                    .map(|t| -(t - 0.7) * (t - 0.7) + 2.0 + 0.5 * standard_normal(&mut rng))
                    .collect();
                let m = axis_maximum_regression(&t, &q, None, -3.0, 3.0).choice();
                (m - 0.7) * (m - 0.7)
            })
            .sum();
        (sum / reps as f64).sqrt()
    }

    #[test]
    fn the_fit_recovers_a_noisy_parabola_better_with_more_samples() {
        let errors: Vec<(usize, f64)> =
            [3, 5, 9, 17, 33].map(|k| (k, vertex_rms_error(k))).to_vec();
        for pair in errors.windows(2) {
            assert!(pair[1].1 < pair[0].1, "{errors:?}");
        }
        // Least squares: the error falls roughly as 1 / sqrt(k).
        assert!(errors[4].1 < 0.45 * errors[0].1, "{errors:?}");
        assert!(errors[4].1 < 0.1, "{errors:?}");
    }

    #[test]
    fn bad_axis_sample_settings_are_refused() {
        for k in [0, 1, 2, 65, usize::MAX] {
            let p = PolicyParams {
                axis_samples: k,
                ..PolicyParams::default()
            };
            assert!(p.validate(PolicyKind::Manhattan, 3).is_err(), "k = {k}");
        }
        for w in [
            vec![1.0; 4],
            vec![1.0, -1.0, 1.0],
            vec![1.0, f64::NAN, 1.0],
            vec![0.0; 3],
        ] {
            let p = PolicyParams {
                axis_sample_weights: Some(w.clone()),
                ..PolicyParams::default()
            };
            assert!(p.validate(PolicyKind::ConvexSum, 3).is_err(), "{w:?}");
        }
    }
}

/// Grids larger than one block of Q's samples (a last axis in pieces, a
/// leading axis stepped) still give brute force's first best point.
#[test]
fn discrete_on_grids_beyond_one_block_is_brute_force() {
    for (dim, points) in [(1usize, 10_000usize), (2, 100), (3, 20)] {
        let q = cafvi_lab::experiment::fig4::RankOneQuadratic::random(
            dim,
            &mut StdRng::seed_from_u64(dim as u64),
        );
        let bounds = InputBox::symmetric(dim, 3.0).unwrap();
        let params = PolicyParams {
            discrete_points: points,
            ..PolicyParams::default()
        };
        let policy = Policy {
            kind: PolicyKind::Discrete,
            params,
        };
        let mut rng = StdRng::seed_from_u64(0);
        let d = policy.decide(&mut |u| q.value(u), &bounds, &mut rng);
        let at = |idx: usize| {
            if idx + 1 == points {
                3.0
            } else {
                -3.0 + 6.0 * idx as f64 / (points - 1) as f64
            }
        };
        let (mut best_u, mut best_q) = (vec![], f64::NEG_INFINITY);
        for k in 0..points.pow(dim as u32) {
            let u: Vec<f64> = (0..dim)
                .map(|i| at((k / points.pow((dim - 1 - i) as u32)) % points))
                .collect();
            let value = q.value(&u);
            if value > best_q {
                (best_u, best_q) = (u, value);
            }
        }
        assert_eq!((d.u, d.q), (best_u, best_q), "d = {dim}, {points} points");
        assert_eq!(d.samples, points.pow(dim as u32) as u64);
    }
}
