//! Beyond the paper: are the regression axis maximum's samples equally
//! noisy? `NoiseModel::axis_sample_weights` derives uniform weights from the
//! known process noise (the noise is added to the state, the same for every
//! sample; see its documentation). This measures the claim's limit on the
//! cargo task: along a noiseless Convex Sum flight, the empirical variance
//! of each of the `k = 7` samples per axis, and how much an oracle that
//! knew each sample's true variance (weights `1 / s_j^2`) would reduce the
//! error of the axis maximum against the noiseless one.
//!
//! `cargo test --no-default-features --test axis_weights -- --nocapture`
//! prints the numbers REPRODUCTION.md quotes.

use cafvi_lab::experiment::cargo::{self, CargoExperimentParams};
use cafvi_lab::policy::axis::axis_maximum_regression;
use cafvi_lab::policy::PolicyKind;
use cafvi_lab::system::noise::NoiseModel;
use cafvi_lab::system::ControlAffine;
use cafvi_lab::task::Task;
use rand::rngs::StdRng;
use rand::SeedableRng;

/// Per state along the flight and per axis: the spread of the samples'
/// variances (max / min) and the RMS error of the chosen input, uniform
/// weights against oracle weights.
struct AxisMeasure {
    variance_ratio: f64,
    rms_uniform: f64,
    rms_oracle: f64,
}

fn measure(sigma: f64, k: usize) -> Vec<(f64, usize, AxisMeasure)> {
    let mut p = CargoExperimentParams::default();
    p.learn.n_s = 200;
    p.learn.max_iterations = 40;
    let kind = PolicyKind::ConvexSum;
    let theta = cargo::learn(&p, kind, 1).unwrap().theta;
    let flight = cargo::plan(&p, kind, &theta, p.start_state(1), 1).unwrap();
    let task = p.task().unwrap();
    let system = task.system();
    let basis = task.basis();
    let bounds = system.input_bounds();
    let noise = NoiseModel::uniform(system.state_dim(), sigma, 0.0);
    let mut params = p.policy(kind).params;
    params.axis_samples = k;
    let mut rng = StdRng::seed_from_u64(7);
    let (draws, decisions) = (4000, 1000);
    let mut out = Vec::new();
    let last = flight.rows.len() - 1;
    for row in [0, last / 4, last / 2, 3 * last / 4, last] {
        let x = &flight.rows[row].x;
        for axis in 0..bounds.dim() {
            let (lower, upper) = (bounds.lower()[axis], bounds.upper()[axis]);
            let points = params.axis_sample_points(lower, upper);
            let t = points.as_slice();
            let sample = |tj: f64, noisy: bool, rng: &mut StdRng| {
                let mut u = vec![0.0; bounds.dim()];
                u[axis] = tj;
                let mut x_next = vec![0.0; x.len()];
                system.step(x, &u, &mut x_next);
                if noisy {
                    noise.perturb_process(rng, &mut x_next);
                }
                basis.value(&theta, &x_next)
            };
            let exact: Vec<f64> = t.iter().map(|&tj| sample(tj, false, &mut rng)).collect();
            let variance: Vec<f64> = t
                .iter()
                .enumerate()
                .map(|(j, &tj)| {
                    (0..draws)
                        .map(|_| (sample(tj, true, &mut rng) - exact[j]).powi(2))
                        .sum::<f64>()
                        / draws as f64
                })
                .collect();
            let oracle: Vec<f64> = variance.iter().map(|v| 1.0 / v).collect();
            let truth = axis_maximum_regression(t, &exact, None, lower, upper).choice();
            let (mut e_uniform, mut e_oracle) = (0.0, 0.0);
            for _ in 0..decisions {
                let q: Vec<f64> = t.iter().map(|&tj| sample(tj, true, &mut rng)).collect();
                let u = axis_maximum_regression(t, &q, None, lower, upper).choice();
                let o = axis_maximum_regression(t, &q, Some(&oracle), lower, upper).choice();
                e_uniform += (u - truth).powi(2);
                e_oracle += (o - truth).powi(2);
            }
            let (min, max) = variance
                .iter()
                .fold((f64::INFINITY, 0.0f64), |(a, b), &v| (a.min(v), b.max(v)));
            out.push((
                flight.rows[row].t_s,
                axis,
                AxisMeasure {
                    variance_ratio: max / min,
                    rms_uniform: (e_uniform / decisions as f64).sqrt(),
                    rms_oracle: (e_oracle / decisions as f64).sqrt(),
                },
            ));
        }
    }
    out
}

/// The claim: along the whole flight the samples of an axis are about
/// equally noisy (the largest variance at most 1.5 times the smallest;
/// nearest to uniform far from the goal, least so near it, where `grad V`
/// is small and changes most along an axis), and weights from the true
/// per-sample variances, which no policy knows, would cut the axis
/// maximum's error by less than 5 %.
#[test]
fn axis_samples_are_about_equally_noisy_and_oracle_weights_gain_little() {
    let sigma = 1e-3;
    let rows = measure(sigma, 7);
    eprintln!("sigma = {sigma}, k = 7: t_s axis var_max/var_min rms_uniform rms_oracle (m/s^2)");
    for (t_s, axis, m) in &rows {
        eprintln!(
            "{t_s:6.2} {axis} {:10.3} {:10.4} {:10.4}",
            m.variance_ratio, m.rms_uniform, m.rms_oracle
        );
    }
    assert_eq!(rows.len(), 15);
    for (t_s, axis, m) in &rows {
        assert!(
            m.variance_ratio < 1.5,
            "t = {t_s}, axis {axis}: variance ratio {}",
            m.variance_ratio
        );
        assert!(
            m.rms_oracle > 0.95 * m.rms_uniform,
            "t = {t_s}, axis {axis}: oracle {} uniform {}",
            m.rms_oracle,
            m.rms_uniform
        );
    }
}
