//! Developer tasks, run as `cargo xtask <task>`:
//!
//! - `test`: every check: formatting, clippy (native and wasm32) with warnings as errors, all cargo
//!   tests (including the `egui_kittest` UI tests), the web build with its size, the browser
//!   end-to-end tests in Chromium, and the desktop app's smoke test under Xvfb;
//! - `web`: the release site in `web/dist/`, printing the wasm's raw and gzip sizes;
//! - `serve [--port P]`: builds the site and serves it on `http://127.0.0.1:P/` (default 8080);
//! - `fuzz [N]`: the fuzz targets (share links, JSON inputs, CLI arguments, app events) with N
//!   inputs each (default 1,000,000) in a release build, printing the counts; `cargo test` runs the
//!   same targets with 2,000 inputs each;
//! - `bench`: the timeline benchmarks (a long Bresenham line, a 10,000-vertex polygon fill) and
//!   the app's frame benchmark (an image panel, a full grid, each chapter's largest preset), which
//!   print their figures and the budgets.
//!
//! Each task prints the commands it runs, so a failure can be rerun by hand. Missing system pieces
//! (a wasm32 toolchain, Chromium, Xvfb) are installed where the machine allows.

mod checks;
mod serve;
mod sizes;
mod toolchain;
mod web;

use std::path::{Path, PathBuf};
use std::process::Command;

use anyhow::{Context as _, bail};

fn main() -> anyhow::Result<()> {
    let args: Vec<String> = std::env::args().skip(1).collect();
    let root = workspace_root()?;
    match args.first().map(String::as_str) {
        Some("test") => test(&root),
        Some("web") => web_site(&root, &args[1..]),
        Some("serve") => serve_site(&root, &args[1..]),
        Some("bench") => bench(&root),
        Some("fuzz") => fuzz(&root, &args[1..]),
        Some(other) => bail!("unknown task `{other}`; tasks: test, web, serve, bench, fuzz"),
        None => bail!("usage: cargo xtask <test|web|serve|bench|fuzz>"),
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

/// Runs a command in `dir`, echoing it, and fails if it fails.
fn run(dir: &Path, mut command: Command) -> anyhow::Result<()> {
    command.current_dir(dir);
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

/// The crates that build for the browser.
const WEB_CRATES: [&str; 4] = [
    "stepwise_core",
    "stepwise_algorithms",
    "stepwise_render",
    "stepwise_app",
];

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

    let wasm = toolchain::ensure()?;
    let mut wasm_clippy = wasm.clippy();
    for krate in WEB_CRATES {
        wasm_clippy.args(["-p", krate]);
    }
    wasm_clippy
        .args(["--lib", "--target", toolchain::TARGET])
        .args(&wasm.args)
        .args(["--target-dir", "target/wasm-clippy", "--", "-D", "warnings"]);
    run(root, wasm_clippy)?;

    let mut tests = cargo();
    tests.args(["test", "--workspace"]);
    run(root, tests)?;

    let sizes = web::build(root)?;
    if sizes.gzip > web::GZIP_BUDGET {
        bail!(
            "the wasm is {} bytes gzip, over the {} byte budget",
            sizes.gzip,
            web::GZIP_BUDGET
        );
    }
    checks::browser_tests(root, &web::dist(root))?;
    checks::native_smoke(root)?;

    eprintln!("xtask: all checks passed");
    Ok(())
}

fn web_site(root: &Path, args: &[String]) -> anyhow::Result<()> {
    match args {
        [] => web::build(root).map(|_| ()),
        [flag] if flag == "--sizes" => {
            web::build(root)?;
            sizes::report(&web::dist(root).join("stepwise_app_bg.wasm"), 40)
        }
        _ => bail!("usage: cargo xtask web [--sizes]"),
    }
}

fn serve_site(root: &Path, args: &[String]) -> anyhow::Result<()> {
    let port = match args {
        [] => 8080,
        [flag, port] if flag == "--port" => port
            .parse()
            .with_context(|| format!("--port {port}: not a port number"))?,
        _ => bail!("usage: cargo xtask serve [--port P]"),
    };
    web::build(root)?;
    let listener = serve::bind(port)?;
    println!(
        "Stepwise is served at http://127.0.0.1:{}/ (add ?nosw to bypass the offline cache); Ctrl+C stops it.",
        listener.local_addr()?.port()
    );
    serve::serve(&listener, &web::dist(root));
    Ok(())
}

fn bench(root: &Path) -> anyhow::Result<()> {
    let mut bench = cargo();
    bench.args(["bench", "-p", "stepwise_algorithms"]);
    run(root, bench)?;
    // The app's frame time: an image panel, a full grid, each chapter's largest preset.
    let mut frame = cargo();
    frame.args(["bench", "-p", "stepwise_app", "--bench", "frame"]);
    run(root, frame)
}

/// Inputs per fuzz target in `cargo xtask fuzz` unless given.
const LONG_FUZZ: u64 = 1_000_000;

fn fuzz(root: &Path, args: &[String]) -> anyhow::Result<()> {
    let count = match args {
        [] => LONG_FUZZ,
        [count] => count
            .replace('_', "")
            .parse()
            .with_context(|| format!("{count}: not a number of inputs"))?,
        _ => bail!("usage: cargo xtask fuzz [INPUTS_PER_TARGET]"),
    };
    let seed = std::time::SystemTime::now()
        .duration_since(std::time::UNIX_EPOCH)
        .map_or(1, |elapsed| elapsed.as_secs());
    eprintln!("xtask: fuzzing with {count} inputs per target, seed {seed}");
    for (package, target) in [("stepwise_cli", "fuzz"), ("stepwise_app", "fuzz_events")] {
        let mut test = cargo();
        test.args([
            "test",
            "--release",
            "-p",
            package,
            "--test",
            target,
            "--",
            "--nocapture",
        ])
        .env("STEPWISE_FUZZ", count.to_string())
        .env("STEPWISE_FUZZ_SEED", seed.to_string());
        run(root, test)?;
    }
    Ok(())
}
