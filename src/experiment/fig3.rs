//! Fig. 3 (and the data behind Table 2): the gain ratio of the three axial
//! policies on Sec. 4.1's two-input quadratics, over a grid of shapes.
//!
//! Two parametrisations of the grid:
//! - the paper's: the coefficient `c` and the rotation `alpha`, with
//!   `b = (a - c) tan 2 alpha` and `a, d, e, f` fixed;
//! - the shape itself: the eccentricity of the level-set ellipse and the
//!   angle of its major axis, with the largest curvature fixed.

use crate::policy::{DecisionPlan, InputBox, Policy, PolicyError, PolicyKind};
use crate::quadratic::Quadratic2;
use rand::rngs::StdRng;
use rand::SeedableRng;
use serde::{Deserialize, Serialize};

/// The three policies of Fig. 3, in the paper's panel order (b, c, d).
pub const FIG3_POLICIES: [PolicyKind; 3] = [
    PolicyKind::Manhattan,
    PolicyKind::AxialSum,
    PolicyKind::ConvexSum,
];

/// Which two numbers span the grid.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Serialize, Deserialize)]
#[serde(rename_all = "snake_case")]
pub enum Fig3Axes {
    /// The paper's Fig. 3: x = the coefficient `c`, y = `alpha` (rad).
    CoefficientRotation,
    /// x = the level-set eccentricity in [0, 1), y = the major axis angle (rad).
    EccentricityRotation,
}

/// One grid axis: `steps` values from `min` to `max` inclusive.
#[derive(Clone, Copy, Debug, PartialEq, Serialize, Deserialize)]
pub struct GridAxis {
    /// First value.
    pub min: f64,
    /// Last value.
    pub max: f64,
    /// Number of values (>= 2).
    pub steps: usize,
}

impl GridAxis {
    /// The `k`-th value.
    pub fn value(&self, k: usize) -> f64 {
        self.min + (self.max - self.min) * k as f64 / (self.steps - 1) as f64
    }

    fn validate(&self, name: &str) -> Result<(), PolicyError> {
        if !self.min.is_finite() || !self.max.is_finite() || self.min >= self.max {
            return Err(PolicyError(format!("{name}: need finite min < max")));
        }
        if !(2..=2001).contains(&self.steps) {
            return Err(PolicyError(format!("{name}: steps must be in 2..=2001")));
        }
        Ok(())
    }
}

/// The parameters of Fig. 3 (SPEC section 4's PROPOSED values by default).
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
#[serde(default)]
pub struct Fig3Params {
    /// How the grid is parametrised.
    pub axes: Fig3Axes,
    /// Coefficient of `u1^2`; for the eccentricity grid, the largest
    /// curvature is `|a|`.
    pub a: f64,
    /// Coefficient of `u1`.
    pub d: f64,
    /// Coefficient of `u2`.
    pub e: f64,
    /// The constant.
    pub f: f64,
    /// The x axis (`c`, or eccentricity).
    pub x: GridAxis,
    /// The y axis (`alpha` or the major axis angle, rad).
    pub y: GridAxis,
    /// The input box `[lower_i, upper_i]`.
    pub lower: [f64; 2],
    /// Upper bounds of the input box.
    pub upper: [f64; 2],
}

impl Default for Fig3Params {
    fn default() -> Self {
        Self {
            axes: Fig3Axes::CoefficientRotation,
            a: -5.0,
            d: 10.0,
            e: 5.0,
            f: 0.0,
            x: GridAxis {
                min: -8.0,
                max: 8.0,
                steps: 201,
            },
            y: GridAxis {
                min: -std::f64::consts::FRAC_PI_2,
                max: std::f64::consts::FRAC_PI_2,
                steps: 181,
            },
            lower: [-3.0, -3.0],
            upper: [3.0, 3.0],
        }
    }
}

impl Fig3Params {
    /// The eccentricity-rotation grid with the same fixed coefficients.
    pub fn eccentricity_rotation() -> Self {
        Self {
            axes: Fig3Axes::EccentricityRotation,
            x: GridAxis {
                min: 0.0,
                max: 0.99,
                steps: 100,
            },
            ..Self::default()
        }
    }

    /// Checks every field.
    pub fn validate(&self) -> Result<InputBox, PolicyError> {
        for (name, v) in [("a", self.a), ("d", self.d), ("e", self.e), ("f", self.f)] {
            if !v.is_finite() || v.abs() > 1e6 {
                return Err(PolicyError(format!(
                    "{name} must be finite with |{name}| <= 1e6"
                )));
            }
        }
        if self.axes == Fig3Axes::EccentricityRotation {
            if self.a == 0.0 {
                return Err(PolicyError(
                    "a must not be 0 (it sets the curvature)".into(),
                ));
            }
            if self.x.min < 0.0 || self.x.max >= 1.0 {
                return Err(PolicyError("eccentricity must lie in [0, 1)".into()));
            }
        }
        self.x.validate("x axis")?;
        self.y.validate("y axis")?;
        InputBox::new(self.lower.to_vec(), self.upper.to_vec())
    }

    /// The quadratic at grid point `(x, y)`.
    pub fn quadratic(&self, x: f64, y: f64) -> Quadratic2 {
        match self.axes {
            Fig3Axes::CoefficientRotation => {
                Quadratic2::rotated(self.a, x, y, self.d, self.e, self.f)
            }
            Fig3Axes::EccentricityRotation => {
                Quadratic2::from_ellipse(self.a.abs(), x, y, self.d, self.e, self.f)
            }
        }
    }
}

/// One policy's result on one quadratic.
#[derive(Clone, Copy, Debug, PartialEq, Serialize, Deserialize)]
pub struct PolicyOutcome {
    /// The input chosen.
    pub u: [f64; 2],
    /// Gain `dQ = Q(h) - Q(0)` (Table 2).
    pub dq: f64,
    /// Distance from the optimum, `|h - u*|` (Table 2).
    pub du: f64,
    /// `(Q(h) - Q(0)) / (Q(u*) - Q(0))`; `None` where `u* = 0`.
    pub gain_ratio: Option<f64>,
}

/// Everything known about one elliptic quadratic of the grid.
#[derive(Clone, Copy, Debug, PartialEq, Serialize, Deserialize)]
pub struct Fig3Cell {
    /// The quadratic.
    pub quadratic: Quadratic2,
    /// Eccentricity of its level sets.
    pub eccentricity: f64,
    /// The exact box-constrained maximiser.
    pub optimum: [f64; 2],
    /// Manhattan, Axial Sum, Convex Sum (in [`FIG3_POLICIES`] order).
    pub outcomes: [PolicyOutcome; 3],
}

/// Evaluates the three policies on `q`; `None` when `q` is not elliptic.
pub fn evaluate(q: &Quadratic2, bounds: &InputBox) -> Option<Fig3Cell> {
    let policies = FIG3_POLICIES.map(Policy::new);
    let plans = policies.each_ref().map(|p| p.plan(bounds));
    evaluate_with(q, &plans, &mut StdRng::seed_from_u64(0))
}

/// [`evaluate`] with the policies already fixed to the box (the grid's
/// cells share them) and a caller's generator, which the deterministic
/// axial policies never draw from (it spares a seeding per cell).
fn evaluate_with(q: &Quadratic2, plans: &[DecisionPlan; 3], rng: &mut StdRng) -> Option<Fig3Cell> {
    let optimum = q.box_maximum(plans[0].bounds())?;
    let q0 = q.value(&[0.0, 0.0]);
    let best_gain = q.value(&optimum) - q0;
    let mut outcomes = [PolicyOutcome {
        u: [0.0; 2],
        dq: 0.0,
        du: 0.0,
        gain_ratio: None,
    }; 3];
    for (outcome, plan) in outcomes.iter_mut().zip(plans) {
        let mut u = [0.0; 2];
        let dq = plan.decide_into(&mut |u| q.value(u), rng, &mut u).q - q0;
        let du = ((u[0] - optimum[0]).powi(2) + (u[1] - optimum[1]).powi(2)).sqrt();
        let gain_ratio = (best_gain > 1e-12 * q0.abs().max(1.0)).then(|| dq / best_gain);
        *outcome = PolicyOutcome {
            u,
            dq,
            du,
            gain_ratio,
        };
    }
    Some(Fig3Cell {
        quadratic: *q,
        eccentricity: q.eccentricity(),
        optimum,
        outcomes,
    })
}

/// The whole grid: `cells[iy * x.steps + ix]`, `None` where not elliptic.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
pub struct Fig3 {
    /// The parameters it was computed with.
    pub params: Fig3Params,
    /// Row-major over (y, x).
    pub cells: Vec<Option<Fig3Cell>>,
}

impl Fig3 {
    /// The cell at grid indices `(ix, iy)`.
    pub fn cell(&self, ix: usize, iy: usize) -> Option<&Fig3Cell> {
        self.cells.get(iy * self.params.x.steps + ix)?.as_ref()
    }

    /// The grid as a table (`cafvi fig3`'s fig3.csv, the Policies panel's
    /// export): one row per grid point, y outer; the y value (rad), the x
    /// value, the eccentricity and the gain ratios of [`FIG3_POLICIES`]
    /// (eq. 13-15), empty where a cell is not elliptic or u* = 0.
    pub fn table(&self) -> crate::table::Table {
        use crate::table::number;
        let p = &self.params;
        let (x_name, y_name) = match p.axes {
            Fig3Axes::CoefficientRotation => ("c", "alpha_rad"),
            Fig3Axes::EccentricityRotation => ("eccentricity", "angle_rad"),
        };
        let mut table = crate::table::Table::new(&[
            y_name,
            x_name,
            "eccentricity",
            "manhattan",
            "axial_sum",
            "convex_sum",
        ]);
        let opt = |v: Option<f64>| v.map_or(serde_json::Value::Null, number);
        for iy in 0..p.y.steps {
            for ix in 0..p.x.steps {
                let cell = self.cell(ix, iy);
                let mut row = vec![number(p.y.value(iy)), number(p.x.value(ix))];
                row.push(opt(cell.map(|c| c.eccentricity)));
                for k in 0..FIG3_POLICIES.len() {
                    row.push(opt(cell.and_then(|c| c.outcomes[k].gain_ratio)));
                }
                table.push(row);
            }
        }
        table
    }
}

/// Computes one row (fixed `iy`) of the grid, left to right.
pub fn row(params: &Fig3Params, bounds: &InputBox, iy: usize) -> Vec<Option<Fig3Cell>> {
    let y = params.y.value(iy);
    let policies = FIG3_POLICIES.map(Policy::new);
    let plans = policies.each_ref().map(|p| p.plan(bounds));
    let mut rng = StdRng::seed_from_u64(0);
    (0..params.x.steps)
        .map(|ix| evaluate_with(&params.quadratic(params.x.value(ix), y), &plans, &mut rng))
        .collect()
}

/// Computes the grid, calling `progress(rows_done)` after each row.
pub fn compute(params: &Fig3Params, mut progress: impl FnMut(usize)) -> Result<Fig3, PolicyError> {
    let bounds = params.validate()?;
    let mut cells = Vec::with_capacity(params.x.steps * params.y.steps);
    for iy in 0..params.y.steps {
        cells.extend(row(params, &bounds, iy));
        progress(iy + 1);
    }
    Ok(Fig3 {
        params: params.clone(),
        cells,
    })
}
