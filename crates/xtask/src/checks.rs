//! The checks beyond cargo's: browser end-to-end tests and the native smoke test.

use std::path::Path;
use std::process::Command;
use std::time::{Duration, Instant};

use anyhow::{Context as _, bail};

use crate::toolchain::which;

/// Installs Debian packages that are missing (as root with apt-get; otherwise says what to install).
pub fn ensure_apt(packages: &[&str]) -> anyhow::Result<()> {
    let missing: Vec<&str> = packages
        .iter()
        .copied()
        .filter(|package| {
            !Command::new("dpkg-query")
                .args(["-W", "-f=${Status}", package])
                .output()
                .is_ok_and(|out| {
                    String::from_utf8_lossy(&out.stdout).contains("install ok installed")
                })
        })
        .collect();
    if missing.is_empty() {
        return Ok(());
    }
    if which("apt-get").is_none() {
        bail!(
            "missing packages and no apt-get to install them: {}",
            missing.join(" ")
        );
    }
    eprintln!("xtask: installing {}", missing.join(" "));
    let update = Command::new("apt-get")
        .args(["update", "-qq"])
        .status()
        .context("apt-get update")?;
    if !update.success() {
        bail!(
            "apt-get update failed; install by hand: {}",
            missing.join(" ")
        );
    }
    let install = Command::new("apt-get")
        .args(["install", "-y", "-qq", "--no-install-recommends"])
        .args(&missing)
        .env("DEBIAN_FRONTEND", "noninteractive")
        .status()
        .context("apt-get install")?;
    if !install.success() {
        bail!("apt-get install failed: {}", missing.join(" "));
    }
    Ok(())
}

/// Runs the browser tests in `tests/e2e` against the site in `dist`, served on a free loopback port.
pub fn browser_tests(root: &Path, dist: &Path) -> anyhow::Result<()> {
    ensure_apt(&["chromium"])?;
    let e2e = root.join("tests/e2e");
    if !e2e.join("node_modules/playwright-core").is_dir() {
        let mut npm = Command::new("npm");
        npm.args(["ci", "--no-audit", "--no-fund"]);
        crate::run(&e2e, npm)?;
    }
    let listener = crate::serve::bind(0)?;
    let port = listener.local_addr()?.port();
    let site = dist.to_path_buf();
    std::thread::spawn(move || crate::serve::serve(&listener, &site));
    let mut node = Command::new("node");
    node.arg("e2e.mjs")
        .arg(format!("http://127.0.0.1:{port}/"))
        .env("STEPWISE_SHOTS", root.join("target/e2e"))
        .env("STEPWISE_DIST", dist);
    crate::run(&e2e, node)
}

/// Opens the desktop app under a virtual display and checks that its window shows a picture.
pub fn native_smoke(root: &Path) -> anyhow::Result<()> {
    ensure_apt(&[
        "xvfb",
        "xauth",
        "libgl1-mesa-dri",
        "libegl1",
        "libxkbcommon-x11-0",
        "libxcursor1",
        "libxrandr2",
        "libxi6",
    ])?;
    let mut build = crate::cargo();
    build.args(["build", "-p", "stepwise_app", "--bin", "stepwise_app"]);
    crate::run(root, build)?;
    let shots = root.join("target/e2e");
    std::fs::create_dir_all(&shots)?;
    let shot = shots.join("native.png");
    let _ = std::fs::remove_file(&shot);
    let mut app = Command::new("xvfb-run");
    app.args(["-a", "-s", "-screen 0 1280x800x24"])
        .arg(root.join("target/debug/stepwise_app"))
        .args([
            "--open",
            "#line.bresenham?from=0,0&to=11,4&step=12",
            "--screenshot",
        ])
        .arg(&shot)
        .env("LIBGL_ALWAYS_SOFTWARE", "1");
    eprintln!("xtask: {app:?}");
    let mut child = app.spawn().context("starting xvfb-run")?;
    let start = Instant::now();
    let status = loop {
        if let Some(status) = child.try_wait()? {
            break status;
        }
        if start.elapsed() > Duration::from_mins(3) {
            let _ = child.kill();
            bail!("the desktop app did not finish its screenshot within 180 s");
        }
        std::thread::sleep(Duration::from_millis(200));
    };
    if !status.success() {
        bail!("the desktop app failed under Xvfb ({status})");
    }
    let pixmap = tiny_skia::Pixmap::load_png(&shot)
        .with_context(|| format!("reading {}", shot.display()))?;
    let mut colours: Vec<[u8; 4]> = pixmap
        .pixels()
        .iter()
        .map(|p| [p.red(), p.green(), p.blue(), p.alpha()])
        .collect();
    colours.sort_unstable();
    colours.dedup();
    println!(
        "native smoke: window {}x{}, {} distinct colours, screenshot {}",
        pixmap.width(),
        pixmap.height(),
        colours.len(),
        shot.display()
    );
    if pixmap.width() < 640 || pixmap.height() < 400 || colours.len() < 16 {
        bail!("the desktop window looks blank");
    }
    Ok(())
}
