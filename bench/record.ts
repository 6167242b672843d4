// Recording benchmark: the time to record one lap at 720p, 30 fps (speed 1: a 12 s lap, 360
// frames) in headless Chromium, from the click on Record to the download, against the lap's
// own duration (target: faster than real time where WebCodecs encodes). Each format the
// browser offers, RUNS times. Prints a table and writes bench/results/record.json.
//
//   npm run bench:record

import type { Page } from "playwright-core";
import { LAP_SECONDS } from "../src/render/time/pacing.ts";
import { launchChromium } from "../tests/browser/support/browser.ts";
import { buildApp, serve } from "../tests/browser/support/server.ts";
import { writeResults } from "./results.ts";

const VIEWPORT = { width: 1280, height: 800 };
const SEED = "bench-loop-42";
const RUNS = Number(process.env.RECORD_RUNS ?? 5);
const SPEED = 1;
const FPS = 30;
const FORMATS = (process.env.RECORD_FORMATS ?? "WebM,MP4,GIF").split(",");

const round = (v: number) => Math.round(v * 100) / 100;
const median = (values: number[]) => [...values].sort((a, b) => a - b)[Math.floor(values.length / 2)];
const started = performance.now();
const progress = (what: string) => console.error(`[${((performance.now() - started) / 1000).toFixed(1)} s] ${what}`);

async function recordOnce(page: Page, label: string): Promise<{ seconds: number; bytes: number }> {
  const t0 = performance.now();
  const [file] = await Promise.all([
    page.waitForEvent("download", { timeout: 600_000 }),
    page.getByRole("button", { name: label, exact: true }).click(),
  ]);
  const seconds = (performance.now() - t0) / 1000;
  const stream = await file.createReadStream();
  let bytes = 0;
  for await (const chunk of stream) bytes += (chunk as Buffer).length;
  // The dialog closes just after the download starts; the next run waits for it.
  await page.getByRole("dialog").waitFor({ state: "detached" });
  return { seconds, bytes };
}

async function main(): Promise<void> {
  await buildApp();
  progress("built");
  const served = await serve();
  const browser = await launchChromium();
  try {
    const context = await browser.newContext({ viewport: VIEWPORT, acceptDownloads: true });
    const page = await context.newPage();
    await page.goto(`${served.url}?seed=${SEED}`);
    await page.locator(".lil-gui.lil-root").waitFor({ timeout: 120_000 });
    const speed = page.locator(".lil-gui .lil-controller", { hasText: "speed" }).locator("input").first();
    await speed.fill(String(SPEED));
    await speed.press("Enter");
    await page.locator(".lil-gui .lil-title", { hasText: /^Record$/ }).click();
    // The folder asks the encoder what it offers when it first opens.
    await page.waitForSelector(".lil-gui [data-record-formats]", { state: "attached", timeout: 120_000 });
    const field = (label: string) => page.locator(".lil-gui .lil-controller", { hasText: label }).locator("select");
    await field("size").selectOption({ label: "720p (1280 × 720)" });
    await field("frame rate").selectOption({ label: `${FPS} fps` });
    const offered = (await page.locator(".lil-gui [data-record-formats]").getAttribute("data-record-formats")) ?? "";
    const lapSeconds = LAP_SECONDS / SPEED;
    const rows = [];
    for (const format of FORMATS) {
      if (!offered.split(" ").includes(format.toLowerCase())) {
        rows.push({ format, offered: false });
        progress(`${format}: not offered by this browser`);
        continue;
      }
      const runs = [];
      for (let k = 0; k < RUNS; k++) {
        runs.push(await recordOnce(page, `Record ${format}`));
        progress(`${format} run ${k + 1}: ${runs[k].seconds.toFixed(2)} s, ${runs[k].bytes} bytes`);
      }
      const seconds = runs.map((r) => round(r.seconds));
      const m = median(seconds);
      rows.push({
        format,
        offered: true,
        seconds,
        medianSeconds: m,
        bytes: median(runs.map((r) => r.bytes)),
        realTimeFactor: round(lapSeconds / m),
        fasterThanRealTime: m < lapSeconds,
      });
    }
    const toast = await page.locator("#toast").textContent();
    const report = {
      date: new Date().toISOString(),
      browser: `Chromium ${browser.version()} (headless, --disable-gpu)`,
      what: "click on Record to download: one lap drawn off screen from t, encoded and muxed (GIF: at most 640 px wide and 30 fps)",
      size: "720p (1280 × 720)",
      fps: FPS,
      lapSeconds,
      frames: Math.round(lapSeconds * FPS),
      runs: RUNS,
      lastMessage: toast,
      rows,
    };
    console.log(`\nRecord benchmark, ${report.browser}: one ${lapSeconds} s lap at 720p, ${FPS} fps\n`);
    console.log("format | median    | runs (s)                       | × real time | size");
    console.log("-------|-----------|--------------------------------|-------------|------");
    for (const r of rows) {
      if (!("seconds" in r)) console.log(`${r.format.padEnd(6)} | not offered`);
      else
        console.log(
          `${r.format.padEnd(6)} | ${r.medianSeconds!.toFixed(2).padStart(7)} s | ${r.seconds!.join(", ").padEnd(30)} | ${r.realTimeFactor!.toFixed(2).padStart(11)} | ${r.bytes} B`,
        );
    }
    writeResults("record", report);
  } finally {
    await browser.close();
    await served.close();
  }
}

await main();
