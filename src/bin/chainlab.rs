//! `chainlab`: the command-line tool for teachers. It lists the built-in models, prints
//! every matrix of a chain at given times (the answer key of an exercise), writes
//! sampled trajectories as CSV and checks students' answer files. See `docs/cli.md`.
//!
//! Results go to stdout, errors to stderr as `chainlab: <message>`. Exit codes: 0 on
//! success, 2 for usage errors and unreadable or invalid input, 1 when a result is not a
//! finite number or the output cannot be written, and for `check` when an answer is
//! wrong or unreadable.
//!
//! clap is a native-only dependency: on wasm32 this binary is an empty `main`.

#![warn(clippy::unwrap_used, clippy::expect_used)]

// The subcommands' modules live in `chainlab/` beside this file (the crate root is
// `src/bin/chainlab.rs`, as Cargo.toml names it).

#[cfg(not(target_arch = "wasm32"))]
#[path = "chainlab/args.rs"]
mod args;
#[cfg(not(target_arch = "wasm32"))]
#[path = "chainlab/chain.rs"]
mod chain;
#[cfg(not(target_arch = "wasm32"))]
#[path = "chainlab/common.rs"]
mod common;
#[cfg(not(target_arch = "wasm32"))]
#[path = "chainlab/grading.rs"]
mod grading;
#[cfg(not(target_arch = "wasm32"))]
#[path = "chainlab/package.rs"]
mod package;

#[cfg(not(target_arch = "wasm32"))]
mod cli {
    use std::process::ExitCode;

    use clap::Parser;

    use crate::args::{Cli, Command};
    use crate::chain::{import, models, show, symbolic, trajectory};
    use crate::common::report_error;
    use crate::grading::{check, grade, test, variant};
    use crate::package::{export, scorm};

    /// Parses the arguments, runs the subcommand and returns the exit code.
    pub fn run() -> ExitCode {
        let cli = match Cli::try_parse() {
            Ok(cli) => cli,
            Err(e) => {
                if !e.use_stderr() {
                    // --help, --version
                    let _ = e.print();
                    return ExitCode::SUCCESS;
                }
                let text = e.render().to_string();
                match text.strip_prefix("error: ") {
                    Some(rest) => report_error(&format!("chainlab: {rest}")),
                    None => report_error(&text),
                }
                return ExitCode::from(2);
            }
        };
        let result = match &cli.command {
            Command::Models => models().map(|()| true),
            Command::Show(args) => show(args).map(|()| true),
            Command::Trajectory(args) => trajectory(args).map(|()| true),
            Command::Check(args) => check(args),
            Command::Symbolic(args) => symbolic(args).map(|()| true),
            Command::Export(args) => export(args).map(|()| true),
            Command::Variant(args) => variant(args).map(|()| true),
            Command::Grade(args) => grade(args),
            Command::Test(args) => test(args),
            Command::Scorm(args) => scorm(args).map(|()| true),
            Command::Import(args) => import(args).map(|()| true),
        };
        match result {
            Ok(true) => ExitCode::SUCCESS,
            // Some answer is wrong or unreadable: the report says which.
            Ok(false) => ExitCode::from(1),
            Err(failure) => {
                report_error(&format!("chainlab: {}\n", failure.message()));
                ExitCode::from(failure.code())
            }
        }
    }
}

#[cfg(not(target_arch = "wasm32"))]
fn main() -> std::process::ExitCode {
    cli::run()
}

#[cfg(target_arch = "wasm32")]
fn main() {}
