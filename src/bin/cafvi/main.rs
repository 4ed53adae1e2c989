//! `cafvi`: the headless command line of cafvi-lab. It regenerates the
//! paper's tables and figures for scripts (the contract is SPEC section 7):
//! machine-readable output on stdout or in files, a one-line summary on
//! stderr, exit status 0 on success and 2 on bad arguments or input.

/// `println!` that never panics: when stdout is closed (`cafvi ... | head`)
/// the reader has what it wanted and cafvi exits quietly with status 0;
/// any other write error is reported on stderr with status 1.
macro_rules! outln {
    () => {
        $crate::write_stdout(format_args!(""))
    };
    ($($arg:tt)*) => {
        $crate::write_stdout(format_args!($($arg)*))
    };
}

mod cargo_cmds;
mod figure;
mod policies;
mod rendezvous_cmds;
mod robustness;

use clap::{Parser, Subcommand};
use indicatif::{ProgressBar, ProgressStyle};
use std::fmt;
use std::process::ExitCode;

/// Reproduce the tables and figures of Faust et al. 2014 (CAFVI).
#[derive(Parser)]
#[command(name = "cafvi", version, about, long_about = None)]
struct Cli {
    #[command(subcommand)]
    command: Command,
}

#[derive(Subcommand)]
enum Command {
    /// Run every policy on quadratics read from a JSON file.
    Quadratic(policies::QuadraticArgs),
    /// Table 2: min and max gain and distance from the optimum.
    Table2(policies::Table2Args),
    /// Fig. 3: gain-ratio heat maps over (c, alpha), as CSV, JSON and PNG.
    Fig3(policies::Fig3Args),
    /// Fig. 4: time per decision against the input dimension.
    Fig4(policies::Fig4Args),
    /// CAFVI (Algorithm 1): learn theta for a task with a policy.
    Learn(cargo_cmds::LearnArgs),
    /// Plan one trajectory with a learned (or given) theta.
    Plan(cargo_cmds::PlanArgs),
    /// Table 3: learn and plan N trials per policy (cargo delivery).
    Table3(cargo_cmds::Table3Args),
    /// Fig. 5: learning time and learning curves per policy.
    Fig5(cargo_cmds::Fig5Args),
    /// Table 4 analogue: fly the plans on a higher-fidelity plant.
    Table4(cargo_cmds::Table4Args),
    /// Sec. 4.3: the rendezvous of N vehicles with loads and M ground robots, per policy.
    Rendezvous(rendezvous_cmds::RendezvousCmdArgs),
    /// Beyond the paper: success, time and swing against noise, gusts and cable mismatch.
    Robustness(robustness::RobustnessArgs),
}

/// A failure, with the exit status it maps to.
#[derive(Debug)]
pub enum CliError {
    /// Bad arguments or bad input: exit status 2.
    Input(String),
    /// The work itself failed (e.g. a file could not be written): status 1.
    Run(String),
}

impl fmt::Display for CliError {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        match self {
            Self::Input(m) | Self::Run(m) => f.write_str(m),
        }
    }
}

impl From<cafvi_lab::policy::PolicyError> for CliError {
    fn from(e: cafvi_lab::policy::PolicyError) -> Self {
        Self::Input(e.0)
    }
}

/// A progress bar on stderr (hidden when stderr is not a terminal).
pub fn progress(len: u64, what: &str) -> ProgressBar {
    let bar = ProgressBar::new(len);
    let style = ProgressStyle::with_template("{msg} [{bar:30}] {pos}/{len} {elapsed}")
        .unwrap_or_else(|_| ProgressStyle::default_bar());
    bar.set_style(style);
    bar.set_message(what.to_string());
    bar
}

/// Prints `value` as JSON on stdout.
pub fn print_json(value: &serde_json::Value) -> Result<(), CliError> {
    let text = serde_json::to_string_pretty(value).map_err(|e| CliError::Run(e.to_string()))?;
    outln!("{text}");
    Ok(())
}

/// The body of [`outln!`].
pub fn write_stdout(line: fmt::Arguments) {
    use std::io::Write;
    if let Err(e) = writeln!(std::io::stdout().lock(), "{line}") {
        if e.kind() == std::io::ErrorKind::BrokenPipe {
            std::process::exit(0);
        }
        eprintln!("cafvi: cannot write to stdout: {e}");
        std::process::exit(1);
    }
}

fn main() -> ExitCode {
    let cli = match Cli::try_parse() {
        Ok(cli) => cli,
        Err(e) if e.use_stderr() => {
            // One line: clap's first line is the reason.
            let text = e.to_string();
            let reason = text.lines().next().unwrap_or("bad arguments");
            eprintln!("{}", reason.trim_start_matches("error: ").trim());
            return ExitCode::from(2);
        }
        Err(e) => {
            // --help and --version.
            let _ = e.print();
            return ExitCode::SUCCESS;
        }
    };
    let result = match cli.command {
        Command::Quadratic(args) => policies::quadratic(args),
        Command::Table2(args) => policies::table2(args),
        Command::Fig3(args) => policies::fig3(args),
        Command::Fig4(args) => policies::fig4(args),
        Command::Learn(args) => cargo_cmds::learn(args),
        Command::Plan(args) => cargo_cmds::plan(args),
        Command::Table3(args) => cargo_cmds::table3(args),
        Command::Fig5(args) => cargo_cmds::fig5(args),
        Command::Table4(args) => cargo_cmds::table4(args),
        Command::Rendezvous(args) => rendezvous_cmds::rendezvous(args),
        Command::Robustness(args) => robustness::robustness(args),
    };
    match result {
        Ok(()) => ExitCode::SUCCESS,
        Err(e) => {
            eprintln!("cafvi: {e}");
            ExitCode::from(match e {
                CliError::Input(_) => 2,
                CliError::Run(_) => 1,
            })
        }
    }
}
