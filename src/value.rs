//! The quadratic basis of eq. (6) and the state-value function of eq. (7).
//!
//! A feature is `F_i(x) = ||A_i x||^2`, where `A_i` is a small block of the
//! constraint matrix `A` (eq. 6 with `a_i` generalised to a block of rows, so
//! `|p|^2` or `|p_Q - p_G|^2` are one feature each). Then
//! `V(x) = theta^T F(x) = x^T Lambda x` with `Lambda = sum_i theta_i A_i^T A_i`
//! (eq. 7), and V is a Lyapunov candidate when every `theta_i < 0`.

use nalgebra::DMatrix;
use serde::{Deserialize, Serialize};

/// One row of `A_i`: the sparse linear form `sum_k c_k x[index_k]`.
pub type Row = Vec<(usize, f64)>;

/// One quadratic feature `F_i(x) = ||A_i x||^2` (eq. 6).
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
pub struct Feature {
    /// A name for a person (`"|p|^2"`).
    pub name: String,
    /// The rows of `A_i`.
    pub rows: Vec<Row>,
}

impl Feature {
    /// `||x[range]||^2`: the squared norm of a block of the state.
    pub fn block(name: &str, range: std::ops::Range<usize>) -> Self {
        Self {
            name: name.to_string(),
            rows: range.map(|k| vec![(k, 1.0)]).collect(),
        }
    }

    /// `F_i(x)`.
    #[inline]
    pub fn eval(&self, x: &[f64]) -> f64 {
        self.rows
            .iter()
            .map(|row| {
                let a: f64 = row.iter().map(|&(k, c)| c * x[k]).sum();
                a * a
            })
            .sum()
    }
}

/// The basis vector `F = [F_1 ... F_{d_g}]` (eq. 6).
///
/// Serialised as its features; the fast paths of the inner loop are
/// rebuilt on reading.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
#[serde(try_from = "BasisSpec", into = "BasisSpec")]
pub struct QuadraticBasis {
    features: Vec<Feature>,
    state_dim: usize,
    /// For each feature that is a plain block `||x[a..b]||^2`, its range
    /// (a fast path of [`Self::eval_into`]); `None` for a general `A_i`.
    blocks: Vec<Option<(usize, usize)>>,
    /// The block features unrolled, `(k, i)` per state component `x_k` of
    /// feature `i`: their part of `V` is `sum theta_i x_k^2` (a diagonal of
    /// `Lambda`, eq. 7), the inner loop of every decision.
    diagonal: Vec<(usize, usize)>,
    /// The features that are not blocks.
    general: Vec<usize>,
    /// Whether `diagonal` is `x_0, x_1, ...` in order, once each, and short
    /// enough for [`BoundValue`]'s weights.
    dense: bool,
}

/// The stored form of a [`QuadraticBasis`].
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
struct BasisSpec {
    features: Vec<Feature>,
    state_dim: usize,
}

impl From<QuadraticBasis> for BasisSpec {
    fn from(basis: QuadraticBasis) -> Self {
        Self {
            features: basis.features,
            state_dim: basis.state_dim,
        }
    }
}

impl TryFrom<BasisSpec> for QuadraticBasis {
    type Error = String;

    fn try_from(spec: BasisSpec) -> Result<Self, String> {
        Self::try_new(spec.features, spec.state_dim)
    }
}

/// The range `a..b` when `rows` are the unit rows `e_a, ..., e_{b-1}`.
fn as_block(rows: &[Row]) -> Option<(usize, usize)> {
    let start = rows.first()?.first()?.0;
    let unit = rows
        .iter()
        .enumerate()
        .all(|(k, r)| r.len() == 1 && r[0] == (start + k, 1.0));
    unit.then_some((start, start + rows.len()))
}

impl QuadraticBasis {
    /// A basis over states of dimension `state_dim`. Panics on an index
    /// outside the state: a basis is built by code, not read from input
    /// (input goes through [`Self::try_new`]).
    pub fn new(features: Vec<Feature>, state_dim: usize) -> Self {
        Self::try_new(features, state_dim).unwrap_or_else(|e| panic!("{e}"))
    }

    /// A basis, or why not: no features, or an index outside the state.
    pub fn try_new(features: Vec<Feature>, state_dim: usize) -> Result<Self, String> {
        if features.is_empty() {
            return Err("a basis needs at least one feature".into());
        }
        if let Some(f) = features
            .iter()
            .find(|f| f.rows.iter().flatten().any(|&(k, _)| k >= state_dim))
        {
            return Err(format!("feature {} indexes outside the state", f.name));
        }
        let blocks: Vec<_> = features.iter().map(|f| as_block(&f.rows)).collect();
        let diagonal: Vec<(usize, usize)> = blocks
            .iter()
            .enumerate()
            .filter_map(|(i, b)| b.map(|(a, b)| (a..b).map(move |k| (k, i))))
            .flatten()
            .collect();
        let general = (0..features.len())
            .filter(|&i| blocks[i].is_none())
            .collect();
        let dense =
            diagonal.len() <= BOUND_DIM && diagonal.iter().enumerate().all(|(j, &(k, _))| j == k);
        Ok(Self {
            features,
            state_dim,
            blocks,
            diagonal,
            general,
            dense,
        })
    }

    /// `F_i(x)`, through the block fast path where it applies.
    #[inline]
    fn feature(&self, i: usize, x: &[f64]) -> f64 {
        match self.blocks[i] {
            Some((a, b)) => x[a..b].iter().map(|v| v * v).sum(),
            None => self.features[i].eval(x),
        }
    }

    /// `d_g`, the number of features (and of theta components).
    pub fn dim(&self) -> usize {
        self.features.len()
    }

    /// The features.
    pub fn features(&self) -> &[Feature] {
        &self.features
    }

    /// The feature names, in theta's order.
    pub fn names(&self) -> Vec<&str> {
        self.features.iter().map(|f| f.name.as_str()).collect()
    }

    /// Writes `F(x)` into `out` (length `d_g`).
    #[inline]
    pub fn eval_into(&self, x: &[f64], out: &mut [f64]) {
        for (i, o) in out.iter_mut().enumerate().take(self.dim()) {
            *o = self.feature(i, x);
        }
    }

    /// `F(x)`.
    pub fn eval(&self, x: &[f64]) -> Vec<f64> {
        let mut out = vec![0.0; self.dim()];
        self.eval_into(x, &mut out);
        out
    }

    /// Eq. (7): `V(x) = theta^T F(x)`: the block features as the diagonal
    /// `sum theta_i x_k^2`, then the general ones.
    #[inline]
    pub fn value(&self, theta: &[f64], x: &[f64]) -> f64 {
        let diagonal: f64 = self
            .diagonal
            .iter()
            .map(|&(k, i)| theta[i] * x[k] * x[k])
            .sum();
        diagonal + self.general_value(theta, x)
    }

    /// The part of eq. (7) from the features that are not blocks.
    #[inline]
    fn general_value(&self, theta: &[f64], x: &[f64]) -> f64 {
        self.general
            .iter()
            .map(|&i| theta[i] * self.features[i].eval(x))
            .sum()
    }

    /// `V = theta^T F` with `theta` fixed, for the many samples of one
    /// decision (eq. 7).
    pub fn bind<'a>(&'a self, theta: &'a [f64]) -> BoundValue<'a> {
        let mut weights = [0.0; BOUND_DIM];
        let dense_len = if self.dense { self.diagonal.len() } else { 0 };
        for (w, &(_, i)) in weights.iter_mut().zip(&self.diagonal[..dense_len]) {
            *w = theta[i];
        }
        BoundValue {
            basis: self,
            theta,
            weights,
            dense_len,
        }
    }

    /// Eq. (7): `Lambda = A^T Theta A = sum_i theta_i A_i^T A_i`, so that
    /// `V(x) = x^T Lambda x`.
    pub fn lambda(&self, theta: &[f64]) -> DMatrix<f64> {
        let n = self.state_dim;
        let mut lambda = DMatrix::zeros(n, n);
        for (f, &t) in self.features.iter().zip(theta) {
            for row in &f.rows {
                for &(i, ci) in row {
                    for &(j, cj) in row {
                        lambda[(i, j)] += t * ci * cj;
                    }
                }
            }
        }
        lambda
    }
}

/// State dimensions up to this bind theta into a stack array.
const BOUND_DIM: usize = 16;

/// Eq. (7) with theta fixed: where the block features cover `x_0, x_1, ...`
/// in order, once each (the cargo basis), `theta_i` is laid out per state
/// component so that `V(x) = sum_k w_k x_k^2` runs over two contiguous
/// arrays. The terms and their order are those of
/// [`QuadraticBasis::value`], so the two agree bit for bit.
pub struct BoundValue<'a> {
    basis: &'a QuadraticBasis,
    theta: &'a [f64],
    weights: [f64; BOUND_DIM],
    /// How many leading components `weights` covers; 0 when the basis is
    /// not of that form (then [`QuadraticBasis::value`] is used).
    dense_len: usize,
}

impl BoundValue<'_> {
    /// The weights `w` when `V(x) = sum_k w_k x_k^2` over the leading
    /// components alone (block features only, in order): a diagonal
    /// `Lambda` (eq. 7). [`Self::value`] sums those terms in order, from
    /// `k = 0`.
    pub fn diagonal_weights(&self) -> Option<&[f64]> {
        (self.dense_len > 0 && self.basis.general.is_empty())
            .then(|| &self.weights[..self.dense_len])
    }

    /// `V(x)`.
    #[inline]
    pub fn value(&self, x: &[f64]) -> f64 {
        if self.dense_len > 0 && self.basis.general.is_empty() {
            self.dense_value(x)
        } else {
            self.mixed_value(x)
        }
    }

    /// The terms `w_k x_k^2` of the leading components.
    #[inline(always)]
    fn dense_value(&self, x: &[f64]) -> f64 {
        let n = self.dense_len;
        self.weights[..n]
            .iter()
            .zip(&x[..n])
            .map(|(w, v)| w * v * v)
            .sum()
    }

    /// [`Self::value`] with general features or without the dense layout.
    /// Out of line, so that the dense path is small enough to be inlined
    /// into a decision's sample loop: in wasm, where a call costs more,
    /// the whole function was not.
    #[inline(never)]
    fn mixed_value(&self, x: &[f64]) -> f64 {
        if self.dense_len == 0 {
            return self.basis.value(self.theta, x);
        }
        self.dense_value(x) + self.basis.general_value(self.theta, x)
    }
}

/// Theorem 3.2 and Sec. 3.4: a learned theta gives a viable controller only
/// when every component is negative (Theta negative definite).
pub fn is_viable(theta: &[f64]) -> bool {
    !theta.is_empty() && theta.iter().all(|&t| t < 0.0)
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn lambda_reproduces_v_as_a_quadratic_form() {
        // F = [|x0..2|^2, (x2 - x3)^2]: a block and a general row.
        let basis = QuadraticBasis::new(
            vec![
                Feature::block("|x01|^2", 0..2),
                Feature {
                    name: "(x2-x3)^2".into(),
                    rows: vec![vec![(2, 1.0), (3, -1.0)]],
                },
            ],
            4,
        );
        let theta = [-2.0, -0.5];
        let x = [0.3, -1.2, 0.7, 2.0];
        let lambda = basis.lambda(&theta);
        let xv = nalgebra::DVector::from_column_slice(&x);
        let quadratic = (xv.transpose() * &lambda * &xv)[(0, 0)];
        let v = basis.value(&theta, &x);
        assert!((quadratic - v).abs() < 1e-12, "{quadratic} vs {v}");
        assert!((v - (-2.0 * (0.09 + 1.44) - 0.5 * 1.69)).abs() < 1e-12);
        assert_eq!(basis.eval(&x).len(), 2);
    }

    #[test]
    fn a_bound_value_agrees_bit_for_bit_with_value() {
        use rand::{RngExt, SeedableRng};
        let general = Feature {
            name: "(x1-x2)^2".into(),
            rows: vec![vec![(1, 1.0), (2, -1.0)]],
        };
        let bases = [
            // Dense: blocks over x0.., in order (the cargo form), plus a general row.
            vec![
                Feature::block("a", 0..2),
                Feature::block("b", 2..5),
                general.clone(),
            ],
            // Not dense: blocks out of order, and a component left out.
            vec![
                Feature::block("b", 3..5),
                Feature::block("a", 0..2),
                general,
            ],
        ];
        let mut rng = rand::rngs::StdRng::seed_from_u64(7);
        for (features, dense) in bases.into_iter().zip([true, false]) {
            let basis = QuadraticBasis::new(features, 6);
            assert_eq!(basis.dense, dense);
            for _ in 0..200 {
                let theta: Vec<f64> = (0..basis.dim())
                    .map(|_| rng.random_range(-9.0..1.0))
                    .collect();
                let x: Vec<f64> = (0..6).map(|_| rng.random_range(-5.0..5.0)).collect();
                let bound = basis.bind(&theta);
                assert_eq!(bound.value(&x).to_bits(), basis.value(&theta, &x).to_bits());
            }
        }
    }

    #[test]
    fn a_read_basis_rebuilds_its_fast_paths_and_refuses_bad_indices() {
        let basis = QuadraticBasis::new(
            vec![
                Feature::block("|x01|^2", 0..2),
                Feature {
                    name: "(x1-x2)^2".into(),
                    rows: vec![vec![(1, 1.0), (2, -1.0)]],
                },
            ],
            3,
        );
        let json = serde_json::to_string(&basis).unwrap();
        let read: QuadraticBasis = serde_json::from_str(&json).unwrap();
        assert_eq!(read, basis);
        let (theta, x) = ([-1.5, -0.25], [0.5, -2.0, 1.0]);
        let expected = -1.5 * (0.25 + 4.0) - 0.25 * 9.0;
        assert_eq!(read.value(&theta, &x), basis.value(&theta, &x));
        assert!((read.value(&theta, &x) - expected).abs() < 1e-12);
        let bad = json.replace("\"state_dim\":3", "\"state_dim\":2");
        let err = serde_json::from_str::<QuadraticBasis>(&bad).unwrap_err();
        assert!(err.to_string().contains("outside the state"), "{err}");
    }

    #[test]
    fn viability_needs_every_component_negative() {
        assert!(is_viable(&[-1.0, -1e-9]));
        assert!(!is_viable(&[-1.0, 0.0]));
        assert!(!is_viable(&[-1.0, f64::NAN]));
        assert!(!is_viable(&[]));
    }
}
