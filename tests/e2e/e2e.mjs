// Browser end-to-end tests of the Stepwise web app, run by `cargo xtask test`:
//   node e2e.mjs http://127.0.0.1:PORT/
// Drives Debian's Chromium (never a downloaded browser) with playwright-core. Prints one line per
// check and a closing "N passed, N failed" line; exits non-zero when anything failed.

import { chromium } from "playwright-core";
import { PNG } from "pngjs";
import { mkdirSync, readFileSync } from "node:fs";
import { join } from "node:path";

const base = process.argv[2] ?? "http://127.0.0.1:8080/";
const shots = process.env.STEPWISE_SHOTS ?? "shots";
mkdirSync(shots, { recursive: true });

const FLAGS = [
  "--no-sandbox", "--disable-gpu", "--disable-quic", "--no-first-run",
  "--disable-background-networking", "--disable-component-update", "--disable-sync",
];

let passed = 0;
let failed = 0;
async function check(name, body) {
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
  return `${colours} colours, ${join(shots, "web.png")}`;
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

await check("exports download a PNG, an SVG and an animated GIF", async () => {
  const sizes = [];
  for (const [format, magic] of [["png", "\x89PNG"], ["svg", "<svg"], ["gif", "GIF89a"]]) {
    const download = page.waitForEvent("download", { timeout: 30000 });
    const message = await page.evaluate((f) => window.stepwise.export(f), format);
    const file = await download;
    const path = join(shots, file.suggestedFilename());
    await file.saveAs(path);
    const bytes = readFileSync(path);
    assert(bytes.subarray(0, magic.length).toString("latin1") === magic, `${format}: not a ${format} file`);
    assert(message.startsWith("Downloaded"), message);
    sizes.push(`${file.suggestedFilename()} ${bytes.length} B`);
  }
  return sizes.join(", ");
});

await check("every registered algorithm opens by link, steps, and logs no error", async () => {
  const ids = await page.evaluate(() => window.stepwise.algorithm_ids());
  assert(ids.length >= 8, `only ${ids.length} algorithms`);
  for (const id of ids) {
    const view = await open(context, `${base}?nosw#${id}`);
    await view.locator("canvas").focus();
    await view.keyboard.press("ArrowRight");
    await view.waitForFunction(() => window.stepwise.step_index() === 1, null, { timeout: 10000 });
    assert(new URL(view.url()).hash.startsWith(`#${id}?`), `${id}: address ${view.url()}`);
    assert(view.errors.length === 0, `${id}: ${view.errors.join("; ")}`);
    await view.close();
  }
  return ids.join(", ");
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

await browser.close();
console.log(`${passed} passed, ${failed} failed`);
process.exit(failed === 0 ? 0 : 1);
