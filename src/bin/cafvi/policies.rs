//! The policy experiments of Sec. 4.1: `quadratic`, `table2`, `fig3`, `fig4`.

use crate::figure::{write_heat_map, HeatMap};
use crate::{print_json, progress, CliError};
use cafvi_lab::experiment::fig3::{self, Fig3, Fig3Axes, Fig3Params, GridAxis, FIG3_POLICIES};
use cafvi_lab::experiment::quadratic_problems::{self, MAX_BASELINE_SAMPLES};
use cafvi_lab::experiment::{fig4, table2};
use cafvi_lab::policy::{Policy, PolicyKind};
use clap::{Args, ValueEnum};
use rand::rngs::StdRng;
use rand::SeedableRng;
use serde_json::{json, Value};
use std::path::PathBuf;
use std::time::Instant;

/// The largest input file `quadratic` reads.
const MAX_INPUT_BYTES: u64 = 64 << 20;

#[derive(Args)]
pub struct QuadraticArgs {
    /// JSON file: {"problems":[{"hessian":[[..]],"gradient":[..],"constant":c,"lower":[..],"upper":[..]}]}
    #[arg(long)]
    input: PathBuf,
    /// Seed for HOO's sampling.
    #[arg(long, default_value_t = 0)]
    seed: u64,
}

/// `cafvi quadratic`: every policy's pick, Q there and its gain ratio.
pub fn quadratic(args: QuadraticArgs) -> Result<(), CliError> {
    let name = args.input.display().to_string();
    let size = std::fs::metadata(&args.input)
        .map_err(|e| CliError::Input(format!("{name}: {e}")))?
        .len();
    if size > MAX_INPUT_BYTES {
        return Err(CliError::Input(format!(
            "{name}: larger than {MAX_INPUT_BYTES} bytes"
        )));
    }
    let text = std::fs::read_to_string(&args.input)
        .map_err(|e| CliError::Input(format!("{name}: {e}")))?;
    let problems =
        quadratic_problems::parse(&text).map_err(|e| CliError::Input(format!("{name}: {e}")))?;
    let mut rng = StdRng::seed_from_u64(args.seed);
    let results: Vec<Value> = problems
        .iter()
        .map(|p| quadratic_problems::evaluate(p, &mut rng))
        .collect();
    eprintln!("cafvi quadratic: {} problem(s) from {name}", results.len());
    print_json(&json!({ "results": results }))
}

/// The quadratic family and grid of Fig. 3 and Table 2.
#[derive(Args, Clone)]
pub struct GridArgs {
    /// Coefficient a of u1^2.
    #[arg(long, default_value_t = -5.0, allow_negative_numbers = true)]
    a: f64,
    /// Coefficient d of u1.
    #[arg(long, default_value_t = 10.0, allow_negative_numbers = true)]
    d: f64,
    /// Coefficient e of u2.
    #[arg(long, default_value_t = 5.0, allow_negative_numbers = true)]
    e: f64,
    /// The constant f.
    #[arg(long, default_value_t = 0.0, allow_negative_numbers = true)]
    f: f64,
    /// Smallest c.
    #[arg(long, default_value_t = -8.0, allow_negative_numbers = true)]
    c_min: f64,
    /// Largest c.
    #[arg(long, default_value_t = 8.0, allow_negative_numbers = true)]
    c_max: f64,
    /// Number of c values.
    #[arg(long, default_value_t = 201)]
    c_steps: usize,
    /// Number of alpha values over [-pi/2, pi/2].
    #[arg(long, default_value_t = 181)]
    alpha_steps: usize,
    /// The input box is [-bound, bound]^2.
    #[arg(long, default_value_t = 3.0)]
    bound: f64,
}

impl GridArgs {
    fn params(&self, axes: Fig3Axes) -> Fig3Params {
        let base = match axes {
            Fig3Axes::CoefficientRotation => Fig3Params {
                x: GridAxis {
                    min: self.c_min,
                    max: self.c_max,
                    steps: self.c_steps,
                },
                ..Fig3Params::default()
            },
            Fig3Axes::EccentricityRotation => Fig3Params::eccentricity_rotation(),
        };
        Fig3Params {
            a: self.a,
            d: self.d,
            e: self.e,
            f: self.f,
            y: GridAxis {
                steps: self.alpha_steps,
                ..base.y
            },
            lower: [-self.bound; 2],
            upper: [self.bound; 2],
            ..base
        }
    }
}

fn compute_grid(params: &Fig3Params) -> Result<Fig3, CliError> {
    params.validate()?;
    let bar = progress(params.y.steps as u64, "fig3 grid");
    let grid = fig3::compute(params, |rows| bar.set_position(rows as u64))?;
    bar.finish_and_clear();
    Ok(grid)
}

#[derive(Args)]
pub struct Table2Args {
    #[command(flatten)]
    grid: GridArgs,
    /// Print JSON on stdout instead of a text table.
    #[arg(long)]
    json: bool,
}

/// `cafvi table2`.
pub fn table2(args: Table2Args) -> Result<(), CliError> {
    let params = args.grid.params(Fig3Axes::CoefficientRotation);
    let grid = compute_grid(&params)?;
    let rows = table2::table2(&grid).ok_or_else(|| {
        CliError::Input("no quadratic of the grid is an elliptic paraboloid".into())
    })?;
    let elliptic = grid.cells.iter().flatten().count();
    eprintln!(
        "cafvi table2: {elliptic} elliptic quadratics of {}",
        grid.cells.len()
    );
    if args.json {
        let rows: Vec<Value> = rows
            .iter()
            .map(|r| {
                json!({ "policy": r.policy.cli_name(), "min_dq": r.min_dq, "max_dq": r.max_dq,
                        "min_du": r.min_du, "max_du": r.max_du })
            })
            .collect();
        return print_json(&json!({ "rows": rows, "elliptic_cells": elliptic }));
    }
    outln!(
        "{:<12} {:>9} {:>9} {:>9} {:>9}   paper: {:>7} {:>7} {:>5} {:>5}",
        "method",
        "min dQ",
        "max dQ",
        "min du",
        "max du",
        "min dQ",
        "max dQ",
        "min du",
        "max du"
    );
    for (r, p) in rows.iter().zip(table2::PAPER_TABLE2.iter()) {
        outln!(
            "{:<12} {:>9.2} {:>9.2} {:>9.2} {:>9.2}   paper: {:>7.2} {:>7.2} {:>5.2} {:>5.2}",
            r.policy.label(),
            r.min_dq,
            r.max_dq,
            r.min_du,
            r.max_du,
            p.min_dq,
            p.max_dq,
            p.min_du,
            p.max_du
        );
    }
    Ok(())
}

/// The grid parametrisation on the command line.
#[derive(Clone, Copy, ValueEnum)]
pub enum AxesArg {
    /// The paper's Fig. 3: c against alpha.
    CAlpha,
    /// Eccentricity against the major axis angle.
    EccentricityAngle,
}

#[derive(Args)]
pub struct Fig3Args {
    #[command(flatten)]
    grid: GridArgs,
    /// Directory for fig3.csv, fig3.json and the PNG heat maps.
    #[arg(long)]
    out: PathBuf,
    /// The grid's parametrisation.
    #[arg(long, value_enum, default_value = "c-alpha")]
    axes: AxesArg,
}

/// `cafvi fig3 --out DIR`.
pub fn fig3(args: Fig3Args) -> Result<(), CliError> {
    let axes = match args.axes {
        AxesArg::CAlpha => Fig3Axes::CoefficientRotation,
        AxesArg::EccentricityAngle => Fig3Axes::EccentricityRotation,
    };
    let params = args.grid.params(axes);
    let grid = compute_grid(&params)?;
    let out = &args.out;
    std::fs::create_dir_all(out).map_err(|e| CliError::Run(format!("{}: {e}", out.display())))?;
    // CSV: one row per grid point, y outer (the same table the lab exports).
    let csv = grid.table().to_csv();
    let (nx, ny) = (params.x.steps, params.y.steps);
    let mut columns: [Vec<Option<f64>>; 4] = std::array::from_fn(|_| Vec::with_capacity(nx * ny));
    for iy in 0..ny {
        for ix in 0..nx {
            let cell = grid.cell(ix, iy);
            let values = [
                cell.map(|c| c.eccentricity),
                cell.and_then(|c| c.outcomes[0].gain_ratio),
                cell.and_then(|c| c.outcomes[1].gain_ratio),
                cell.and_then(|c| c.outcomes[2].gain_ratio),
            ];
            for (column, v) in columns.iter_mut().zip(values) {
                column.push(v);
            }
        }
    }
    let write = |name: &str, text: &str| {
        let path = out.join(name);
        std::fs::write(&path, text).map_err(|e| CliError::Run(format!("{}: {e}", path.display())))
    };
    write("fig3.csv", &csv)?;
    let meta = json!({
        "family": "Q(u1,u2) = a u1^2 + b u1 u2 + c u2^2 + d u1 + e u2 + f",
        "b_rule": match axes {
            Fig3Axes::CoefficientRotation => "b = (a - c) tan(2 alpha)",
            Fig3Axes::EccentricityRotation => "eigenvalues -|a| and -|a| (1 - ecc^2), major axis at angle",
        },
        "params": params,
        "policies": FIG3_POLICIES.map(|k| k.key()),
        "white": "cells that are not elliptic paraboloids (no maximum) are empty",
    });
    let meta = serde_json::to_string_pretty(&meta).map_err(|e| CliError::Run(e.to_string()))?;
    write("fig3.json", &meta)?;
    let titles = [
        "(a) eccentricity",
        "(b) Manhattan gain ratio",
        "(c) Axial Sum gain ratio",
        "(d) Convex Sum gain ratio",
    ];
    let files = [
        "eccentricity.png",
        "manhattan.png",
        "axial_sum.png",
        "convex_sum.png",
    ];
    let (x_label, y_label) = match axes {
        Fig3Axes::CoefficientRotation => ("c", "alpha (deg)"),
        Fig3Axes::EccentricityRotation => ("eccentricity", "major axis (deg)"),
    };
    for ((title, file), values) in titles.iter().zip(files).zip(&columns) {
        let map = HeatMap {
            title,
            x_label,
            y_label,
            x_range: (params.x.min, params.x.max),
            y_range: (params.y.min.to_degrees(), params.y.max.to_degrees()),
            nx,
            ny,
            values,
        };
        write_heat_map(&map, &out.join(file)).map_err(CliError::Run)?;
    }
    let elliptic = grid.cells.iter().flatten().count();
    eprintln!(
        "cafvi fig3: {nx} x {ny} grid, {elliptic} elliptic, written to {}",
        out.display()
    );
    Ok(())
}

#[derive(Args)]
pub struct Fig4Args {
    /// Largest input dimension for the axial policies (powers of two up to it).
    #[arg(long, default_value_t = 64)]
    max_dim: usize,
    /// Grids are measured while a decision takes at most this many samples.
    #[arg(long, default_value_t = MAX_BASELINE_SAMPLES)]
    max_samples: u64,
    /// Seed of the random quadratics.
    #[arg(long, default_value_t = 0)]
    seed: u64,
    /// Print JSON on stdout instead of a text table.
    #[arg(long)]
    json: bool,
}

/// Median time of one decision of `kind` at `d_u`, over a few batches.
fn time_decision(kind: PolicyKind, d_u: usize, rng: &mut StdRng) -> Result<(f64, u64), CliError> {
    let (bounds, problems) = fig4::problems(d_u, 8, rng)?;
    let policy = Policy::new(kind);
    let plan = policy.plan(&bounds);
    let mut u = vec![0.0; d_u];
    let mut per_decision = Vec::new();
    let mut samples = 0;
    for _ in 0..5 {
        let start = Instant::now();
        let mut count = 0u32;
        while count == 0 || (start.elapsed().as_secs_f64() < 0.02 && count < 100_000) {
            let q = &problems[count as usize % problems.len()];
            samples = fig4::decide(&plan, q, rng, &mut u).samples;
            count += 1;
        }
        per_decision.push(start.elapsed().as_secs_f64() / count as f64);
    }
    per_decision.sort_by(f64::total_cmp);
    Ok((per_decision[per_decision.len() / 2], samples))
}

/// `cafvi fig4`.
pub fn fig4(args: Fig4Args) -> Result<(), CliError> {
    if args.max_dim == 0 || args.max_dim > cafvi_lab::policy::MAX_INPUT_DIM {
        return Err(CliError::Input(format!(
            "--max-dim must be in 1..={}",
            cafvi_lab::policy::MAX_INPUT_DIM
        )));
    }
    if args.max_samples == 0 || args.max_samples > cafvi_lab::policy::MAX_SAMPLES_PER_DECISION {
        return Err(CliError::Input(format!(
            "--max-samples must be in 1..={}",
            cafvi_lab::policy::MAX_SAMPLES_PER_DECISION
        )));
    }
    let mut rng = StdRng::seed_from_u64(args.seed);
    let plan: Vec<(PolicyKind, usize)> = PolicyKind::PAPER
        .into_iter()
        .flat_map(|k| {
            fig4::dimensions(k, args.max_dim, args.max_samples)
                .into_iter()
                .map(move |d| (k, d))
        })
        .collect();
    let bar = progress(plan.len() as u64, "fig4");
    let mut rows = Vec::with_capacity(plan.len());
    for (kind, d_u) in plan {
        let (time, samples) = time_decision(kind, d_u, &mut rng)?;
        rows.push(fig4::Fig4Row {
            policy: kind,
            d_u,
            decision_time_s: time,
            samples,
        });
        bar.inc(1);
    }
    bar.finish_and_clear();
    eprintln!(
        "cafvi fig4: {} measurements, d_u up to {}",
        rows.len(),
        args.max_dim
    );
    if args.json {
        let rows: Vec<Value> = rows
            .iter()
            .map(|r| json!({ "policy": r.policy.cli_name(), "d_u": r.d_u, "decision_time_s": r.decision_time_s, "samples": r.samples }))
            .collect();
        return print_json(&json!({ "rows": rows }));
    }
    // Each sample reads a d_u-dimensional input, so the time per sample and
    // dimension is the flat line: the policy's own overhead per sample.
    outln!(
        "{:<12} {:>5} {:>14} {:>10} {:>22}",
        "method",
        "d_u",
        "decision (us)",
        "samples",
        "ns / (sample * d_u)"
    );
    for r in rows {
        let per = r.decision_time_s * 1e9 / (r.samples as f64 * r.d_u as f64);
        outln!(
            "{:<12} {:>5} {:>14.3} {:>10} {:>22.2}",
            r.policy.label(),
            r.d_u,
            r.decision_time_s * 1e6,
            r.samples,
            per
        );
    }
    Ok(())
}
