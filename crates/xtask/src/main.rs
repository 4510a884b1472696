//! Developer tasks, run as `cargo xtask <task>`:
//!
//! - `test`: formatting, clippy with warnings as errors, and every test of the workspace;
//! - `bench`: the timeline benchmark, which prints its figures and the budgets.
//!
//! Each task prints the commands it runs, so a failure can be rerun by hand.

use std::path::{Path, PathBuf};
use std::process::Command;

use anyhow::{Context as _, bail};

fn main() -> anyhow::Result<()> {
    let args: Vec<String> = std::env::args().skip(1).collect();
    let root = workspace_root()?;
    match args.first().map(String::as_str) {
        Some("test") => test(&root),
        Some("bench") => bench(&root),
        Some(other) => bail!("unknown task `{other}`; tasks: test, bench"),
        None => bail!("usage: cargo xtask <test|bench>"),
    }
}

/// The workspace root: the parent of `crates/xtask`.
fn workspace_root() -> anyhow::Result<PathBuf> {
    let manifest = PathBuf::from(env!("CARGO_MANIFEST_DIR"));
    manifest
        .ancestors()
        .nth(2)
        .map(Path::to_path_buf)
        .context("xtask is not inside crates/ of a workspace")
}

fn cargo() -> Command {
    Command::new(std::env::var_os("CARGO").unwrap_or_else(|| "cargo".into()))
}

/// Runs a command in `root`, echoing it, and fails if it fails.
fn run(root: &Path, mut command: Command) -> anyhow::Result<()> {
    command.current_dir(root);
    let shown = format!("{command:?}").replace('"', "");
    eprintln!("xtask: {shown}");
    let status = command
        .status()
        .with_context(|| format!("starting {shown}"))?;
    if !status.success() {
        bail!("failed ({status}): {shown}");
    }
    Ok(())
}

fn test(root: &Path) -> anyhow::Result<()> {
    let mut fmt = cargo();
    fmt.args(["fmt", "--all", "--", "--check"]);
    run(root, fmt)?;

    let mut clippy = cargo();
    clippy.args([
        "clippy",
        "--workspace",
        "--all-targets",
        "--",
        "-D",
        "warnings",
    ]);
    run(root, clippy)?;

    let mut tests = cargo();
    tests.args(["test", "--workspace"]);
    run(root, tests)?;

    eprintln!("xtask: all checks passed");
    Ok(())
}

fn bench(root: &Path) -> anyhow::Result<()> {
    let mut bench = cargo();
    bench.args(["bench", "-p", "stepwise_algorithms", "--bench", "timeline"]);
    run(root, bench)
}
