// viewer.html in a real browser: headless Debian Chromium, driven by playwright-core.
//   node viewer-test.mjs RUN_DIR SCREENSHOT
// Loads RUN_DIR/viewer.html from file://, moves the time slider to several times and checks that
// the robot positions the page exposes match RUN_DIR/trajectory.csv within 0.1 m; checks that
// play advances time and pause stops it; fails on any console error, page error or request that
// leaves the file (the page must need no network); saves a screenshot. Exit 0 passed, 1 failed.

import fs from "node:fs";
import os from "node:os";
import path from "node:path";
import { pathToFileURL } from "node:url";
import { chromium } from "playwright-core";

const TOLERANCE = 0.1; // [m]
const CHROMIUM = process.env.FORAGE_CHROMIUM || "/usr/bin/chromium";
const [runDir, screenshot] = process.argv.slice(2);
if (!runDir || !screenshot) {
  console.error("usage: node viewer-test.mjs RUN_DIR SCREENSHOT");
  process.exit(2);
}

/** trajectory.csv as robot name -> samples [{t, x, y, yaw}], in file order. */
function readTrajectory(file) {
  const lines = fs.readFileSync(file, "utf8").trimEnd().split("\n");
  const header = lines[0].split(",");
  const col = Object.fromEntries(["robot", "t", "x", "y", "yaw"].map((c) => [c, header.indexOf(c)]));
  const robots = new Map();
  for (const line of lines.slice(1)) {
    const f = line.split(",");
    const name = f[col.robot];
    if (!robots.has(name)) robots.set(name, []);
    robots.get(name).push({ t: Number(f[col.t]), x: Number(f[col.x]), y: Number(f[col.y]), yaw: Number(f[col.yaw]) });
  }
  return robots;
}

/**
 * Where the CSV puts a robot at time t: at a sample's time, that sample; between two samples
 * (a robot whose rows are sparser than the slider's times), on the line between them; after its
 * last, where it ended.
 */
function expectedAt(samples, t) {
  if (t <= samples[0].t) return samples[0];
  for (let k = 1; k < samples.length; ++k) {
    const a = samples[k - 1], b = samples[k];
    if (t > b.t + 1e-9) continue;
    if (Math.abs(t - b.t) <= 1e-9) return b;
    const f = (t - a.t) / (b.t - a.t);
    const turn = Math.atan2(Math.sin(b.yaw - a.yaw), Math.cos(b.yaw - a.yaw));
    return { t, x: a.x + f * (b.x - a.x), y: a.y + f * (b.y - a.y), yaw: a.yaw + f * turn };
  }
  return samples[samples.length - 1];
}

const angleGap = (a, b) => Math.abs(Math.atan2(Math.sin(a - b), Math.cos(a - b)));

/** scans.csv (a lidar run's) as robot name -> [{t, x, y, yaw, ranges}], or null without one. */
function readScans(file) {
  if (!fs.existsSync(file)) return null;
  const scans = new Map();
  for (const line of fs.readFileSync(file, "utf8").trimEnd().split("\n").slice(1)) {
    const [name, t, x, y, yaw, ranges] = line.split(",");
    if (!scans.has(name)) scans.set(name, []);
    scans.get(name).push({ t: Number(t), x: Number(x), y: Number(y), yaw: Number(yaw),
                           ranges: ranges.split(" ").map(Number) });
  }
  return scans;
}
// The sensor run-viewer-test gives the lidar run: 360 rays over 4.71 rad, centred on the heading.
const FOV = 4.71, RAYS = 360;

async function main() {
  const robots = readTrajectory(path.join(runDir, "trajectory.csv"));
  const failures = [];
  const consoleErrors = [];
  const foreignRequests = [];
  const profile = fs.mkdtempSync(path.join(os.tmpdir(), "forage-chromium-"));
  let context;
  try {
    context = await chromium.launchPersistentContext(profile, {
      executablePath: CHROMIUM,
      headless: true,
      args: ["--headless", "--no-sandbox", "--disable-gpu", "--disable-quic", "--no-first-run",
             "--disable-background-networking", "--disable-component-update", "--disable-sync"],
      viewport: { width: 1200, height: 900 },
    });
    const page = context.pages()[0] ?? (await context.newPage());
    page.on("console", (m) => { if (m.type() === "error") consoleErrors.push(m.text()); });
    page.on("pageerror", (e) => consoleErrors.push(`page error: ${e.message}`));
    page.on("request", (r) => {
      const url = r.url();
      if (!url.startsWith("file:") && !url.startsWith("data:")) foreignRequests.push(url);
    });
    await page.goto(pathToFileURL(path.resolve(runDir, "viewer.html")).href, { waitUntil: "load" });
    await page.waitForFunction(() => window.forageViewer !== undefined, null, { timeout: 10000 });

    const duration = await page.evaluate(() => window.forageViewer.duration);
    const longest = [...robots.values()].reduce((a, b) => (b.length > a.length ? b : a));
    const last = longest[longest.length - 1].t;
    if (Math.abs(duration - last) > 1e-6) failures.push(`duration ${duration} s, the CSV ends at ${last} s`);

    // Sample times spread over the run (one where some robots have already ended, at the end).
    const times = [0, 0.13, 0.3, 0.5, 0.71, 0.88, 1].map((f) => longest[Math.round(f * (longest.length - 1))].t);
    let worst = 0;
    let checked = 0;
    for (const t of times) {
      await page.locator("#time").fill(String(t));
      const shown = await page.evaluate(() => ({
        t: window.forageViewer.time(),
        robots: window.forageViewer.robotPositions(),
        readout: document.getElementById("readout").textContent,
      }));
      if (Math.abs(shown.t - t) > 1e-6) failures.push(`slider at ${t} s: the viewer is at ${shown.t} s`);
      if (!shown.readout.includes(`t = ${t.toFixed(2)} s`)) failures.push(`slider at ${t} s: readout '${shown.readout}'`);
      const parts = [];
      for (const [name, samples] of robots) {
        const want = expectedAt(samples, t);
        const got = shown.robots.find((r) => r.name === name);
        if (!got) {
          failures.push(`t = ${t} s: no robot '${name}' in robotPositions()`);
          continue;
        }
        const error = Math.hypot(got.x - want.x, got.y - want.y);
        worst = Math.max(worst, error);
        checked += 1;
        if (!(error <= TOLERANCE)) {
          failures.push(`t = ${t} s, ${name}: viewer (${got.x}, ${got.y}), trajectory.csv (${want.x}, ${want.y}), ` +
                        `${error.toFixed(4)} m apart`);
        }
        if (!(angleGap(got.yaw, want.yaw) <= 0.01)) {
          failures.push(`t = ${t} s, ${name}: viewer yaw ${got.yaw}, trajectory.csv ${want.yaw}`);
        }
        parts.push(`${name} ${error.toExponential(1)} m`);
      }
      console.log(`t = ${t.toFixed(2).padStart(7)} s: ${parts.join(", ")}`);
    }
    if (checked === 0) failures.push("no robot position was checked");

    // Play moves time forwards; pause stops it.
    await page.locator("#time").fill("0");
    await page.locator("#speed").selectOption("10");
    await page.locator("#play").click();
    await page.waitForTimeout(800);
    await page.locator("#play").click();
    const paused = await page.evaluate(() => window.forageViewer.time());
    await page.waitForTimeout(300);
    const later = await page.evaluate(() => ({ t: window.forageViewer.time(), playing: window.forageViewer.playing() }));
    if (!(paused > 0)) failures.push("play did not move time forwards");
    if (later.playing || later.t !== paused) failures.push("pause did not stop time");
    console.log(`play: ${paused.toFixed(2)} s after 0.8 s at 10x, then paused`);

    // Under the lidar: a click on a robot's legend row selects it, and the page draws its latest
    // scan, each return where scans.csv puts it.
    const scans = readScans(path.join(runDir, "scans.csv"));
    const names = [...robots.keys()];
    if (scans !== null) {
      let shownScans = 0;
      for (const index of [1, 0]) {
        await page.locator("#legend div").nth(index).click();
        const selected = await page.evaluate(() => window.forageViewer.selected());
        if (selected !== index) failures.push(`a click on legend row ${index} selected robot ${selected}`);
        const mine = scans.get(names[index]);
        if (!mine) { failures.push(`no scans of ${names[index]} in scans.csv`); continue; }
        for (const f of [0, 0.4, 1]) {
          const want = mine[Math.round(f * (mine.length - 1))];
          await page.locator("#time").fill(String(want.t));
          const got = await page.evaluate(() => window.forageViewer.scan());
          if (got === null) { failures.push(`${names[index]} at ${want.t} s: no scan drawn`); continue; }
          if (Math.abs(got.t - want.t) > 1e-6) failures.push(`${names[index]} at ${want.t} s: the scan of ${got.t} s`);
          const returns = want.ranges.filter((r, k) => k % (RAYS / 180) === 0 && Number.isFinite(r) && r > 0).length;
          if (got.hits.length !== returns) failures.push(`${names[index]} at ${want.t} s: ${got.hits.length} returns drawn, ${returns} in scans.csv`);
          for (const [k, x, y] of got.hits) {
            const a = want.yaw - FOV / 2 + (FOV / (RAYS - 1)) * k;
            const ex = want.x + want.ranges[k] * Math.cos(a), ey = want.y + want.ranges[k] * Math.sin(a);
            if (!(Math.hypot(x - ex, y - ey) <= 0.02)) {
              failures.push(`${names[index]} at ${want.t} s, ray ${k}: drawn at (${x}, ${y}), scans.csv (${ex}, ${ey})`);
              break;
            }
          }
          shownScans += 1;
        }
      }
      console.log(`scans: ${shownScans} checked against scans.csv`);
    } else if ((await page.evaluate(() => window.forageViewer.scan())) !== null) {
      failures.push("an omni run's page draws a scan");
    }

    await page.locator("#time").fill(String(times[3]));
    await page.screenshot({ path: screenshot });
    console.log(`screenshot: ${screenshot}`);
    console.log(`largest position error: ${worst.toExponential(2)} m over ${checked} checks (tolerance ${TOLERANCE} m)`);
  } finally {
    if (context) await context.close();
    fs.rmSync(profile, { recursive: true, force: true });
  }

  for (const e of consoleErrors) failures.push(`console: ${e}`);
  for (const u of foreignRequests) failures.push(`request outside the file: ${u}`);
  if (failures.length > 0) {
    for (const f of failures) console.log(`FAILED: ${f}`);
    process.exit(1);
  }
  console.log("viewer.html: passed");
}

main().catch((e) => {
  console.log(`FAILED: ${e.stack || e}`);
  process.exit(1);
});
