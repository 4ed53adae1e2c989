//! Known quadratics `Q(u) = 1/2 u^T H u + g^T u + c` (Sec. 4.1), their
//! concavity (Prop. 3.1: Q has a maximum when its Hessian is negative
//! definite) and their exact maximum on an input box.

use crate::policy::{InputBox, PolicyError};
use nalgebra::{DMatrix, DVector};
use serde::{Deserialize, Serialize};

/// A quadratic `Q(u) = 1/2 u^T H u + g^T u + c` with a symmetric Hessian.
#[derive(Clone, Debug, PartialEq)]
pub struct Quadratic {
    hessian: DMatrix<f64>,
    gradient: DVector<f64>,
    constant: f64,
}

/// The shape of a quadratic's Hessian.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Serialize, Deserialize)]
#[serde(rename_all = "snake_case")]
pub enum Concavity {
    /// Negative definite: one maximum on any box (Prop. 3.1).
    Strict,
    /// Negative semi-definite but singular (e.g. a zero Hessian row): a
    /// maximum on a box exists but need not be unique; treated as not concave.
    Degenerate,
    /// Some direction curves up: no maximum over the whole space.
    NotConcave,
}

/// Relative tolerance on eigenvalues below which the Hessian counts as singular.
const SINGULAR_TOLERANCE: f64 = 1e-12;

impl Quadratic {
    /// A quadratic from `H` (rows), `g` and `c`. Refuses non-square or
    /// mismatched shapes and non-finite entries; uses `(H + H^T) / 2`, which
    /// defines the same Q.
    pub fn new(hessian: &[Vec<f64>], gradient: &[f64], constant: f64) -> Result<Self, PolicyError> {
        let d = gradient.len();
        if d == 0 {
            return Err(PolicyError(
                "quadratic: the gradient is empty (d_u = 0)".into(),
            ));
        }
        if hessian.len() != d || hessian.iter().any(|row| row.len() != d) {
            return Err(PolicyError(format!(
                "quadratic: the Hessian must be {d} x {d} to match the gradient"
            )));
        }
        let all = hessian
            .iter()
            .flatten()
            .chain(gradient)
            .chain(std::iter::once(&constant));
        if all.clone().any(|x| !x.is_finite()) {
            return Err(PolicyError(
                "quadratic: entries must be finite numbers".into(),
            ));
        }
        let h = DMatrix::from_fn(d, d, |i, j| 0.5 * (hessian[i][j] + hessian[j][i]));
        Ok(Self::from_parts(
            h,
            DVector::from_column_slice(gradient),
            constant,
        ))
    }

    /// A quadratic from nalgebra parts; `hessian` must be symmetric.
    pub fn from_parts(hessian: DMatrix<f64>, gradient: DVector<f64>, constant: f64) -> Self {
        Self {
            hessian,
            gradient,
            constant,
        }
    }

    /// The input dimension d_u.
    pub fn dim(&self) -> usize {
        self.gradient.len()
    }

    /// The Hessian `H`.
    pub fn hessian(&self) -> &DMatrix<f64> {
        &self.hessian
    }

    /// `Q(u)`.
    pub fn value(&self, u: &[f64]) -> f64 {
        let d = self.dim();
        let mut total = self.constant;
        for (i, &ui) in u.iter().enumerate().take(d) {
            let row: f64 = u
                .iter()
                .take(d)
                .enumerate()
                .map(|(j, &uj)| self.hessian[(i, j)] * uj)
                .sum();
            total += ui * (0.5 * row + self.gradient[i]);
        }
        total
    }

    /// The gradient of Q at `u`, `H u + g`.
    pub fn gradient_at(&self, u: &[f64]) -> DVector<f64> {
        &self.hessian * DVector::from_column_slice(u) + &self.gradient
    }

    /// Whether the Hessian is negative definite, singular, or indefinite.
    pub fn concavity(&self) -> Concavity {
        let eigen = self.hessian.clone().symmetric_eigenvalues();
        let largest_abs = eigen.iter().fold(0.0f64, |m, x| m.max(x.abs()));
        let tol = SINGULAR_TOLERANCE * largest_abs.max(f64::MIN_POSITIVE);
        let max = eigen.iter().cloned().fold(f64::NEG_INFINITY, f64::max);
        if max > tol {
            Concavity::NotConcave
        } else if max >= -tol {
            Concavity::Degenerate
        } else {
            Concavity::Strict
        }
    }

    /// The exact maximiser of a strictly concave Q on `bounds`, by a primal
    /// active-set method (finite for a negative definite Hessian); `None`
    /// when Q is not strictly concave or the dimensions differ.
    pub fn box_maximum(&self, bounds: &InputBox) -> Option<Vec<f64>> {
        if bounds.dim() != self.dim() || self.concavity() != Concavity::Strict {
            return None;
        }
        Some(active_set_maximum(self, bounds))
    }
}

/// Which bound, if any, an input component is held at.
#[derive(Clone, Copy, PartialEq)]
enum Held {
    Free,
    Lower,
    Upper,
}

fn active_set_maximum(quadratic: &Quadratic, bounds: &InputBox) -> Vec<f64> {
    let d = quadratic.dim();
    let (lower, upper) = (bounds.lower(), bounds.upper());
    let h = &quadratic.hessian;
    let mut u = vec![0.0; d];
    let mut held = vec![Held::Free; d];
    // Each pass either adds a bound or releases one with a strict gain; the
    // cap guards against cycling by round-off.
    for _ in 0..(10 * d + 50) {
        let free: Vec<usize> = (0..d).filter(|&i| held[i] == Held::Free).collect();
        // Stationary point over the free components: H_FF z = -(g_F + H_FW u_W).
        let mut target = u.clone();
        if !free.is_empty() {
            let h_ff = DMatrix::from_fn(free.len(), free.len(), |a, b| h[(free[a], free[b])]);
            let rhs = DVector::from_fn(free.len(), |a, _| {
                let i = free[a];
                let fixed: f64 = (0..d)
                    .filter(|&j| held[j] != Held::Free)
                    .map(|j| h[(i, j)] * u[j])
                    .sum();
                -(quadratic.gradient[i] + fixed)
            });
            let z = match (-h_ff).cholesky() {
                Some(chol) => -chol.solve(&rhs),
                None => return u,
            };
            for (a, &i) in free.iter().enumerate() {
                target[i] = z[a];
            }
        }
        // Step towards the target until the first bound blocks.
        let mut step = 1.0;
        let mut blocking = None;
        for &i in &free {
            let delta = target[i] - u[i];
            let room = if delta > 0.0 {
                upper[i] - u[i]
            } else {
                lower[i] - u[i]
            };
            if delta != 0.0 && room / delta < step {
                step = (room / delta).max(0.0);
                blocking = Some((
                    i,
                    if delta > 0.0 {
                        Held::Upper
                    } else {
                        Held::Lower
                    },
                ));
            }
        }
        for &i in &free {
            u[i] += step * (target[i] - u[i]);
        }
        if let Some((i, side)) = blocking {
            u[i] = if side == Held::Upper {
                upper[i]
            } else {
                lower[i]
            };
            held[i] = side;
            continue;
        }
        // At the stationary point of this face: release the bound whose
        // multiplier has the wrong sign the most (the gradient points inside).
        let grad = quadratic.gradient_at(&u);
        let scale = grad.iter().fold(1.0f64, |m, x| m.max(x.abs()));
        let worst = (0..d)
            .filter_map(|i| match held[i] {
                Held::Lower if grad[i] > 0.0 => Some((i, grad[i])),
                Held::Upper if grad[i] < 0.0 => Some((i, -grad[i])),
                _ => None,
            })
            .filter(|&(_, v)| v > 1e-12 * scale)
            .max_by(|a, b| a.1.total_cmp(&b.1));
        match worst {
            Some((i, _)) => held[i] = Held::Free,
            None => break,
        }
    }
    u
}

/// Sec. 4.1's family `Q(u1, u2) = a u1^2 + b u1 u2 + c u2^2 + d u1 + e u2 + f`.
#[derive(Clone, Copy, Debug, PartialEq, Serialize, Deserialize)]
pub struct Quadratic2 {
    /// Coefficient of `u1^2`.
    pub a: f64,
    /// Coefficient of `u1 u2`.
    pub b: f64,
    /// Coefficient of `u2^2`.
    pub c: f64,
    /// Coefficient of `u1`.
    pub d: f64,
    /// Coefficient of `u2`.
    pub e: f64,
    /// The constant.
    pub f: f64,
}

impl Quadratic2 {
    /// Sec. 4.1: `b = (a - c) tan 2 alpha`, which rotates the level-set
    /// ellipse's axes by `alpha` (radians).
    pub fn rotated(a: f64, c: f64, alpha_rad: f64, d: f64, e: f64, f: f64) -> Self {
        Self {
            a,
            b: (a - c) * (2.0 * alpha_rad).tan(),
            c,
            d,
            e,
            f,
        }
    }

    /// A quadratic by its level-set shape: the largest curvature magnitude
    /// `curvature` (> 0), the eccentricity `sqrt(1 - |l_min| / |l_max|)` in
    /// [0, 1), and the angle of the ellipse's major axis (rad).
    pub fn from_ellipse(
        curvature: f64,
        eccentricity: f64,
        major_axis_rad: f64,
        d: f64,
        e: f64,
        f: f64,
    ) -> Self {
        let l_max = -curvature;
        let l_min = -curvature * (1.0 - eccentricity * eccentricity);
        let (s, co) = major_axis_rad.sin_cos();
        // M = l_min v v^T + l_max w w^T with v = (cos, sin), w = (-sin, cos).
        let a = l_min * co * co + l_max * s * s;
        let m01 = (l_min - l_max) * s * co;
        let c = l_min * s * s + l_max * co * co;
        Self {
            a,
            b: 2.0 * m01,
            c,
            d,
            e,
            f,
        }
    }

    /// Q at `(u1, u2)`.
    pub fn value(&self, u: &[f64]) -> f64 {
        let (x, y) = (u[0], u[1]);
        self.a * x * x + self.b * x * y + self.c * y * y + self.d * x + self.e * y + self.f
    }

    /// Whether the level sets are ellipses around a maximum (an elliptic
    /// paraboloid opening down): `a < 0` and `4 a c - b^2 > 0`.
    pub fn is_elliptic(&self) -> bool {
        self.b.is_finite() && self.a < 0.0 && 4.0 * self.a * self.c - self.b * self.b > 0.0
    }

    /// Eccentricity of the level-set ellipses, `sqrt(1 - |l_min| / |l_max|)`
    /// from the eigenvalues of `[[a, b/2], [b/2, c]]`.
    pub fn eccentricity(&self) -> f64 {
        let mean = 0.5 * (self.a + self.c);
        let radius = (0.25 * (self.a - self.c).powi(2) + 0.25 * self.b * self.b).sqrt();
        let (l1, l2) = ((mean - radius).abs(), (mean + radius).abs());
        let (small, large) = (l1.min(l2), l1.max(l2));
        if large == 0.0 {
            return 0.0;
        }
        (1.0 - small / large).max(0.0).sqrt()
    }

    /// This quadratic in the general form `1/2 u^T H u + g^T u + c`.
    pub fn to_quadratic(&self) -> Quadratic {
        let h = DMatrix::from_row_slice(2, 2, &[2.0 * self.a, self.b, self.b, 2.0 * self.c]);
        Quadratic::from_parts(h, DVector::from_column_slice(&[self.d, self.e]), self.f)
    }

    /// The exact maximiser on a box for an elliptic Q: the unconstrained
    /// vertex if inside, else the best of the edge maxima (each a clamped 1-D
    /// vertex) and the corners. `None` when not elliptic.
    pub fn box_maximum(&self, bounds: &InputBox) -> Option<[f64; 2]> {
        if !self.is_elliptic() || bounds.dim() != 2 {
            return None;
        }
        let (lo, hi) = (bounds.lower(), bounds.upper());
        let det = 4.0 * self.a * self.c - self.b * self.b;
        let vertex = [
            (self.b * self.e - 2.0 * self.c * self.d) / det,
            (self.b * self.d - 2.0 * self.a * self.e) / det,
        ];
        if (lo[0]..=hi[0]).contains(&vertex[0]) && (lo[1]..=hi[1]).contains(&vertex[1]) {
            return Some(vertex);
        }
        // On an edge u1 = s: maximise c u2^2 + (b s + e) u2 (c < 0 here).
        let mut best = ([0.0, 0.0], f64::NEG_INFINITY);
        let mut consider = |u: [f64; 2]| {
            let v = self.value(&u);
            if v > best.1 {
                best = (u, v);
            }
        };
        for &s in &[lo[0], hi[0]] {
            let u2 = (-(self.b * s + self.e) / (2.0 * self.c)).clamp(lo[1], hi[1]);
            consider([s, u2]);
        }
        for &s in &[lo[1], hi[1]] {
            let u1 = (-(self.b * s + self.d) / (2.0 * self.a)).clamp(lo[0], hi[0]);
            consider([u1, s]);
        }
        Some(best.0)
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn interior_maximum_is_the_vertex() {
        let q = Quadratic::new(&[vec![-2.0, 0.0], vec![0.0, -4.0]], &[1.0, 2.0], 0.0).unwrap();
        let b = InputBox::symmetric(2, 3.0).unwrap();
        let u = q.box_maximum(&b).unwrap();
        assert!((u[0] - 0.5).abs() < 1e-12 && (u[1] - 0.5).abs() < 1e-12);
    }

    #[test]
    fn indefinite_has_no_maximum() {
        let q = Quadratic::new(&[vec![-2.0, 0.0], vec![0.0, 1.0]], &[1.0, 2.0], 0.0).unwrap();
        assert_eq!(q.concavity(), Concavity::NotConcave);
        assert!(q
            .box_maximum(&InputBox::symmetric(2, 1.0).unwrap())
            .is_none());
    }

    #[test]
    fn zero_row_is_degenerate() {
        let q = Quadratic::new(&[vec![-2.0, 0.0], vec![0.0, 0.0]], &[1.0, 2.0], 0.0).unwrap();
        assert_eq!(q.concavity(), Concavity::Degenerate);
    }

    #[test]
    fn bad_shapes_and_values_are_refused() {
        assert!(Quadratic::new(&[vec![-1.0]], &[1.0, 2.0], 0.0).is_err());
        assert!(Quadratic::new(&[], &[], 0.0).is_err());
        assert!(Quadratic::new(&[vec![f64::NAN]], &[1.0], 0.0).is_err());
        assert!(Quadratic::new(&[vec![-1.0]], &[1.0], f64::INFINITY).is_err());
    }

    #[test]
    fn ellipse_parametrisation_round_trips_eccentricity() {
        for &(ecc, angle) in &[(0.0, 0.0), (0.5, 0.3), (0.95, -1.2)] {
            let q = Quadratic2::from_ellipse(5.0, ecc, angle, 1.0, 2.0, 0.0);
            assert!(q.is_elliptic());
            assert!(
                (q.eccentricity() - ecc).abs() < 1e-9,
                "{ecc} vs {}",
                q.eccentricity()
            );
        }
    }

    #[test]
    fn two_d_family_agrees_with_general_form() {
        let q2 = Quadratic2::rotated(-5.0, -1.0, 0.3, 10.0, 5.0, 0.0);
        let b = InputBox::symmetric(2, 3.0).unwrap();
        let exact2 = q2.box_maximum(&b).unwrap();
        let general = q2.to_quadratic();
        let exact = general.box_maximum(&b).unwrap();
        assert!((exact2[0] - exact[0]).abs() < 1e-9 && (exact2[1] - exact[1]).abs() < 1e-9);
        for u in [[0.3, -1.2], [2.0, 1.0]] {
            assert!((q2.value(&u) - general.value(&u)).abs() < 1e-9);
        }
    }
}
