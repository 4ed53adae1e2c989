//! The corrected load model (SPEC section 3): energy-keeping swing, rest,
//! the small-angle period and control-affinity (eq. 1).

use cafvi_lab::system::cargo::{CargoParams, CargoSystem, SwingStep, STATE_DIM, SWING};
use cafvi_lab::system::ControlAffine;
use proptest::prelude::*;

fn system(step: SwingStep) -> CargoSystem {
    CargoSystem::new(CargoParams {
        swing_step: step,
        ..CargoParams::default()
    })
    .unwrap()
}

/// Runs `steps` hovering steps (u = 0) and returns every state.
fn hover(sys: &CargoSystem, x0: Vec<f64>, steps: usize) -> Vec<Vec<f64>> {
    let mut states = vec![x0];
    let mut next = vec![0.0; STATE_DIM];
    for _ in 0..steps {
        sys.step(states.last().unwrap(), &[0.0; 3], &mut next);
        states.push(next.clone());
    }
    states
}

fn swing_deg(x: &[f64]) -> f64 {
    x[SWING]
        .iter()
        .map(|v| v * v)
        .sum::<f64>()
        .sqrt()
        .to_degrees()
}

fn swinging(phi_rad: f64) -> Vec<f64> {
    let mut x = vec![0.0; STATE_DIM];
    x[SWING.start + 1] = phi_rad;
    x
}

#[test]
fn free_ten_degree_swing_keeps_its_amplitude_over_a_minute() {
    let sys = system(SwingStep::SemiImplicit);
    let states = hover(&sys, swinging(10f64.to_radians()), 3000); // 60 s at 50 Hz
    let window = 150; // 3 s, about two periods
    let first = states[..window]
        .iter()
        .map(|x| swing_deg(x))
        .fold(0.0, f64::max);
    let last = states[states.len() - window..]
        .iter()
        .map(|x| swing_deg(x))
        .fold(0.0, f64::max);
    assert!((first - 10.0).abs() < 0.01, "first amplitude {first}");
    assert!(
        (last - first).abs() / first < 1e-3,
        "amplitude {first} -> {last} deg"
    );
}

#[test]
fn printed_eq16_step_pumps_energy_into_the_swing() {
    // Why the semi-implicit step: eq. (16)'s explicit rule grows the amplitude.
    let sys = system(SwingStep::PrintedEq16);
    let states = hover(&sys, swinging(10f64.to_radians()), 500); // 10 s
    let last = states[states.len() - 150..]
        .iter()
        .map(|x| swing_deg(x))
        .fold(0.0, f64::max);
    assert!(last > 15.0, "amplitude after 10 s is {last} deg");
}

#[test]
fn hanging_load_at_rest_stays_at_rest_while_hovering() {
    let sys = system(SwingStep::SemiImplicit);
    let mut x0 = vec![0.0; STATE_DIM];
    x0[..3].copy_from_slice(&[-2.0, 1.5, 0.7]);
    let states = hover(&sys, x0.clone(), 5000);
    assert_eq!(states.last().unwrap(), &x0);
}

#[test]
fn small_angle_period_is_two_pi_root_l_over_g() {
    let sys = system(SwingStep::SemiImplicit);
    let p = sys.params().clone();
    let expected = std::f64::consts::TAU * (p.cable_length_m / p.gravity_m_s2).sqrt();
    let states = hover(&sys, swinging(0.01), 2000);
    // Upward zero crossings of phi, interpolated linearly between steps.
    let phi: Vec<f64> = states.iter().map(|x| x[SWING.start + 1]).collect();
    let crossings: Vec<f64> = (1..phi.len())
        .filter(|&k| phi[k - 1] < 0.0 && phi[k] >= 0.0)
        .map(|k| (k as f64 - 1.0 + phi[k - 1] / (phi[k - 1] - phi[k])) * p.dt_s)
        .collect();
    assert!(crossings.len() > 10);
    let period = (crossings.last().unwrap() - crossings[0]) / (crossings.len() - 1) as f64;
    assert!(
        (period - expected).abs() / expected < 1e-3,
        "period {period} s, expected {expected} s"
    );
}

#[test]
fn relative_energy_is_zero_at_rest_and_positive_when_swinging() {
    let sys = system(SwingStep::SemiImplicit);
    assert_eq!(sys.relative_swing_energy_j_per_kg(&[0.0; STATE_DIM]), 0.0);
    assert!(sys.relative_swing_energy_j_per_kg(&swinging(0.1)) > 0.0);
}

fn state_strategy() -> impl Strategy<Value = Vec<f64>> {
    (
        prop::collection::vec(-3.0..3.0f64, 6),
        prop::collection::vec(-0.5..0.5f64, 2),
        prop::collection::vec(-2.0..2.0f64, 2),
    )
        .prop_map(|(a, b, c)| [a, b, c].concat())
}

proptest! {
    /// Eq. (1): `D(x, a u1 + (1 - a) u2) = a D(x, u1) + (1 - a) D(x, u2)`.
    #[test]
    fn step_is_affine_in_u(
        x in state_strategy(),
        u1 in prop::collection::vec(-3.0..3.0f64, 3),
        u2 in prop::collection::vec(-3.0..3.0f64, 3),
        a in 0.0..1.0f64,
        printed in any::<bool>(),
    ) {
        let sys = system(if printed { SwingStep::PrintedEq16 } else { SwingStep::SemiImplicit });
        let mix: Vec<f64> = u1.iter().zip(&u2).map(|(p, q)| a * p + (1.0 - a) * q).collect();
        let (mut d1, mut d2, mut dm) = (vec![0.0; STATE_DIM], vec![0.0; STATE_DIM], vec![0.0; STATE_DIM]);
        sys.step(&x, &u1, &mut d1);
        sys.step(&x, &u2, &mut d2);
        sys.step(&x, &mix, &mut dm);
        for k in 0..STATE_DIM {
            let combined = a * d1[k] + (1.0 - a) * d2[k];
            prop_assert!((dm[k] - combined).abs() <= 1e-12 * (1.0 + combined.abs()), "component {}", k);
        }
    }
}
