// Responsiveness of the production build in headless Chromium at 1280×800: main-thread long tasks
// (PerformanceObserver "longtask", over 50 ms) from navigation to the first frame and while the
// loop regenerates (a new seed, key N), for n = 5, 1 000 and 10 000 with r = 100 000; and the
// latency from an input to the next frame while a regeneration at n = 10 000 runs in the worker
// (Event Timing: a keydown's duration runs from the key to the next paint after its handlers).
// Prints a table and writes bench/results/responsiveness.json.
//
//   npm run bench:responsiveness

import type { Page } from "playwright-core";
import { launchChromium } from "../tests/browser/support/browser.ts";
import { buildApp, buildWidget, serve } from "../tests/browser/support/server.ts";
import { writeResults } from "./results.ts";

const CASES = [5, 1000, 10_000];
const RANDOM_POINTS = 100_000;
const RUNS = 3;
const LONG_TASK_TARGET_MS = 50;
const INPUT_TARGET_MS = 50;
const INPUTS = 8;

interface Recorded {
  longTasks: { start: number; duration: number }[];
  events: { name: string; start: number; duration: number }[];
  firstFrame: number;
}

/** Installed before the page's scripts: every long task and every slow-ish input, from the start. */
function watch(): void {
  const w = window as unknown as { __bench: Recorded };
  w.__bench = { longTasks: [], events: [], firstFrame: NaN };
  new PerformanceObserver((list) => {
    for (const e of list.getEntries()) w.__bench.longTasks.push({ start: e.startTime, duration: e.duration });
  }).observe({ type: "longtask", buffered: true });
  new PerformanceObserver((list) => {
    for (const e of list.getEntries())
      w.__bench.events.push({ name: e.name, start: e.startTime, duration: e.duration });
  }).observe({ type: "event", buffered: true, durationThreshold: 16 } as PerformanceObserverInit);
  new PerformanceObserver((list) => {
    for (const e of list.getEntries()) if (e.name === "quintic:first-frame") w.__bench.firstFrame = e.startTime;
  }).observe({ type: "mark", buffered: true });
}

const recorded = (page: Page) => page.evaluate(() => (window as unknown as { __bench: Recorded }).__bench);
const snapshot = (page: Page) =>
  page.evaluate(() =>
    (
      window as unknown as { quinticLoops: { snapshot(): { seed: string; pending: boolean; frames: number } } }
    ).quinticLoops.snapshot(),
  );

async function settled(page: Page, seedNot?: string): Promise<void> {
  await page.waitForFunction(
    (old) => {
      const s = (
        window as unknown as { quinticLoops?: { snapshot(): { seed: string; pending: boolean; frames: number } } }
      ).quinticLoops?.snapshot();
      return s !== undefined && s.frames > 0 && !s.pending && s.seed !== old;
    },
    seedNot ?? null,
    { timeout: 120_000 },
  );
}

const longest = (tasks: { duration: number }[]) => tasks.reduce((m, t) => Math.max(m, t.duration), 0);
const round = (v: number) => Math.round(v * 10) / 10;

async function main(): Promise<void> {
  await buildApp();
  await buildWidget();
  const served = await serve();
  const browser = await launchChromium();
  const rows = [];
  let latency: { inputs: number; worstMs: number; over16: number } | null = null;
  try {
    for (const n of CASES) {
      const load: number[] = [];
      const regen: number[] = [];
      const firstFrame: number[] = [];
      for (let run = 0; run < RUNS; run++) {
        const context = await browser.newContext({ viewport: { width: 1280, height: 800 } });
        await context.addInitScript(watch);
        const page = await context.newPage();
        await page.goto(`${served.url}?seed=responsive-${n}-${run}&n=${n}&r=${RANDOM_POINTS}`);
        await settled(page);
        await page.waitForTimeout(500);
        const start = await recorded(page);
        firstFrame.push(start.firstFrame);
        load.push(longest(start.longTasks.filter((t) => t.start <= start.firstFrame)));

        // Regenerate: key N rolls a new seed; the old loop stays drawn until the new one is in.
        const before = (await snapshot(page)).seed;
        const from = await page.evaluate(() => performance.now());
        await page.locator("#stage-moving").focus();
        await page.keyboard.press("n");
        if (n === 10_000 && run === 0) {
          // Inputs while the worker computes: each keydown's time to the next frame.
          for (let i = 0; i < INPUTS; i++) {
            await page.keyboard.press("ArrowRight");
            await page.waitForTimeout(40);
          }
          const pendingStill = (await snapshot(page)).pending;
          const events = (await recorded(page)).events.filter((e) => e.start >= from && e.name === "keydown");
          latency = {
            inputs: INPUTS,
            worstMs: longest(events),
            over16: events.length,
          };
          if (!pendingStill) console.error("note: the regeneration ended before the last input");
        }
        await settled(page, before);
        await page.waitForTimeout(500);
        const after = await recorded(page);
        regen.push(longest(after.longTasks.filter((t) => t.start >= from)));
        await context.close();
      }
      const worst = (xs: number[]) => round(Math.max(...xs));
      rows.push({
        viaPoints: n,
        randomPoints: RANDOM_POINTS,
        firstFrameMs: round([...firstFrame].sort((a, b) => a - b)[Math.floor(RUNS / 2)]),
        longestTaskToFirstFrameMs: worst(load),
        longestTaskRegeneratingMs: worst(regen),
      });
    }
  } finally {
    await browser.close();
    await served.close();
  }
  console.table(rows);
  console.log(
    latency
      ? `Input to next frame while n = 10 000 regenerates: worst ${round(latency.worstMs)} ms over ${latency.inputs} key presses (${latency.over16} took 16 ms or more; Event Timing reports no shorter ones)`
      : "no latency measured",
  );
  const misses = rows.filter(
    (r) => r.longestTaskToFirstFrameMs > LONG_TASK_TARGET_MS || r.longestTaskRegeneratingMs > LONG_TASK_TARGET_MS,
  );
  console.log(
    misses.length === 0 && latency !== null && latency.worstMs <= INPUT_TARGET_MS
      ? "Every target met."
      : `Targets: no task over ${LONG_TASK_TARGET_MS} ms, input latency ≤ ${INPUT_TARGET_MS} ms.`,
  );
  writeResults("responsiveness", {
    date: new Date().toISOString(),
    browser: "chromium (headless)",
    viewport: "1280x800",
    runs: RUNS,
    rows,
    latency,
  });
}

main().catch((error: unknown) => {
  console.error(error);
  process.exitCode = 1;
});
