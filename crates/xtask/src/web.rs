//! `cargo xtask web`: the release site in `web/dist/`, and its sizes.

use std::io::Write as _;
use std::path::{Path, PathBuf};

use anyhow::{Context as _, bail};

use crate::toolchain::{self, TARGET};

/// Where the wasm build's artefacts go (apart from native builds: another compiler may be used).
const WASM_TARGET_DIR: &str = "target/wasm";

/// Sizes of the built module.
pub struct Sizes {
    /// The `.wasm` file's bytes.
    pub raw: u64,
    /// Its gzip -9 size.
    pub gzip: u64,
    /// Its brotli (quality 11) size.
    pub brotli: u64,
}

/// Builds the site into `web/dist/` and returns the wasm sizes.
pub fn build(root: &Path) -> anyhow::Result<Sizes> {
    let toolchain = toolchain::ensure()?;
    eprintln!(
        "xtask: building the web app with the {} toolchain",
        toolchain.route
    );
    let mut cargo = toolchain.cargo();
    cargo
        .args([
            "build",
            "-p",
            "stepwise_app",
            "--lib",
            "--target",
            TARGET,
            "--profile",
            "web-release",
        ])
        .args(&toolchain.args)
        .args(["--target-dir", WASM_TARGET_DIR]);
    crate::run(root, cargo)?;

    let wasm = root
        .join(WASM_TARGET_DIR)
        .join(TARGET)
        .join("web-release/stepwise_app.wasm");
    let dist = root.join("web/dist");
    if dist.exists() {
        std::fs::remove_dir_all(&dist).with_context(|| format!("clearing {}", dist.display()))?;
    }
    std::fs::create_dir_all(&dist)?;
    eprintln!(
        "xtask: wasm-bindgen {} -> {}",
        wasm.display(),
        dist.display()
    );
    wasm_bindgen_cli_support::Bindgen::new()
        .input_path(&wasm)
        .web(true)
        .map_err(|e| anyhow::anyhow!("wasm-bindgen: {e}"))?
        .typescript(false)
        .omit_default_module_path(false)
        .generate(&dist)
        .map_err(|e| anyhow::anyhow!("wasm-bindgen: {e}"))?;

    let module = dist.join("stepwise_app_bg.wasm");
    let named = std::fs::read(&module).with_context(|| format!("reading {}", module.display()))?;
    // The `name` section (a quarter of the module) is for debuggers and crash traces: it goes to a
    // symbol map beside the module, which the crash page reads to name the frames.
    let symbol_map = dist.join("stepwise_app_bg.symbols");
    let named_functions = crate::sizes::write_symbol_map(&named, &symbol_map)?;
    let bytes = crate::sizes::without_custom_sections(&named, &["name", "producers"])?;
    std::fs::write(&module, &bytes).with_context(|| format!("writing {}", module.display()))?;
    eprintln!(
        "xtask: {} function names moved to {}",
        named_functions,
        symbol_map.display()
    );

    let build_id = format!("{:016x}", fnv1a(&bytes));
    std::fs::copy(root.join("web/manifest.json"), dist.join("manifest.json"))
        .context("copying manifest.json")?;
    let page =
        std::fs::read_to_string(root.join("web/index.html")).context("reading web/index.html")?;
    std::fs::write(
        dist.join("index.html"),
        page.replace("__BUILD_ID__", &build_id)
            .replace("__MODULE_BYTES__", &bytes.len().to_string()),
    )?;
    let worker = std::fs::read_to_string(root.join("web/sw.js")).context("reading web/sw.js")?;
    std::fs::write(
        dist.join("sw.js"),
        worker.replace("__BUILD_ID__", &build_id),
    )?;
    std::fs::write(dist.join("version.txt"), &build_id)?;
    for size in [192, 512] {
        write_icon(&dist.join(format!("icon-{size}.png")), size)?;
    }

    // Precompressed copies, which `cargo xtask serve` sends to browsers that accept them.
    let gzip = gzip_bytes(&bytes)?;
    let brotli = brotli_bytes(&bytes)?;
    std::fs::write(dist.join("stepwise_app_bg.wasm.gz"), &gzip)?;
    std::fs::write(dist.join("stepwise_app_bg.wasm.br"), &brotli)?;
    let sizes = Sizes {
        raw: bytes.len() as u64,
        gzip: gzip.len() as u64,
        brotli: brotli.len() as u64,
    };
    println!(
        "web/dist/stepwise_app_bg.wasm: {:.3} MB raw, {:.3} MB gzip -9, {:.3} MB brotli \
         (budget {:.1} MB gzip, target {:.1} MB)",
        sizes.raw as f64 / 1e6,
        sizes.gzip as f64 / 1e6,
        sizes.brotli as f64 / 1e6,
        GZIP_BUDGET as f64 / 1e6,
        GZIP_TARGET as f64 / 1e6,
    );
    Ok(sizes)
}

/// The most gzip bytes the module may have: `cargo xtask test` fails above it.
pub const GZIP_BUDGET: u64 = 1_400_000;

/// What the module should stay under (the issue's target for today's algorithms).
pub const GZIP_TARGET: u64 = 1_200_000;

/// The site directory.
pub fn dist(root: &Path) -> PathBuf {
    root.join("web/dist")
}

pub fn gzip_len(bytes: &[u8]) -> anyhow::Result<u64> {
    Ok(gzip_bytes(bytes)?.len() as u64)
}

/// `bytes` compressed with gzip -9.
fn gzip_bytes(bytes: &[u8]) -> anyhow::Result<Vec<u8>> {
    let mut encoder = flate2::write::GzEncoder::new(Vec::new(), flate2::Compression::best());
    encoder.write_all(bytes)?;
    Ok(encoder.finish()?)
}

/// `bytes` compressed with brotli at its best quality (11) and a 4 MB window.
fn brotli_bytes(bytes: &[u8]) -> anyhow::Result<Vec<u8>> {
    let mut out = Vec::new();
    let params = brotli::enc::BrotliEncoderParams {
        quality: 11,
        lgwin: 22,
        ..Default::default()
    };
    brotli::BrotliCompress(&mut &bytes[..], &mut out, &params).context("brotli")?;
    Ok(out)
}

/// A stable 64-bit hash of the module, naming the service worker's cache.
fn fnv1a(bytes: &[u8]) -> u64 {
    bytes.iter().fold(0xcbf2_9ce4_8422_2325, |hash, &byte| {
        (hash ^ u64::from(byte)).wrapping_mul(0x0100_0000_01b3)
    })
}

/// The app icon: a Bresenham staircase of blue pixels with an orange chosen pixel, drawn at `size`.
fn write_icon(path: &Path, size: u32) -> anyhow::Result<()> {
    let Some(mut pixmap) = tiny_skia::Pixmap::new(size, size) else {
        bail!("icon size {size}");
    };
    pixmap.fill(tiny_skia::Color::from_rgba8(255, 255, 255, 255));
    let cell = size as f32 / 8.0;
    let mut paint = tiny_skia::Paint::default();
    // The pixels of the line from (0, 0) to (5, 3), bottom-up, plus the next decision's choice.
    let pixels = [(0, 0), (1, 1), (2, 1), (3, 2), (4, 2), (5, 3)];
    for (i, (x, y)) in pixels.iter().enumerate() {
        let color = if i + 1 == pixels.len() {
            (230, 140, 20)
        } else {
            (52, 101, 164)
        };
        paint.set_color_rgba8(color.0, color.1, color.2, 255);
        let left = cell * (1.0 + *x as f32);
        let top = size as f32 - cell * (2.0 + *y as f32);
        if let Some(rect) = tiny_skia::Rect::from_xywh(
            left + cell * 0.05,
            top + cell * 0.05,
            cell * 0.9,
            cell * 0.9,
        ) {
            pixmap.fill_rect(rect, &paint, tiny_skia::Transform::identity(), None);
        }
    }
    pixmap
        .save_png(path)
        .with_context(|| format!("writing {}", path.display()))
}
