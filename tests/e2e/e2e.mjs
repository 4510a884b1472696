// Browser end-to-end tests of the Stepwise web app, run by `cargo xtask test`:
//   node e2e.mjs http://127.0.0.1:PORT/
// Drives Debian's Chromium (never a downloaded browser) with playwright-core. Prints one line per
// check and a closing "N passed, N failed" line; exits non-zero when anything failed.
// STEPWISE_CHECKS=<regular expression> runs only the checks whose names match it (to repeat a
// measurement such as the cold loads; later checks may rely on the page earlier ones left).

import { chromium } from "playwright-core";
import { PNG } from "pngjs";
import { execFileSync } from "node:child_process";
import { cpSync, existsSync, mkdirSync, mkdtempSync, readFileSync, rmSync, writeFileSync } from "node:fs";
import { createServer } from "node:http";
import { tmpdir } from "node:os";
import { dirname, join } from "node:path";
import { fileURLToPath } from "node:url";

const base = process.argv[2] ?? "http://127.0.0.1:8080/";
const shots = process.env.STEPWISE_SHOTS ?? "shots";
mkdirSync(shots, { recursive: true });

// The `stepwise` CLI, built by the cargo tests before these run: it lists the registry, the one
// list of algorithms, which the page must show whole.
const cli = join(dirname(fileURLToPath(import.meta.url)), "../../target/debug/stepwise");
function stepwise(...args) {
  if (!existsSync(cli)) throw new Error(`${cli} is missing: run \`cargo build -p stepwise_cli\` first`);
  return execFileSync(cli, args, { encoding: "utf8" });
}

const FLAGS = [
  "--no-sandbox", "--disable-gpu", "--disable-quic", "--no-first-run",
  "--disable-background-networking", "--disable-component-update", "--disable-sync",
];

let passed = 0;
let failed = 0;
const only = process.env.STEPWISE_CHECKS ? new RegExp(process.env.STEPWISE_CHECKS) : null;
async function check(name, body) {
  if (only && !only.test(name)) return;
  try {
    const detail = await body();
    passed += 1;
    console.log(`ok   ${name}${detail ? ` (${detail})` : ""}`);
  } catch (error) {
    failed += 1;
    console.log(`FAIL ${name}: ${error?.stack ?? error}`);
  }
}
function assert(condition, message) {
  if (!condition) throw new Error(message);
}

const browser = await chromium.launch({ executablePath: "/usr/bin/chromium", headless: true, args: FLAGS });

/** A fresh page that records console errors; waits for the app's first frame. */
async function open(context, url) {
  const page = await context.newPage();
  page.errors = [];
  page.on("console", (message) => { if (message.type() === "error") page.errors.push(message.text()); });
  page.on("pageerror", (error) => page.errors.push(String(error)));
  await page.goto(url);
  await page.waitForFunction(() => window.stepwise && window.stepwise.frame_count() > 0, null, { timeout: 30000 });
  return page;
}

function stepInHash(page) {
  const match = /[?&]step=(\d+)/.exec(new URL(page.url()).hash);
  return match ? Number(match[1]) : null;
}

async function waitForStep(page, step) {
  await page.waitForFunction((s) => new RegExp(`[?&]step=${s}$`).test(location.hash), step, { timeout: 10000 });
}

/// Colours that cover at least `min` pixels of the picture's rectangle (x0, y0)-(x1, y1): solid
/// fills and lines, not the many shades of anti-aliased text.
function solidColours(png, [x0, y0, x1, y1], min) {
  const image = PNG.sync.read(png);
  const counts = new Map();
  for (let y = y0; y < Math.min(y1, image.height); y += 1) {
    for (let x = x0; x < Math.min(x1, image.width); x += 1) {
      const i = (y * image.width + x) * 4;
      const c = (image.data[i] << 16) | (image.data[i + 1] << 8) | image.data[i + 2];
      counts.set(c, (counts.get(c) ?? 0) + 1);
    }
  }
  return [...counts.values()].filter((n) => n >= min).length;
}

/// Frames of a GIF: image descriptors, found by walking its blocks.
function gifFrames(bytes) {
  let i = 13;
  if (bytes[10] & 0x80) i += 3 * (1 << ((bytes[10] & 7) + 1));
  let frames = 0;
  const skipSubBlocks = () => { while (bytes[i] !== 0) i += bytes[i] + 1; i += 1; };
  while (i < bytes.length) {
    const block = bytes[i];
    if (block === 0x3b) break;
    if (block === 0x21) { i += 2; skipSubBlocks(); continue; }
    if (block !== 0x2c) throw new Error(`GIF: unexpected block 0x${block.toString(16)} at ${i}`);
    frames += 1;
    const packed = bytes[i + 9];
    i += 10;
    if (packed & 0x80) i += 3 * (1 << ((packed & 7) + 1));
    i += 1; // LZW minimum code size
    skipSubBlocks();
  }
  return frames;
}

function distinctColours(png) {
  const image = PNG.sync.read(png);
  const seen = new Set();
  for (let i = 0; i < image.data.length; i += 4 * 7) {
    seen.add((image.data[i] << 16) | (image.data[i + 1] << 8) | image.data[i + 2]);
  }
  return seen.size;
}

const context = await browser.newContext({ viewport: { width: 1280, height: 800 } });
const start = `${base}?nosw#line.bresenham?from=0,0&to=11,4&step=0`;
let page;

await check("five cold loads: the median first frame, and the loading text counts bytes", async () => {
  const times = [];
  let statuses = [];
  for (let i = 0; i < 5; i += 1) {
    const cold = await browser.newContext({ viewport: { width: 1280, height: 800 } });
    const coldPage = await cold.newPage();
    await coldPage.addInitScript(() => {
      window.__statuses = [];
      new MutationObserver(() => {
        const status = document.getElementById("loading_status");
        if (status) window.__statuses.push(status.textContent);
      }).observe(document, { subtree: true, childList: true, characterData: true });
    });
    await coldPage.goto(`${base}?nosw#line.bresenham?from=0,0&to=11,4&step=0`);
    await coldPage.waitForFunction(() => window.stepwise && window.stepwise.frame_count() > 0, null, { timeout: 30000 });
    times.push(await coldPage.evaluate(() => performance.now()));
    statuses = await coldPage.evaluate(() => window.__statuses);
    await cold.close();
  }
  const sorted = [...times].sort((a, b) => a - b);
  const median = sorted[2];
  const progress = statuses.filter((text) => / of \d+\.\d MB/.test(text));
  assert(progress.length > 0, `the loading text never counted bytes: ${JSON.stringify(statuses.slice(0, 5))}`);
  // The target is a median of 1.0 s on an idle machine (the figure is printed); the test fails
  // only above 2 s, since the machine that runs it may be busy.
  assert(median <= 2000, `median first frame ${median.toFixed(0)} ms (${times.map((t) => t.toFixed(0)).join(", ")})`);
  const verdict = median <= 1000 ? "within the 1.0 s target" : "over the 1.0 s target";
  return `first frame after ${times.map((t) => t.toFixed(0)).join(", ")} ms, median ${median.toFixed(0)} ms (${verdict}); loading text "${progress[progress.length - 1]}"`;
});

await check("the page loads and draws its first frame within 2 s", async () => {
  page = await context.newPage();
  page.errors = [];
  page.on("console", (message) => { if (message.type() === "error") page.errors.push(message.text()); });
  page.on("pageerror", (error) => page.errors.push(String(error)));
  await page.goto(start);
  await page.waitForFunction(() => window.stepwise && window.stepwise.frame_count() > 0, null, { timeout: 30000 });
  const ms = await page.evaluate(() => performance.now());
  assert(ms <= 2000, `first frame after ${ms.toFixed(0)} ms`);
  return `first frame ${ms.toFixed(0)} ms after navigation`;
});

await check("no console errors", async () => {
  await page.waitForTimeout(300);
  assert(page.errors.length === 0, page.errors.join("\n"));
});

await check("the canvas is drawn", async () => {
  const png = await page.screenshot({ path: join(shots, "web.png") });
  const colours = distinctColours(png);
  assert(colours >= 16, `only ${colours} colours: blank?`);
  // The canvas area itself, not the panels' text: background, grid and the line's pixels.
  const solid = solidColours(png, [230, 60, 790, 720], 40);
  assert(solid >= 3, `only ${solid} solid colours on the canvas: blank?`);
  return `${colours} colours, ${solid} solid on the canvas, ${join(shots, "web.png")}`;
});

await check("Right, Right, PageDown advance step= by 3 and Left takes it back by 1", async () => {
  await page.locator("canvas").focus();
  const before = stepInHash(page);
  assert(before === 0, `starts at step ${before}`);
  await page.keyboard.press("ArrowRight");
  await page.keyboard.press("ArrowRight");
  await page.keyboard.press("PageDown");
  await waitForStep(page, before + 3);
  await page.keyboard.press("ArrowLeft");
  await waitForStep(page, before + 2);
  return `step ${before} -> ${before + 3} -> ${before + 2}`;
});

await check("a clicker's PageDown steps while the canvas does not have focus", async () => {
  const before = stepInHash(page);
  await page.evaluate(() => document.activeElement && document.activeElement.blur());
  assert(await page.evaluate(() => document.activeElement !== document.getElementById("stepwise_canvas")), "canvas still focused");
  await page.keyboard.press("PageDown");
  await waitForStep(page, before + 1);
  await page.keyboard.press("PageUp");
  await waitForStep(page, before);
});

await check("nothing is drawn while nothing changes", async () => {
  await page.mouse.move(0, 0);
  await page.waitForTimeout(500);
  const first = await page.evaluate(() => window.stepwise.frame_count());
  await page.waitForTimeout(2000);
  const second = await page.evaluate(() => window.stepwise.frame_count());
  assert(second === first, `${second - first} frames in 2 s while idle`);
  return "0 frames in 2 s";
});

await check("a copied link opened in a new page restores the same step", async () => {
  await page.locator("canvas").focus();
  const step = stepInHash(page) + 4;
  for (let i = 0; i < 4; i += 1) await page.keyboard.press("ArrowRight");
  await waitForStep(page, step);
  const link = page.url();
  const other = await open(context, link);
  const restored = await other.evaluate(() => window.stepwise.step_index());
  assert(restored === step, `opened at ${restored}, expected ${step}`);
  assert(stepInHash(other) === step, `its address says ${stepInHash(other)}`);
  await other.screenshot({ path: join(shots, "web-link.png") });
  await other.close();
  return `step ${step}`;
});

await check("exports download a PNG, an SVG and an animated GIF; the page's PNG matches the CLI's", async () => {
  const sizes = [];
  for (const [format, magic] of [["png", "\x89PNG"], ["svg", "<svg"], ["gif", "GIF89a"]]) {
    const download = page.waitForEvent("download", { timeout: 30000 });
    const message = await page.evaluate((f) => window.stepwise.export(f), format);
    // The page draws the SVG into a canvas, so the download starts when that is done.
    assert(message.startsWith("Exporting"), message);
    const file = await download;
    const path = join(shots, file.suggestedFilename());
    await file.saveAs(path);
    const bytes = readFileSync(path);
    assert(bytes.subarray(0, magic.length).toString("latin1") === magic, `${format}: not a ${format} file`);
    let note = "";
    if (format === "png") {
      // The browser rasterizes the SVG with the embedded font; the CLI draws with tiny-skia. Both
      // share one layout, so the pictures have one size and differ only at antialiased edges.
      const hash = decodeURIComponent(new URL(page.url()).hash);
      const cliPath = join(shots, "export-cli.png");
      stepwise("export", "--link", hash, "--out", cliPath);
      const [web, cli] = [PNG.sync.read(bytes), PNG.sync.read(readFileSync(cliPath))];
      assert(web.width === cli.width && web.height === cli.height,
        `png: ${web.width} x ${web.height} from the page, ${cli.width} x ${cli.height} from the CLI`);
      // A pixel is off when no pixel of the CLI's picture within one pixel of it is near its
      // colour (the two rasterizers place antialiased edges up to a pixel apart).
      const near = (i, j) => [0, 1, 2].every((c) => Math.abs(web.data[i + c] - cli.data[j + c]) <= 64);
      let differing = 0;
      for (let y = 0; y < web.height; y += 1) {
        for (let x = 0; x < web.width; x += 1) {
          const i = (y * web.width + x) * 4;
          let found = false;
          for (let dy = -1; dy <= 1 && !found; dy += 1) {
            for (let dx = -1; dx <= 1 && !found; dx += 1) {
              const [u, v] = [x + dx, y + dy];
              if (u >= 0 && v >= 0 && u < web.width && v < web.height) found = near(i, (v * web.width + u) * 4);
            }
          }
          if (!found) differing += 1;
        }
      }
      const share = differing / (web.width * web.height);
      assert(share < 0.01, `png: ${(share * 100).toFixed(2)} % of the pixels differ from the CLI's picture`);
      note = `, ${(share * 100).toFixed(2)} % of pixels off the CLI's`;
    }
    if (format === "gif") {
      // One frame per milestone of the run (the export's default range covers them all).
      const hash = decodeURIComponent(new URL(page.url()).hash);
      const events = JSON.parse(stepwise("run", "--link", hash.replace(/&step=\d+$/, ""), "--events")).events;
      const milestones = events.filter((e) => e.milestone >= 1).length;
      const frames = gifFrames(bytes);
      assert(frames === milestones && frames > 1, `gif: ${frames} frames for ${milestones} milestones`);
      note = `, ${frames} frames`;
    }
    sizes.push(`${file.suggestedFilename()} ${bytes.length} B${note}`);
  }
  return sizes.join(", ");
});

await check("every registered algorithm opens by link, steps, and logs no error", async () => {
  const ids = await page.evaluate(() => window.stepwise.algorithm_ids());
  const registry = stepwise("list").trim().split("\n").map((line) => line.split("\t")[0]);
  assert(JSON.stringify(ids) === JSON.stringify(registry), `the page lists ${ids.length} of ${registry.length}: ${ids}`);
  for (const id of ids) {
    const view = await open(context, `${base}?nosw#${id}`);
    await view.locator("canvas").focus();
    await view.keyboard.press("ArrowRight");
    await view.waitForFunction(() => window.stepwise.step_index() === 1, null, { timeout: 10000 });
    assert(new URL(view.url()).hash.startsWith(`#${id}?`), `${id}: address ${view.url()}`);
    assert(view.errors.length === 0, `${id}: ${view.errors.join("; ")}`);
    // The picture is drawn: between the algorithm list and the right panel, the background and
    // at least two more colours covering 40 pixels each (grid, shapes), not panel text alone.
    const png = await view.screenshot();
    const solid = solidColours(png, [230, 60, 790, 720], 40);
    assert(solid >= 3, `${id}: only ${solid} solid colours on the canvas`);
    await view.close();
  }
  return `${ids.length} algorithms: ${ids.join(", ")}`;
});

await check("a click on ray tracing's image traces the clicked pixel's tree", async () => {
  const view = await open(context, `${base}?nosw#ray.trace`);
  await view.waitForTimeout(500);
  // The image's sky, the scene's background (0.05, 0.05, 0.15), marks where the image is.
  const shot = PNG.sync.read(await view.screenshot());
  let [x0, y0, x1, y1] = [Infinity, Infinity, -1, -1];
  for (let y = 30; y < 760; y += 1) {
    for (let x = 210; x < 810; x += 1) {
      const i = (y * shot.width + x) * 4;
      const [r, g, b] = [shot.data[i], shot.data[i + 1], shot.data[i + 2]];
      if (Math.abs(r - 13) <= 6 && Math.abs(g - 13) <= 6 && Math.abs(b - 38) <= 6) {
        [x0, y0, x1, y1] = [Math.min(x0, x), Math.min(y0, y), Math.max(x1, x), Math.max(y1, y)];
      }
    }
  }
  assert(x1 - x0 > 100 && y1 > y0, `no image found: ${[x0, y0, x1, y1]}`);
  // The example traces pixel (16, 13). Near the top left corner of the image: a pixel of the top rows, left of the middle.
  await view.mouse.click(x0 + (x1 - x0) * 0.15, y0 + 4);
  await view.waitForFunction(() => /[?&]px=/.test(location.hash) && !/[?&]px=16,13(&|$)/.test(location.hash), null, { timeout: 10000 });
  const [, px, py] = /[?&]px=(\d+),(\d+)/.exec(new URL(view.url()).hash) ?? [];
  assert(Number(px) < 16 && Number(py) > 18, `clicked pixel (${px}, ${py})`);
  // Its tree is traced and shown whole: the run opens at its last step.
  await view.waitForFunction(() => window.stepwise.step_index() === window.stepwise.total_steps(), null, { timeout: 10000 });
  const steps = await view.evaluate(() => window.stepwise.total_steps());
  assert(steps >= 3, `a tree of ${steps} steps`);
  assert(view.errors.length === 0, view.errors.join("; "));
  await view.screenshot({ path: join(shots, "web-ray-trace-click.png") });
  await view.close();
  return `pixel (${px}, ${py}), ${steps} steps`;
});

/** Drops a file of `bytes` named `name` on the app's canvas, as a user dragging it from a folder does. */
async function dropFile(view, name, type, bytes) {
  await view.evaluate(({ name, type, bytes }) => {
    const file = new File([new Uint8Array(bytes)], name, { type });
    const transfer = new DataTransfer();
    transfer.items.add(file);
    const canvas = document.getElementById("stepwise_canvas");
    const rect = canvas.getBoundingClientRect();
    const at = { clientX: rect.width / 2, clientY: rect.height / 2, bubbles: true, cancelable: true, dataTransfer: transfer };
    canvas.dispatchEvent(new DragEvent("dragover", at));
    canvas.dispatchEvent(new DragEvent("drop", at));
  }, { name, type, bytes: [...bytes] });
}

await check("an image dropped on the page becomes the texture; a file that is none, or too large, gets a message; Open image picks one", async () => {
  const view = await open(context, `${base}?nosw#texture.inverse_mapping`);
  // Magenta over green: colours no procedural texture has.
  const picture = new PNG({ width: 64, height: 32 });
  for (let y = 0; y < 32; y += 1) {
    for (let x = 0; x < 64; x += 1) {
      const i = (y * 64 + x) * 4;
      [picture.data[i], picture.data[i + 1], picture.data[i + 2], picture.data[i + 3]] = y < 16 ? [255, 0, 255, 255] : [0, 200, 0, 255];
    }
  }
  const countMagenta = (png) => {
    const image = PNG.sync.read(png);
    let n = 0;
    for (let i = 0; i < image.data.length; i += 4) {
      if (image.data[i] > 230 && image.data[i + 1] < 30 && image.data[i + 2] > 230) n += 1;
    }
    return n;
  };
  const before = countMagenta(await view.screenshot());
  await dropFile(view, "magenta over green.png", "image/png", PNG.sync.write(picture));
  await view.waitForFunction(() => /[?&]tex=image(&|$)/.test(location.hash), null, { timeout: 10000 });
  const hash = decodeURIComponent(new URL(view.url()).hash);
  assert(/teximg=magenta,over,green\.png/.test(hash), `the link names the image: ${hash}`);
  const notice = await view.evaluate(() => window.stepwise.notice());
  assert(notice.includes("magenta over green.png (64 x 32 texels) is the texture now"), `notice: ${notice}`);
  await view.waitForFunction(() => !window.stepwise.is_building(), null, { timeout: 10000 });
  await view.waitForTimeout(300);
  const shot = await view.screenshot({ path: join(shots, "web-dropped-image.png") });
  const after = countMagenta(shot);
  assert(before === 0 && after > 2000, `magenta pixels on the page: ${before} before the drop, ${after} after`);

  await dropFile(view, "notes.txt", "text/plain", Buffer.from("no pixels in here"));
  await view.waitForFunction(() => window.stepwise.notice().startsWith("Could not open the image"), null, { timeout: 10000 });
  const refused = await view.evaluate(() => window.stepwise.notice());
  assert(refused.includes("`notes.txt` cannot be decoded as a PNG or JPEG image"), `notice: ${refused}`);

  const huge = new PNG({ width: 2100, height: 4 });
  huge.data.fill(255);
  await dropFile(view, "wide.png", "image/png", PNG.sync.write(huge));
  await view.waitForFunction(() => window.stepwise.notice().includes("wide.png"), null, { timeout: 10000 });
  const large = await view.evaluate(() => window.stepwise.notice());
  assert(large.includes("2100 x 4 pixels, larger than the allowed 2048 x 2048"), `notice: ${large}`);
  assert(/[?&]tex=image(&|$)/.test(new URL(view.url()).hash), "a refused file leaves the texture as it was");

  // Open image (the top bar, right of Export; egui lays it out with the app's own fonts, so it
  // sits at the same place on every machine at 1280 x 800) opens the browser's file picker.
  // Playwright intercepts the picker only once it has asked the browser to: ask, wait, then click.
  const chooserOpened = view.waitForEvent("filechooser", { timeout: 10000 });
  await view.waitForTimeout(500);
  await view.mouse.click(1033, 11);
  const chooser = await chooserOpened;
  const picked = new PNG({ width: 20, height: 10 });
  picked.data.fill(128);
  await chooser.setFiles({ name: "picked.png", mimeType: "image/png", buffer: PNG.sync.write(picked) });
  await view.waitForFunction(() => /[?&]teximg=picked\.png/.test(location.hash), null, { timeout: 10000 });
  assert(view.errors.length === 0, view.errors.join("; "));
  await view.close();
  return `${after} magenta pixels after the drop`;
});

/// Colours covering at least `min` pixels of the picture, as [r, g, b] triples.
function coloursCovering(png, min, [x0, y0, x1, y1] = [0, 0, Infinity, Infinity]) {
  const image = PNG.sync.read(png);
  const counts = new Map();
  for (let y = y0; y < Math.min(y1, image.height); y += 1) {
    for (let x = x0; x < Math.min(x1, image.width); x += 1) {
      const i = (y * image.width + x) * 4;
      if (image.data[i + 3] < 255) continue;
      const c = (image.data[i] << 16) | (image.data[i + 1] << 8) | image.data[i + 2];
      counts.set(c, (counts.get(c) ?? 0) + 1);
    }
  }
  return [...counts].filter(([, n]) => n >= min).map(([c]) => [c >> 16, (c >> 8) & 255, c & 255]);
}

/// Whether a colour is a scene colour rather than the greys of background, grid, axes and text.
function saturated([r, g, b]) {
  const max = Math.max(r, g, b);
  return max >= 60 && (max - Math.min(r, g, b)) / max >= 0.25;
}

/// A colour's hue in degrees: a fill and the same fill under a grid line share it.
function hue([r, g, b]) {
  const max = Math.max(r, g, b);
  const d = max - Math.min(r, g, b);
  if (d === 0) return 0;
  const h = max === r ? ((g - b) / d) % 6 : max === g ? (b - r) / d + 2 : (r - g) / d + 4;
  return (h * 60 + 360) % 360;
}

/// Hue bins of 10 degrees.
const BINS = 36;

/// The share of a rectangle's pixels in each hue bin, counting saturated colours only (the greys
/// of background, grid, axes and text are left out).
function hueShares(png, [x0, y0, x1, y1]) {
  const image = PNG.sync.read(png);
  const counts = new Map();
  let total = 0;
  for (let y = y0; y < Math.min(y1, image.height); y += 1) {
    for (let x = x0; x < Math.min(x1, image.width); x += 1) {
      const i = (y * image.width + x) * 4;
      total += 1;
      const colour = [image.data[i], image.data[i + 1], image.data[i + 2]];
      if (!saturated(colour)) continue;
      const bin = Math.floor(hue(colour) / (360 / BINS)) % BINS;
      counts.set(bin, (counts.get(bin) ?? 0) + 1);
    }
  }
  return new Map([...counts].map(([bin, n]) => [bin, n / Math.max(total, 1)]));
}

await check("the app's canvas shows every scene colour of the export of the same step, for every algorithm", async () => {
  // The class of bug the hall test found (BSP walls drawn by the export and not by the app, only
  // their labels): at two steps of each algorithm's example, each hue that covers at least 0.2 % of
  // the exported picture (a wall seen edge-on in a top view is a line of about that much) must
  // cover at least a third of that share of the app's canvas (a missing shape leaves only its
  // label, a few pixels).
  const ids = stepwise("list").trim().split("\n").map((line) => line.split("\t")[0]);
  // Two exports per algorithm, 20 to 30 MB a run: removed afterwards, so that runs do not fill the disk.
  const dir = mkdtempSync(join(tmpdir(), "stepwise-compare-"));
  let compared = 0;
  const misses = [];
  try {
    for (const id of ids) {
      const described = JSON.parse(stepwise("describe", id));
      const input = JSON.stringify(described.example_input);
      const total = JSON.parse(stepwise("run", id, "--input", input, "--step", "0")).total_steps;
      for (const step of [Math.floor(total / 2), total]) {
        const hash = stepwise("link", id, "--input", input, "--step", String(step)).trim();
        const file = join(dir, `${id}-${step}.png`);
        stepwise("export", "--link", hash, "--out", file);
        const exported = readFileSync(file);
        const { width, height } = PNG.sync.read(exported);
        const wanted = hueShares(exported, [0, 0, width, height]);
        const view = await open(context, `${base}?nosw${hash}`);
        await view.waitForTimeout(200);
        const shot = await view.screenshot();
        await view.close();
        // The canvas lies between the algorithm list and the right panel.
        const present = hueShares(shot, [215, 30, 805, 740]);
        for (const [bin, share] of wanted) {
          if (share < 0.002) continue;
          const shown = [-1, 0, 1].reduce((sum, d) => sum + (present.get((bin + d + BINS) % BINS) ?? 0), 0);
          if (shown < share / 3) {
            misses.push(`${id} step ${step}: hue ${bin * (360 / BINS)}-${(bin + 1) * (360 / BINS)} covers ${(100 * share).toFixed(1)} % of the export, ${(100 * shown).toFixed(1)} % of the canvas`);
          }
        }
        compared += 1;
      }
    }
  } finally {
    rmSync(dir, { recursive: true, force: true });
  }
  assert(misses.length === 0, `colours of the export missing on the canvas: ${misses.join("; ")}`);
  return `${compared} steps of ${ids.length} algorithms compared`;
});

await check("at a device scale factor of 2 the canvas is drawn at full resolution", async () => {
  // The hall test saw a half-size, blurry page in an emulated high-DPI browser.
  // Chromium's own flag, as a high-DPI screen sets it, with the context at the same factor (an
  // emulated factor alone leaves the canvas's device-pixel size unreported to the page, so that
  // any canvas sized from it looks blurry: the hall test's emulated browser).
  const hiBrowser = await chromium.launch({ executablePath: "/usr/bin/chromium", headless: true, args: [...FLAGS, "--force-device-scale-factor=2"] });
  const sharp = await hiBrowser.newContext({ viewport: { width: 1280, height: 800 }, deviceScaleFactor: 2 });
  const hi = await open(sharp, `${base}?nosw#line.bresenham?from=0,0&to=11,4&step=12`);
  await hi.waitForTimeout(300);
  const size = await hi.evaluate(() => {
    const canvas = document.getElementById("stepwise_canvas");
    return { dpr: devicePixelRatio, backing: canvas.width, css: canvas.clientWidth, ppp: window.stepwise.frame_count() };
  });
  await hi.screenshot({ path: join(shots, "web-dpr2.png") });
  await hiBrowser.close();
  assert(size.dpr === 2, `devicePixelRatio ${size.dpr}`);
  assert(size.backing === 2 * size.css, `the canvas has ${size.backing} pixels for ${size.css} CSS pixels`);
  return `canvas ${size.backing} px for ${size.css} CSS px`;
});

await check("on a phone, touch drags and taps log no passive-listener message", async () => {
  // The hall test saw "Unable to preventDefault inside passive event listener" 20+ times: eframe
  // listens to touch moves on the document, which the browser makes passive.
  const phone = await browser.newContext({ viewport: { width: 390, height: 844 }, hasTouch: true, isMobile: true });
  const page = await phone.newPage();
  const passive = [];
  page.on("console", (message) => { if (/passive event listener/.test(message.text())) passive.push(message.text()); });
  await page.goto(`${base}?nosw#line.bresenham?from=0,0&to=11,4`);
  await page.waitForFunction(() => window.stepwise && window.stepwise.frame_count() > 0, null, { timeout: 30000 });
  const cdp = await phone.newCDPSession(page);
  for (let drag = 0; drag < 5; drag += 1) {
    await cdp.send("Input.dispatchTouchEvent", { type: "touchStart", touchPoints: [{ x: 200, y: 250 }] });
    for (let i = 1; i <= 10; i += 1) {
      await cdp.send("Input.dispatchTouchEvent", { type: "touchMove", touchPoints: [{ x: 200 + 5 * i, y: 250 + 3 * i }] });
    }
    await cdp.send("Input.dispatchTouchEvent", { type: "touchEnd", touchPoints: [] });
  }
  await page.waitForTimeout(300);
  await page.screenshot({ path: join(shots, "web-phone.png") });
  await phone.close();
  assert(passive.length === 0, `${passive.length} passive-listener messages: ${passive[0]}`);
  return "50 touch moves, 0 messages";
});

/// The vertical shift (pixels, within ±`range`) that best lays picture `b` over picture `a`, over
/// the columns `x0..x1`: how far a list moved between two screenshots.
function verticalShift(a, b, [x0, x1], range) {
  let best = { shift: 0, cost: Infinity };
  for (let shift = -range; shift <= range; shift += 1) {
    let cost = 0;
    let count = 0;
    for (let y = 80; y < a.height - 80; y += 5) {
      const y2 = y + shift;
      if (y2 < 0 || y2 >= b.height) continue;
      for (let x = x0; x < x1; x += 7) {
        const i = (a.width * y + x) << 2;
        const j = (b.width * y2 + x) << 2;
        cost += Math.abs(a.data[i] - b.data[j]) + Math.abs(a.data[i + 1] - b.data[j + 1]);
        count += 1;
      }
    }
    if (count > 0 && cost / count < best.cost) best = { shift, cost: cost / count };
  }
  return best.shift;
}

await check("choosing in the scrolled algorithm list keeps the list in place", async () => {
  // The hall test saw the list jump by about 240 px after a click: a browser can deliver the
  // pointer's move and the press in one frame, and egui dragged the list by the move.
  const context = await browser.newContext({ viewport: { width: 1280, height: 800 } });
  const page = await open(context, `${base}?nosw#line.bresenham?from=0,0&to=11,4`);
  await page.mouse.move(100, 500);
  for (let i = 0; i < 2; i += 1) {
    await page.mouse.wheel(0, 120);
    await page.waitForTimeout(150);
  }
  await page.waitForTimeout(800);
  const clip = { x: 0, y: 0, width: 200, height: 800 };
  const before = PNG.sync.read(await page.screenshot({ clip }));
  const hash = await page.evaluate(() => location.hash);
  await page.mouse.click(60, 600);
  await page.waitForFunction((old) => location.hash !== old, hash, { timeout: 10000 });
  await page.waitForTimeout(800);
  const after = PNG.sync.read(await page.screenshot({ clip }));
  await context.close();
  const shift = verticalShift(before, after, [10, 190], 300);
  assert(shift === 0, `the list moved by ${shift} px`);
  return "moved 0 px";
});

await check("a corrupt hash leaves a working page", async () => {
  const broken = await open(context, `${base}?nosw#line.bresenham?from=banana&to=%zz`);
  assert(!(await broken.evaluate(() => window.stepwise.has_panicked())), "panicked");
  assert(await broken.locator("#crash").isHidden(), "crash message shown");
  await broken.locator("canvas").focus();
  await broken.keyboard.press("ArrowRight");
  await broken.waitForFunction(() => window.stepwise.step_index() === 1, null, { timeout: 10000 });
  const png = await broken.screenshot({ path: join(shots, "web-corrupt.png") });
  assert(distinctColours(png) >= 16, "blank page");
  assert(solidColours(png, [230, 60, 790, 720], 40) >= 3, "blank canvas");
  await broken.close();
});

await check("the page works offline after one visit", async () => {
  const offline = await browser.newContext({ viewport: { width: 1280, height: 800 } });
  const first = await open(offline, `${base}#circle.midpoint?center=0,0&r=8&variant=float&step=20`);
  await first.evaluate(async () => { await navigator.serviceWorker.ready; });
  await first.reload();
  await first.waitForFunction(() => navigator.serviceWorker.controller !== null, null, { timeout: 15000 });
  await offline.setOffline(true);
  await first.reload();
  await first.waitForFunction(() => window.stepwise && window.stepwise.frame_count() > 0, null, { timeout: 30000 });
  const step = await first.evaluate(() => window.stepwise.step_index());
  assert(step === 20, `offline page at step ${step}`);
  await first.screenshot({ path: join(shots, "web-offline.png") });
  await offline.close();
});

await check("while the slowest algorithm's largest run is built, frames keep coming and the app's work per frame stays within 50 ms", async () => {
  // The slowest build of `cargo bench -p stepwise_algorithms --bench bounds`: 861,715 steps.
  const expected = JSON.parse(stepwise("run", "--link", "#color.chart_colors?n=50&primaries=long-persistence&gamut=desaturate", "--step", "0")).total_steps;
  const long = await open(context, `${base}?nosw#color.chart_colors?n=50&primaries=long-persistence&gamut=desaturate`);
  const result = await long.evaluate(async () => {
    const gaps = [];
    const work = [];
    let last = performance.now();
    let lastFrame = window.stepwise.frame_count();
    window.stepwise.take_slowest_frame_ms();
    let sawBuilding = window.stepwise.is_building();
    const start = performance.now();
    await new Promise((resolve) => {
      function tick(now) {
        const frame = window.stepwise.frame_count();
        const building = window.stepwise.is_building();
        if (frame !== lastFrame) {
          work.push(window.stepwise.take_slowest_frame_ms());
          gaps.push(now - last);
          last = now;
          lastFrame = frame;
        }
        sawBuilding ||= building;
        if (!building || now - start > 60000) resolve(); else requestAnimationFrame(tick);
      }
      requestAnimationFrame(tick);
    });
    return { gaps, work, sawBuilding, ms: performance.now() - start, total: window.stepwise.total_steps(), building: window.stepwise.is_building() };
  });
  await long.screenshot({ path: join(shots, "web-long-run.png") });
  assert(long.errors.length === 0, `console errors: ${long.errors.join("; ")}`);
  await long.close();
  // Headless Chromium paints with a software GPU here, about 70-80 ms a frame for any page state;
  // the app's own work per frame (building included) is what a slow build could stretch, and the
  // gaps between frames show that the page never froze.
  const slowestWork = Math.max(...result.work);
  const slowestGap = Math.max(...result.gaps);
  const shown = (list) => list.map((g) => g.toFixed(0)).join(" ");
  assert(result.sawBuilding, "the run was complete before the first frame: nothing was built in slices");
  assert(!result.building, "the run was still building after 60 s");
  assert(result.total === expected, `the page built ${result.total} steps, the CLI ${expected}`);
  assert(slowestWork <= 50, `the app's work took ${slowestWork.toFixed(1)} ms in a frame (${shown(result.work)})`);
  assert(slowestGap <= 250, `${slowestGap.toFixed(0)} ms between two frames (${shown(result.gaps)})`);
  return `${result.total} steps built in ${result.ms.toFixed(0)} ms over ${result.gaps.length} frames; app work per frame at most ${slowestWork.toFixed(1)} ms, frames at most ${slowestGap.toFixed(0)} ms apart`;
});

await check("a forced panic shows the crash page with the panic text and named frames", async () => {
  const crashing = await open(context, `${base}?nosw#line.bresenham?from=0,0&to=11,4&step=3`);
  await crashing.evaluate(() => window.stepwise.force_panic("forced test panic 4711"));
  await crashing.waitForFunction(() => !document.getElementById("crash").classList.contains("hidden"), null, { timeout: 10000 });
  const message = await crashing.evaluate(() => document.getElementById("crash_message").textContent);
  assert(message.includes("forced test panic 4711"), `crash message: ${message}`);
  // The symbol map names the frames of the stripped module.
  await crashing.waitForFunction(() => /panic_next_frame|StepwiseApp|eframe/.test(document.getElementById("crash_details").textContent), null, { timeout: 10000 })
    .catch(() => {});
  const details = await crashing.evaluate(() => document.getElementById("crash_details").textContent);
  await crashing.screenshot({ path: join(shots, "web-crash.png") });
  await crashing.close();
  const named = /stepwise_app|eframe|core::panicking/.test(details);
  assert(named, `the crash's stack has no named frames: ${details.slice(0, 300)}`);
  return `message "${message.slice(0, 60)}"`;
});

await check("a new build on the server is noticed by a page opened from the offline cache", async () => {
  // Two builds, one after the other: the second differs from the first by its build id.
  const dist = process.env.STEPWISE_DIST;
  assert(dist && existsSync(join(dist, "version.txt")), "STEPWISE_DIST must name the built site");
  const oldId = readFileSync(join(dist, "version.txt"), "utf8").trim();
  const newId = `${oldId.slice(0, 8)}00000001`;
  const second = mkdtempSync(join(tmpdir(), "stepwise-build-"));
  cpSync(dist, second, { recursive: true });
  for (const file of ["index.html", "sw.js", "version.txt"]) {
    writeFileSync(join(second, file), readFileSync(join(second, file), "utf8").replaceAll(oldId, newId));
  }
  let served = dist;
  const types = { html: "text/html", js: "text/javascript", wasm: "application/wasm", json: "application/json", png: "image/png", txt: "text/plain" };
  const server = createServer((request, response) => {
    const path = new URL(request.url, "http://x").pathname.replace(/^\/$/, "/index.html");
    const file = join(served, path);
    if (path.includes("..") || !existsSync(file)) { response.writeHead(404); response.end(); return; }
    response.writeHead(200, { "Content-Type": types[path.split(".").pop()] ?? "application/octet-stream", "Cache-Control": "no-cache" });
    response.end(readFileSync(file));
  });
  await new Promise((resolve) => server.listen(0, "127.0.0.1", resolve));
  const url = `http://127.0.0.1:${server.address().port}/#circle.midpoint?center=0,0&r=8&variant=float&step=5`;
  const versions = await browser.newContext({ viewport: { width: 1280, height: 800 } });
  try {
    const first = await open(versions, url);
    await first.evaluate(async () => { await navigator.serviceWorker.ready; });
    await first.reload();
    await first.waitForFunction(() => navigator.serviceWorker.controller !== null, null, { timeout: 15000 });
    assert(!(await first.isVisible("#update")), "the banner shows while the build is current");
    served = second; // the new build is deployed
    await first.reload();
    await first.waitForFunction(() => window.stepwise && window.stepwise.frame_count() > 0, null, { timeout: 30000 });
    const cachedBuild = await first.evaluate(() => window.stepwiseBuild);
    assert(cachedBuild === oldId, `the page came from the cache with build ${cachedBuild}`);
    await first.waitForSelector("#update:not(.hidden)", { timeout: 10000 });
    const banner = await first.textContent("#update");
    assert(/new version/i.test(banner), `banner: ${banner}`);
    await first.screenshot({ path: join(shots, "web-new-version.png") });
    await Promise.all([first.waitForNavigation({ timeout: 30000 }), first.click("#update_reload")]);
    await first.waitForFunction(() => window.stepwise && window.stepwise.frame_count() > 0, null, { timeout: 30000 });
    const reloadedBuild = await first.evaluate(() => window.stepwiseBuild);
    assert(reloadedBuild === newId, `after reload the page runs build ${reloadedBuild}, not ${newId}`);
    assert(!(await first.isVisible("#update")), "the banner still shows after the update");
    return `build ${oldId} from the cache, banner shown, reload runs ${newId}`;
  } finally {
    await versions.close();
    server.close();
    rmSync(second, { recursive: true, force: true });
  }
});

await browser.close();
console.log(`${passed} passed, ${failed} failed`);
process.exit(failed === 0 ? 0 : 1);
