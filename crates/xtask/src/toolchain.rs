//! Finding (or installing) a Rust toolchain that can build for `wasm32-unknown-unknown`.
//!
//! Two routes, tried in this order:
//! 1. rustup's own target, if installed, or installed now with `rustup target add` (the normal way
//!    on a machine that reaches the Rust distribution server; a time limit stops it where that server
//!    is out of reach and the command would hang);
//! 2. Debian's `rustc-web` toolchain with its library sources, building the standard library for
//!    wasm32 with `-Zbuild-std` and linking with rustup's bundled `rust-lld` (installed with apt-get
//!    when missing and the machine has it; see `shared/docs/toolchain.md`).

use std::path::{Path, PathBuf};
use std::process::Command;
use std::time::{Duration, Instant};

use anyhow::{Context as _, bail};

/// The wasm32 target triple.
pub const TARGET: &str = "wasm32-unknown-unknown";

/// How to run cargo for wasm32.
#[derive(Debug, Clone)]
pub struct WasmToolchain {
    /// The cargo to run.
    pub cargo: PathBuf,
    /// The cargo-clippy to run for lints (`cargo-clippy clippy ...`).
    pub cargo_clippy: Option<PathBuf>,
    /// Environment variables to set.
    pub envs: Vec<(String, String)>,
    /// Extra cargo arguments (build-std for the Debian route).
    pub args: Vec<String>,
    /// A short name for messages.
    pub route: &'static str,
}

impl WasmToolchain {
    /// A cargo command with this toolchain's environment.
    pub fn cargo(&self) -> Command {
        let mut command = Command::new(&self.cargo);
        clear_outer_cargo_env(&mut command);
        command.envs(self.envs.iter().map(|(k, v)| (k.as_str(), v.as_str())));
        command
    }

    /// A clippy command (`cargo clippy`) with this toolchain's environment.
    pub fn clippy(&self) -> Command {
        let mut command = Command::new(self.cargo_clippy.as_ref().unwrap_or(&self.cargo));
        command.arg("clippy");
        clear_outer_cargo_env(&mut command);
        if self.cargo_clippy.is_some() {
            // cargo-clippy runs `$CARGO check`: the toolchain's own cargo, not rustup's.
            command.env("CARGO", &self.cargo);
        }
        command.envs(self.envs.iter().map(|(k, v)| (k.as_str(), v.as_str())));
        command
    }
}

/// The variables `cargo run` sets for xtask that must not leak into a build with another toolchain.
fn clear_outer_cargo_env(command: &mut Command) {
    for key in [
        "RUSTUP_TOOLCHAIN",
        "RUSTC",
        "RUSTDOC",
        "RUSTC_WRAPPER",
        "RUSTC_WORKSPACE_WRAPPER",
        "CARGO",
    ] {
        command.env_remove(key);
    }
}

/// Finds a wasm32 toolchain, installing one if needed.
pub fn ensure() -> anyhow::Result<WasmToolchain> {
    if rustup_has_target() {
        return Ok(rustup_route());
    }
    if let Some(debian) = debian_route() {
        return Ok(debian);
    }
    if which("rustup").is_some() {
        eprintln!(
            "xtask: trying `rustup target add {TARGET}` (stopped after 90 s if the server is out of reach)"
        );
        let mut command = Command::new("rustup");
        command.args(["target", "add", TARGET]);
        if run_with_limit(command, Duration::from_secs(90)).unwrap_or(false) && rustup_has_target()
        {
            return Ok(rustup_route());
        }
    }
    if which("apt-get").is_some() {
        eprintln!("xtask: installing Debian's rustc-web toolchain for wasm32");
        let status = Command::new("apt-get")
            .args(["update", "-qq"])
            .status()
            .context("apt-get update")?;
        if !status.success() {
            bail!("apt-get update failed");
        }
        let status = Command::new("apt-get")
            .args(["install", "-y", "-qq", "--no-install-recommends"])
            .args(["rustc-web", "cargo-web", "rust-web-src", "rust-web-clippy"])
            .env("DEBIAN_FRONTEND", "noninteractive")
            .status()
            .context("apt-get install")?;
        if !status.success() {
            bail!("apt-get install of rustc-web failed");
        }
        if let Some(debian) = debian_route() {
            return Ok(debian);
        }
    }
    bail!(
        "no Rust toolchain for {TARGET}: run `rustup target add {TARGET}`, or on Debian install \
         rustc-web, cargo-web, rust-web-src and rust-web-clippy"
    )
}

fn rustup_route() -> WasmToolchain {
    WasmToolchain {
        cargo: PathBuf::from("cargo"),
        cargo_clippy: None,
        envs: Vec::new(),
        args: Vec::new(),
        route: "rustup",
    }
}

/// The default rustc's sysroot, if rustup manages it.
fn rustup_sysroot() -> Option<PathBuf> {
    let mut command = Command::new("rustc");
    clear_outer_cargo_env(&mut command);
    let output = command.args(["--print", "sysroot"]).output().ok()?;
    output
        .status
        .success()
        .then(|| PathBuf::from(String::from_utf8_lossy(&output.stdout).trim()))
}

fn rustup_has_target() -> bool {
    rustup_sysroot().is_some_and(|sysroot| {
        sysroot
            .join("lib/rustlib")
            .join(TARGET)
            .join("lib")
            .is_dir()
    })
}

/// Debian's toolchain, if installed and complete, with rustup's `rust-lld` as the linker.
fn debian_route() -> Option<WasmToolchain> {
    let rustc = Path::new("/usr/bin/rustc");
    let cargo = Path::new("/usr/bin/cargo");
    let sources = Path::new("/usr/lib/rustlib/src/rust/library");
    if !(rustc.is_file() && cargo.is_file() && sources.is_dir()) {
        return None;
    }
    let linker = rustup_sysroot()
        .map(|sysroot| sysroot.join("lib/rustlib/x86_64-unknown-linux-gnu/bin/rust-lld"))
        .filter(|path| path.is_file())
        .or_else(|| which("rust-lld"))?;
    let clippy = Path::new("/usr/bin/cargo-clippy");
    Some(WasmToolchain {
        cargo: cargo.to_path_buf(),
        cargo_clippy: clippy.is_file().then(|| clippy.to_path_buf()),
        envs: vec![
            ("RUSTC".to_owned(), rustc.display().to_string()),
            ("RUSTC_BOOTSTRAP".to_owned(), "1".to_owned()),
            (
                "CARGO_TARGET_WASM32_UNKNOWN_UNKNOWN_LINKER".to_owned(),
                linker.display().to_string(),
            ),
        ],
        args: vec!["-Zbuild-std=std,panic_abort".to_owned()],
        route: "debian",
    })
}

/// Where `program` is on PATH.
pub fn which(program: &str) -> Option<PathBuf> {
    let path = std::env::var_os("PATH")?;
    std::env::split_paths(&path)
        .map(|dir| dir.join(program))
        .find(|candidate| candidate.is_file())
}

/// Runs `command`, killing it after `limit`; returns whether it succeeded in time.
fn run_with_limit(mut command: Command, limit: Duration) -> anyhow::Result<bool> {
    let mut child = command.spawn().context("starting a command")?;
    let start = Instant::now();
    loop {
        if let Some(status) = child.try_wait()? {
            return Ok(status.success());
        }
        if start.elapsed() > limit {
            let _ = child.kill();
            let _ = child.wait();
            eprintln!("xtask: stopped after {} s", limit.as_secs());
            return Ok(false);
        }
        std::thread::sleep(Duration::from_millis(200));
    }
}
