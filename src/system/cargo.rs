//! The quadrotor with a suspended load of Sec. 4.2, with the corrected load
//! model of SPEC section 3.
//!
//! State `x = [p (3), v (3), eta = (psi, phi) (2), eta_dot (2)]` in SI units
//! and radians; input `u` = the vehicle's acceleration in m/s^2. The load
//! hangs at `r = L [-cos psi sin phi, sin psi, -cos psi cos phi]` from the
//! vehicle. The swing is the exact pendulum on an accelerating pivot
//! (`w = u + (0, 0, g)`):
//!
//! ```text
//! psi_dd = -(sin psi sin phi w_x + cos psi w_y + sin psi cos phi w_z) / L - sin psi cos psi phi_d^2
//! phi_dd = -(-cos phi w_x + sin phi w_z) / (L cos psi) + 2 tan psi psi_d phi_d
//! ```
//!
//! which keeps eq. (16)'s control-affine form. The printed eq. (16) matrix
//! is not physical (its linearisation about the hanging load is a saddle),
//! so only its *step rule* is offered, as [`SwingStep::PrintedEq16`].

use super::ControlAffine;
use crate::policy::{InputBox, PolicyError};
use serde::{Deserialize, Serialize};

/// Indices of the position `p` in the state.
pub const POSITION: std::ops::Range<usize> = 0..3;
/// Indices of the velocity `v` in the state.
pub const VELOCITY: std::ops::Range<usize> = 3..6;
/// Indices of the load angles `eta = (psi, phi)` in the state.
pub const SWING: std::ops::Range<usize> = 6..8;
/// Indices of the load angular rates `eta_dot` in the state.
pub const SWING_RATE: std::ops::Range<usize> = 8..10;
/// The state dimension `d_x`.
pub const STATE_DIM: usize = 10;
/// The input dimension `d_u` (the vehicle's acceleration).
pub const INPUT_DIM: usize = 3;
/// The state columns, in order, as the CLI's CSV names them.
pub const STATE_NAMES: [&str; STATE_DIM] = [
    "x", "y", "z", "vx", "vy", "vz", "psi", "phi", "psi_dot", "phi_dot",
];
/// The input columns, in order.
pub const INPUT_NAMES: [&str; INPUT_DIM] = ["ux", "uy", "uz"];

/// How one 50 Hz step integrates the swing.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Serialize, Deserialize, Default)]
#[serde(rename_all = "kebab-case")]
pub enum SwingStep {
    /// Semi-implicit (symplectic) Euler: `eta_d' = eta_d + dt eta_dd`,
    /// `eta' = eta + dt eta_d'`. Keeps a free swing's amplitude.
    #[default]
    SemiImplicit,
    /// Eq. (16)'s printed explicit rule: `eta' = eta + dt eta_d + dt^2/2 eta_dd`.
    /// It pumps energy into an undamped pendulum (about x2 amplitude in 10 s).
    PrintedEq16,
}

/// The cargo model's constants (SPEC section 3).
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
#[serde(default)]
pub struct CargoParams {
    /// Cable length `L` (0.62 m in the paper's experiments).
    pub cable_length_m: f64,
    /// Gravity `g`.
    pub gravity_m_s2: f64,
    /// The step `dt` (planning at 50 Hz: 0.02 s).
    pub dt_s: f64,
    /// The input box is `[-bound, bound]^3` (3 m/s^2 in the paper).
    pub input_bound_m_s2: f64,
    /// The swing integration rule.
    pub swing_step: SwingStep,
}

impl Default for CargoParams {
    fn default() -> Self {
        Self {
            cable_length_m: 0.62,
            gravity_m_s2: 9.81,
            dt_s: 0.02,
            input_bound_m_s2: 3.0,
            swing_step: SwingStep::SemiImplicit,
        }
    }
}

/// A value must be finite and in `(0, max]`.
pub(crate) fn check_positive(name: &str, value: f64, max: f64) -> Result<(), PolicyError> {
    if !value.is_finite() || value <= 0.0 || value > max {
        return Err(PolicyError(format!(
            "{name} must be in (0, {max}], got {}",
            crate::policy::shown(value)
        )));
    }
    Ok(())
}

impl CargoParams {
    /// Refuses non-finite, non-positive or absurd constants.
    pub fn validate(&self) -> Result<(), PolicyError> {
        check_positive("cable_length_m", self.cable_length_m, 100.0)?;
        check_positive("gravity_m_s2", self.gravity_m_s2, 100.0)?;
        check_positive("dt_s", self.dt_s, 1.0)?;
        check_positive("input_bound_m_s2", self.input_bound_m_s2, 1000.0)?;
        Ok(())
    }
}

/// The cargo generative model `D(x, u)` (eq. 1 in the form of eq. 16).
#[derive(Clone, Debug, PartialEq)]
pub struct CargoSystem {
    params: CargoParams,
    bounds: InputBox,
}

/// The state-dependent terms of one step: the state and the swing
/// acceleration's affine form `eta_dd = eta_dd_free + b u`.
#[derive(Clone, Copy, Debug)]
pub struct CargoPrepared {
    x: [f64; STATE_DIM],
    eta_dd_free: [f64; 2],
    b: [[f64; INPUT_DIM]; 2],
}

impl CargoPrepared {
    /// The swing acceleration `eta_dd` under the vehicle acceleration `a`.
    #[inline]
    pub fn swing_acceleration(&self, a: &[f64]) -> [f64; 2] {
        let mut eta_dd = self.eta_dd_free;
        for (row, out) in self.b.iter().zip(eta_dd.iter_mut()) {
            *out += row[0] * a[0] + row[1] * a[1] + row[2] * a[2];
        }
        eta_dd
    }
}

/// One axis's position and velocity after a step of `dt` under the constant
/// acceleration `u`: `p' = p + dt v + dt^2/2 u`, `v' = v + dt u` (exact).
#[inline(always)]
fn translated(dt: f64, p: f64, v: f64, u: f64) -> (f64, f64) {
    (p + dt * v + 0.5 * dt * dt * u, v + dt * u)
}

/// One load angle and its rate after a step of `dt` under the angular
/// acceleration `eta_dd`, `(eta', eta_d')`: semi-implicit Euler, or eq.
/// (16)'s printed rule ([`SwingStep`]).
#[inline(always)]
fn swung<const SEMI_IMPLICIT: bool>(dt: f64, eta: f64, eta_d: f64, eta_dd: f64) -> (f64, f64) {
    let eta_d_next = eta_d + dt * eta_dd;
    let eta_next = if SEMI_IMPLICIT {
        eta + dt * eta_d_next
    } else {
        eta + dt * eta_d + 0.5 * dt * dt * eta_dd
    };
    (eta_next, eta_d_next)
}

/// Inputs per piece of the (y, z) plane in [`CargoSystem::grid_values`]
/// (their terms live on the stack).
const GRID_PIECE: usize = 256;

impl CargoSystem {
    /// A model from validated constants.
    pub fn new(params: CargoParams) -> Result<Self, PolicyError> {
        params.validate()?;
        let bounds = InputBox::symmetric(INPUT_DIM, params.input_bound_m_s2)?;
        Ok(Self { params, bounds })
    }

    /// The constants.
    pub fn params(&self) -> &CargoParams {
        &self.params
    }

    /// The continuous-time derivative `dx/dt` under the vehicle acceleration
    /// `a` (the exact pendulum on an accelerating pivot); the flight
    /// analogue integrates it with RK4.
    pub fn derivative(&self, x: &[f64], a: &[f64], dx: &mut [f64]) {
        let prepared = self.prepare(x);
        let eta_dd = prepared.swing_acceleration(a);
        dx[POSITION].copy_from_slice(&x[VELOCITY]);
        dx[VELOCITY].copy_from_slice(&a[..INPUT_DIM]);
        dx[SWING].copy_from_slice(&x[SWING_RATE]);
        dx[SWING_RATE].copy_from_slice(&eta_dd);
    }

    /// [`Self::grid_values`] for the model's swing rule.
    #[inline(always)]
    fn grid_values_any(
        &self,
        p: &CargoPrepared,
        w: &[f64; STATE_DIM],
        axes: [&[f64]; 3],
        out: &mut [f64],
    ) {
        match self.params.swing_step {
            SwingStep::SemiImplicit => self.grid_values::<true>(p, w, axes, out),
            SwingStep::PrintedEq16 => self.grid_values::<false>(p, w, axes, out),
        }
    }

    /// [`Self::grid_values_any`] in wasm's 128-bit SIMD: two inputs per
    /// instruction, as x86-64's baseline SSE2 takes them natively. The
    /// operations, and so the values, are the same.
    #[cfg(target_arch = "wasm32")]
    #[target_feature(enable = "simd128")]
    fn grid_values_simd128(
        &self,
        p: &CargoPrepared,
        w: &[f64; STATE_DIM],
        axes: [&[f64]; 3],
        out: &mut [f64],
    ) {
        self.grid_values_any(p, w, axes, out);
    }

    /// [`ControlAffine::diagonal_value_on_grid`] for one swing rule. The
    /// position and velocity of axis `a` depend on `u_a` alone, so they and
    /// their terms of V are computed once per axis value; the swing's per
    /// input. Every operation is [`ControlAffine::step_prepared`]'s and
    /// [`crate::value::BoundValue::value`]'s, in their order.
    #[inline(always)]
    fn grid_values<const SEMI_IMPLICIT: bool>(
        &self,
        p: &CargoPrepared,
        w: &[f64; STATE_DIM],
        [ux, uy, uz]: [&[f64]; 3],
        out: &mut [f64],
    ) {
        let dt = self.params.dt_s;
        let x = &p.x;
        // Axis a's terms `w_p p'^2` and `w_v v'^2` under `u_a`.
        let axis_terms = |a: usize, u: f64| {
            let (p_a, v_a) = (POSITION.start + a, VELOCITY.start + a);
            let (position, velocity) = translated(dt, x[p_a], x[v_a], u);
            (w[p_a] * position * position, w[v_a] * velocity * velocity)
        };
        let (psi, phi) = (SWING.start, SWING.start + 1);
        let (psi_d, phi_d) = (SWING_RATE.start, SWING_RATE.start + 1);
        // The (y, z) inputs in order, z fastest, a piece at a time.
        let n_yz = uy.len() * uz.len();
        let (mut j, mut k) = (0, 0);
        let mut start = 0;
        while start < n_yz {
            let n = (n_yz - start).min(GRID_PIECE);
            // Per (y, z) input of the piece, what does not depend on x: the
            // y and z terms of V and parts of eta_dd, as columns (so that
            // consecutive inputs load side by side).
            let mut yz = [[0.0; GRID_PIECE]; 8];
            for e in 0..n {
                let (u1, u2) = (uy[j], uz[k]);
                let ((t1, t4), (t2, t5)) = (axis_terms(1, u1), axis_terms(2, u2));
                let (b1, b2) = (
                    [p.b[0][1] * u1, p.b[1][1] * u1],
                    [p.b[0][2] * u2, p.b[1][2] * u2],
                );
                let entry = [t1, t4, t2, t5, b1[0], b1[1], b2[0], b2[1]];
                for (column, value) in yz.iter_mut().zip(entry) {
                    column[e] = value;
                }
                k += 1;
                if k == uz.len() {
                    (j, k) = (j + 1, 0);
                }
            }
            let [t1, t4, t2, t5, psi_y, phi_y, psi_z, phi_z] = &yz;
            for (i, &u0) in ux.iter().enumerate() {
                let (t0, t3) = axis_terms(0, u0);
                let (psi_x, phi_x) = (p.b[0][0] * u0, p.b[1][0] * u0);
                let row = i * n_yz + start;
                for (e, o) in out[row..row + n].iter_mut().enumerate() {
                    let eta_dd = [
                        p.eta_dd_free[0] + ((psi_x + psi_y[e]) + psi_z[e]),
                        p.eta_dd_free[1] + ((phi_x + phi_y[e]) + phi_z[e]),
                    ];
                    let (psi_next, psi_d_next) =
                        swung::<SEMI_IMPLICIT>(dt, x[psi], x[psi_d], eta_dd[0]);
                    let (phi_next, phi_d_next) =
                        swung::<SEMI_IMPLICIT>(dt, x[phi], x[phi_d], eta_dd[1]);
                    *o = t0
                        + t1[e]
                        + t2[e]
                        + t3
                        + t4[e]
                        + t5[e]
                        + w[psi] * psi_next * psi_next
                        + w[phi] * phi_next * phi_next
                        + w[psi_d] * psi_d_next * psi_d_next
                        + w[phi_d] * phi_d_next * phi_d_next;
                }
            }
            start += n;
        }
    }

    /// The load's position relative to the vehicle, `r(eta)`, in m.
    pub fn load_offset_m(&self, x: &[f64]) -> [f64; 3] {
        let l = self.params.cable_length_m;
        let (psi, phi) = (x[SWING.start], x[SWING.start + 1]);
        [
            -l * psi.cos() * phi.sin(),
            l * psi.sin(),
            -l * psi.cos() * phi.cos(),
        ]
    }

    /// The energy of the load's motion relative to the vehicle per unit
    /// mass (J/kg): `L^2 (psi_d^2 + cos^2 psi phi_d^2) / 2 + g (r_z + L)`.
    pub fn relative_swing_energy_j_per_kg(&self, x: &[f64]) -> f64 {
        let l = self.params.cable_length_m;
        let (psi, phi) = (x[SWING.start], x[SWING.start + 1]);
        let (psi_d, phi_d) = (x[SWING_RATE.start], x[SWING_RATE.start + 1]);
        let kinetic = 0.5 * l * l * (psi_d * psi_d + psi.cos().powi(2) * phi_d * phi_d);
        let potential = self.params.gravity_m_s2 * l * (1.0 - psi.cos() * phi.cos());
        kinetic + potential
    }
}

impl ControlAffine for CargoSystem {
    type Prepared = CargoPrepared;

    fn state_dim(&self) -> usize {
        STATE_DIM
    }

    fn input_bounds(&self) -> &InputBox {
        &self.bounds
    }

    fn dt_s(&self) -> f64 {
        self.params.dt_s
    }

    #[inline]
    fn prepare(&self, x: &[f64]) -> CargoPrepared {
        let mut state = [0.0; STATE_DIM];
        state.copy_from_slice(&x[..STATE_DIM]);
        let (l, g) = (self.params.cable_length_m, self.params.gravity_m_s2);
        let (s_psi, c_psi) = state[SWING.start].sin_cos();
        let (s_phi, c_phi) = state[SWING.start + 1].sin_cos();
        let (psi_d, phi_d) = (state[SWING_RATE.start], state[SWING_RATE.start + 1]);
        let l_c_psi = l * c_psi;
        // psi_dd and phi_dd with w = u + (0, 0, g), split into u-free and u terms.
        let b = [
            [-s_psi * s_phi / l, -c_psi / l, -s_psi * c_phi / l],
            [c_phi / l_c_psi, 0.0, -s_phi / l_c_psi],
        ];
        let eta_dd_free = [
            -s_psi * c_phi * g / l - s_psi * c_psi * phi_d * phi_d,
            -s_phi * g / l_c_psi + 2.0 * (s_psi / c_psi) * psi_d * phi_d,
        ];
        CargoPrepared {
            x: state,
            eta_dd_free,
            b,
        }
    }

    fn diagonal_value_on_grid(
        &self,
        prepared: &CargoPrepared,
        weights: &[f64],
        axes: &[&[f64]],
        out: &mut [f64],
    ) -> bool {
        let (Ok(w), &[ux, uy, uz]) = (<&[f64; STATE_DIM]>::try_from(weights), axes) else {
            return false;
        };
        if out.len() != ux.len() * uy.len() * uz.len() {
            return false;
        }
        let axes = [ux, uy, uz];
        // (Safe on wasm: an engine without SIMD refuses the whole module.)
        #[cfg(target_arch = "wasm32")]
        self.grid_values_simd128(prepared, w, axes, out);
        #[cfg(not(target_arch = "wasm32"))]
        self.grid_values_any(prepared, w, axes, out);
        true
    }

    #[inline]
    fn step_prepared(&self, prepared: &CargoPrepared, u: &[f64], x_next: &mut [f64]) {
        let dt = self.params.dt_s;
        let x = &prepared.x;
        let u = [u[0], u[1], u[2]];
        // Built on the stack and written once: one bounds check, not ten.
        let mut next = [0.0; STATE_DIM];
        for (k, &u_k) in u.iter().enumerate() {
            let (p, v) = (POSITION.start + k, VELOCITY.start + k);
            (next[p], next[v]) = translated(dt, x[p], x[v], u_k);
        }
        let eta_dd = prepared.swing_acceleration(&u);
        for (k, &eta_dd_k) in eta_dd.iter().enumerate() {
            let (eta, eta_d) = (SWING.start + k, SWING_RATE.start + k);
            (next[eta], next[eta_d]) = match self.params.swing_step {
                SwingStep::SemiImplicit => swung::<true>(dt, x[eta], x[eta_d], eta_dd_k),
                SwingStep::PrintedEq16 => swung::<false>(dt, x[eta], x[eta_d], eta_dd_k),
            };
        }
        x_next[..STATE_DIM].copy_from_slice(&next);
    }
}
