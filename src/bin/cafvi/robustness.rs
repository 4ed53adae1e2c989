//! `cafvi robustness` (beyond the paper): the cargo (or, with `--task
//! rendezvous`, the rendezvous) controller under process and observation
//! noise, gusts, actuator lag and a plant cable length other than the one
//! learned with. The experiment is
//! `cafvi_lab::experiment::robustness`; threads, progress and printing
//! live here.

use crate::cargo_cmds::{parse_policies, CargoArgs, TaskName};
use crate::rendezvous_cmds::{self, RendezvousArgs};
use crate::{print_json, progress, CliError};
use cafvi_lab::experiment::cargo::Stat;
use cafvi_lab::experiment::robustness::{
    RobustnessParams, RobustnessReport, RobustnessTask, Sweep, UnitRecord, UnitRun,
};
use cafvi_lab::policy::PolicyError;
use clap::Args;
use rayon::prelude::*;
use serde_json::json;
use std::time::Instant;

/// `cafvi robustness`: per policy, the share of trials reaching the goal,
/// the time and the largest swing, against process-noise level, gust
/// strength and plant cable length. Each trial learns theta (under the
/// noise level, for the noise sweep) and plans from its own start.
#[derive(Args, Debug)]
pub struct RobustnessArgs {
    /// The task: cargo, or rendezvous (every trial from SPEC's starts, its own learning and noise seeds; gusts, lag and cable act on every vehicle).
    #[arg(long, value_enum, default_value = "cargo")]
    task: TaskName,
    /// Trials per policy and level (trial i learns with seed S + i and starts from its own point).
    #[arg(long, default_value_t = 10)]
    trials: usize,
    /// The first trial's seed.
    #[arg(long, default_value_t = 0)]
    seed: u64,
    /// The policies, comma-separated.
    #[arg(
        long,
        value_delimiter = ',',
        default_value = "manhattan,axial-sum,convex-sum"
    )]
    policies: Vec<String>,
    /// Process-noise levels: sd per state component and 50 Hz step (m, m/s, rad, rad/s), comma-separated, each >= 0.
    #[arg(
        long,
        value_delimiter = ',',
        allow_hyphen_values = true,
        default_value = "0,0.0001,0.0003,0.001,0.003"
    )]
    noise_levels: Vec<f64>,
    /// Observation-noise sd per state component at the noisy levels (>= 0).
    #[arg(long, default_value_t = 0.0, allow_hyphen_values = true)]
    observation_noise: f64,
    /// Gust levels: sd in m/s^2 of the gust acceleration on vehicle and load, drawn per step, each >= 0.
    #[arg(
        long,
        value_delimiter = ',',
        allow_hyphen_values = true,
        default_value = "0,0.05,0.1,0.2,0.5,1"
    )]
    gusts: Vec<f64>,
    /// Plant cable lengths in m (learned with the model's 0.62 m), each > 0.
    #[arg(
        long,
        value_delimiter = ',',
        allow_hyphen_values = true,
        default_value = "0.31,0.465,0.62,0.93,1.24"
    )]
    cable_lengths: Vec<f64>,
    /// A first-order actuator lag on the plant in every cell, time constant in s, in [0.001, 10].
    #[arg(long, allow_hyphen_values = true)]
    lag_s: Option<f64>,
    /// The plant's input bound in m/s^2 in every cell (the commands saturate there; the model keeps its own box).
    #[arg(long, allow_hyphen_values = true)]
    plant_input_bound: Option<f64>,
    /// Samples per axis k >= 3 of the axial policies' least-squares axis maximum where noise is on.
    #[arg(long, default_value_t = 7)]
    axis_samples: usize,
    /// Plan the noiseless theta at every noise level instead of learning under each.
    #[arg(long)]
    no_noise_learning: bool,
    /// Print JSON on stdout.
    #[arg(long)]
    json: bool,
    #[command(flatten)]
    cargo: CargoArgs,
    #[command(flatten)]
    rendezvous: RendezvousArgs,
}

impl RobustnessArgs {
    fn params(&self) -> Result<RobustnessParams, CliError> {
        let mut p = RobustnessParams {
            policies: parse_policies(&self.policies)?,
            trials: self.trials,
            seed: self.seed,
            noise_levels: self.noise_levels.clone(),
            observation_std: self.observation_noise,
            gusts_m_s2: self.gusts.clone(),
            cable_lengths_m: self.cable_lengths.clone(),
            axis_samples_noisy: self.axis_samples,
            learn_under_noise: !self.no_noise_learning,
            ..RobustnessParams::default()
        };
        match self.task {
            TaskName::Cargo => {
                self.rendezvous.refuse_for_cargo()?;
                p.base = self.cargo.resolve()?;
            }
            TaskName::Rendezvous => {
                p.task = RobustnessTask::Rendezvous;
                p.rendezvous = rendezvous_cmds::resolve(&self.cargo, &self.rendezvous)?;
            }
        }
        p.disturbance.actuator_lag_s = self.lag_s;
        p.disturbance.input_bound_m_s2 = self.plant_input_bound;
        p.validate()?;
        Ok(p)
    }
}

fn stat_json(s: Stat) -> serde_json::Value {
    json!({"mean": s.mean, "sd": s.sd})
}

pub fn robustness(args: RobustnessArgs) -> Result<(), CliError> {
    let params = args.params()?;
    let units = params.units();
    let bar = progress(units.len() as u64, "robustness");
    let origin = Instant::now();
    let records: Result<Vec<UnitRecord>, PolicyError> = units
        .into_par_iter()
        .map(|unit| {
            let record = UnitRun::new(&params, unit)?.run();
            bar.inc(1);
            record
        })
        .collect();
    let records = records?;
    bar.finish_and_clear();
    let wall_s = origin.elapsed().as_secs_f64();
    let report = RobustnessReport::summarize(&params, &records);
    if args.json {
        let cells: Vec<_> = report
            .cells
            .iter()
            .map(|c| {
                json!({
                    "sweep": c.sweep, "level": c.level, "policy": c.policy.cli_name(),
                    "trials": c.trials, "viable_percent": c.viable_percent,
                    "success_percent": c.success_percent, "diverged_percent": c.diverged_percent,
                    "t_s": stat_json(c.t_s), "max_eta_deg": stat_json(c.max_eta_deg),
                    "final_p_cm": stat_json(c.final_p_cm),
                })
            })
            .collect();
        print_json(&json!({
            "task": params.task, "trials": params.trials, "seed": params.seed, "axis_samples_noisy": params.axis_samples_noisy,
            "observation_std": params.observation_std, "learn_under_noise": params.learn_under_noise,
            "disturbance": params.disturbance, "cells": cells, "wall_time_s": wall_s,
        }))?;
    } else {
        print_report(&report);
    }
    let worst = report
        .cells
        .iter()
        .min_by(|a, b| a.success_percent.total_cmp(&b.success_percent));
    eprintln!(
        "robustness: {}, {} trials x {} policies x {} cells in {:.1} s wall on {} threads; lowest success {}",
        match params.task {
            RobustnessTask::Cargo => "cargo",
            RobustnessTask::Rendezvous => "rendezvous",
        },
        params.trials,
        params.policies.len(),
        report.cells.len() / params.policies.len(),
        wall_s,
        rayon::current_num_threads(),
        worst.map_or("-".into(), |c| format!(
            "{:.0} % ({} at {} {})",
            c.success_percent,
            c.policy.label(),
            c.sweep.label(),
            c.level
        ))
    );
    Ok(())
}

fn print_report(report: &RobustnessReport) {
    let ms = |s: Stat| format!("{:.2} ({:.2})", s.mean, s.sd);
    for sweep in Sweep::ALL {
        outln!(
            "{:<18} {:<11} {:>6} {:>6} {:>6} {:>15} {:>15} {:>17}",
            sweep.label(),
            "method",
            "done%",
            "viab%",
            "div%",
            "t s",
            "max|eta| deg",
            "final |p| cm"
        );
        for c in report.cells.iter().filter(|c| c.sweep == sweep) {
            outln!(
                "{:<18} {:<11} {:>6.1} {:>6.1} {:>6.1} {:>15} {:>15} {:>17}",
                c.level,
                c.policy.label(),
                c.success_percent,
                c.viable_percent,
                c.diverged_percent,
                ms(c.t_s),
                ms(c.max_eta_deg),
                ms(c.final_p_cm)
            );
        }
        outln!();
    }
}
