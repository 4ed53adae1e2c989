//! Table 2 and Fig. 3 on SPEC section 4's setup, pinned.

use cafvi_lab::experiment::fig3::{self, Fig3Params};
use cafvi_lab::experiment::table2::table2;
use cafvi_lab::policy::PolicyKind;

fn paper_grid() -> fig3::Fig3 {
    fig3::compute(&Fig3Params::default(), |_| {}).unwrap()
}

/// SPEC section 4: these values reproduce Table 2's min dQ of 5.00 for
/// Manhattan (and about 3.4 for the others).
#[test]
fn manhattan_min_gain_is_five() {
    let rows = table2(&paper_grid()).unwrap();
    assert_eq!(rows[0].policy, PolicyKind::Manhattan);
    assert!(
        (rows[0].min_dq - 5.00).abs() < 0.005,
        "min dQ {}",
        rows[0].min_dq
    );
    for row in &rows[1..] {
        assert!((row.min_dq - 3.40).abs() < 0.05, "{:?}", row);
    }
    // Manhattan and Axial Sum hit the optimum somewhere (min du = 0).
    assert!(rows[0].min_du < 1e-9 && rows[1].min_du < 1e-9);
    assert!(
        rows[2].min_du > 0.01,
        "Convex Sum never picks u* exactly here"
    );
}

/// Fig. 3: every gain ratio is strictly positive (admissibility, Prop. 3.4)
/// and at most 1; white cells are exactly the non-elliptic ones.
#[test]
fn gain_ratios_lie_in_zero_one() {
    let grid = paper_grid();
    let params = &grid.params;
    for iy in 0..params.y.steps {
        for ix in 0..params.x.steps {
            let q = params.quadratic(params.x.value(ix), params.y.value(iy));
            match grid.cell(ix, iy) {
                None => assert!(!q.is_elliptic()),
                Some(cell) => {
                    assert!(q.is_elliptic());
                    for o in cell.outcomes {
                        let r = o.gain_ratio.unwrap();
                        assert!(r > 0.0 && r <= 1.0 + 1e-9, "gain ratio {r} at c = {}", q.c);
                    }
                }
            }
        }
    }
}

/// Sec. 4.1: Manhattan and Axial Sum do best near circles and degrade as
/// the eccentricity grows; Convex Sum does its best on elongated ellipses
/// (on a circle it reaches exactly 3/4: it halves u* on both axes).
#[test]
fn manhattan_prefers_circles_and_convex_sum_peaks_on_elongated_ellipses() {
    let grid = fig3::compute(&Fig3Params::eccentricity_rotation(), |_| {}).unwrap();
    let ratios = |policy: usize, ecc_range: std::ops::Range<f64>| -> Vec<f64> {
        grid.cells
            .iter()
            .flatten()
            .filter(|c| ecc_range.contains(&c.eccentricity))
            .filter_map(|c| c.outcomes[policy].gain_ratio)
            .collect()
    };
    let mean = |v: Vec<f64>| v.iter().sum::<f64>() / v.len() as f64;
    let max = |v: Vec<f64>| v.into_iter().fold(f64::NEG_INFINITY, f64::max);
    let (round, elongated) = (0.0..0.3, 0.9..1.0);
    assert!(
        mean(ratios(0, round.clone())) > mean(ratios(0, elongated.clone())),
        "Manhattan"
    );
    assert!(
        mean(ratios(1, round.clone())) > mean(ratios(1, elongated.clone())),
        "Axial Sum"
    );
    let circle = ratios(2, 0.0..1e-9);
    assert!(
        circle.iter().all(|r| (r - 0.75).abs() < 1e-9),
        "Convex Sum on a circle: {circle:?}"
    );
    assert!(
        max(ratios(2, elongated)) > max(ratios(2, round)) + 0.1,
        "Convex Sum"
    );
}

#[test]
fn bad_parameters_are_refused() {
    let mut p = Fig3Params {
        a: f64::NAN,
        ..Fig3Params::default()
    };
    assert!(fig3::compute(&p, |_| {}).is_err());
    p = Fig3Params {
        lower: [1.0, -3.0],
        ..Fig3Params::default()
    };
    assert!(fig3::compute(&p, |_| {}).is_err());
    p = Fig3Params::default();
    p.x.steps = 1;
    assert!(fig3::compute(&p, |_| {}).is_err());
    p = Fig3Params::default();
    p.y.max = f64::INFINITY;
    assert!(fig3::compute(&p, |_| {}).is_err());
}
