// Render benchmark: frame time of a full redraw (contour, trail, arrows, plots) of the
// production build in headless Chromium at 1920×1080, devicePixelRatio 2, and the time from
// navigation to the first drawn frame; then what a hand gets through the real input path
// (interaction.ts): drag accuracy, a morph's frame rate, a drag frame from the pointer event to
// its pixels. Prints tables and writes bench/results/render.json. It builds into BROWSER_DIST
// when that is set (tests/browser/support/server.ts), else dist/.
//
//   npm run bench:render

import { launchChromium } from "../tests/browser/support/browser.ts";
import { buildApp, serve } from "../tests/browser/support/server.ts";
import { writeResults } from "./results.ts";
import { dragAccuracy, morphRate, pointerDrag, type Size } from "./interaction.ts";

const VIEWPORT = { width: 1920, height: 1080 };
const DPR = 2;
const SEED = "bench-loop-42";
const CASES = [
  { n: 5, target: 4 },
  { n: 100, target: 4 },
  { n: 10_000, target: 16 },
];
const WARM_FRAMES = 60;
const COLD_FRAMES = 3;
const FIRST_FRAME_RUNS = 5;
const FIRST_FRAME_TARGET = 300;
/** Edit mode: a frame of a via-point drag (store step, incremental rebuild, redraw). */
const DRAG_CASES = [
  { n: 5, targetMs: 8 },
  { n: 100, targetMs: 8 },
  { n: 10_000, targetMs: null },
];
const DRAG_FRAMES = 60;
/** Through the real input path (interaction.ts): a laptop's screen, and the size above. */
const INTERACTION_SIZES: Size[] = [
  { label: "1366×768 @1", viewport: { width: 1366, height: 768 }, dpr: 1 },
  { label: "1920×1080 @2", viewport: VIEWPORT, dpr: DPR },
];
const MORPH_CASES = [300, 1000];
const POINTER_DRAG_CASES = [
  { n: 1000, targetMs: 50 },
  { n: 10_000, targetMs: null },
];

interface Hooks {
  snapshot(): { frames: number };
  benchmark(count: number, cold: boolean): number[];
  configure(patch: Record<string, unknown>): void;
  dragBenchmark(count: number, index: number): number[];
}

function stats(times: number[]): { median: number; p95: number; max: number } {
  const sorted = [...times].sort((a, b) => a - b);
  const at = (q: number) => sorted[Math.min(sorted.length - 1, Math.floor(q * sorted.length))];
  return { median: at(0.5), p95: at(0.95), max: sorted[sorted.length - 1] };
}

const round = (v: number) => Math.round(v * 100) / 100;

const started = performance.now();
const progress = (what: string) => console.error(`[${((performance.now() - started) / 1000).toFixed(1)} s] ${what}`);

async function main(): Promise<void> {
  await buildApp();
  progress("built");
  const served = await serve();
  const browser = await launchChromium();
  try {
    const rows = [];
    for (const { n, target } of CASES) {
      const context = await browser.newContext({ viewport: VIEWPORT, deviceScaleFactor: DPR });
      const page = await context.newPage();
      progress(`n = ${n}: loading`);
      await page.goto(`${served.url}?seed=${SEED}&n=${n}`);
      await page.waitForFunction(
        () => {
          const hooks = (window as unknown as { quinticLoops?: Hooks }).quinticLoops;
          return hooks !== undefined && hooks.snapshot().frames > 0;
        },
        undefined,
        { timeout: 120_000 },
      );
      progress(`n = ${n}: first frame drawn`);
      const result = await page.evaluate(
        ({ warm, cold }) => {
          const hooks = (window as unknown as { quinticLoops: Hooks }).quinticLoops;
          hooks.configure({ playing: false, mode: "trail", velocity: true, acceleration: true });
          hooks.benchmark(10, false); // warm-up: JIT, layers, polyline cache
          return { warm: hooks.benchmark(warm, false), cold: hooks.benchmark(cold, true) };
        },
        { warm: WARM_FRAMES, cold: COLD_FRAMES },
      );
      const penResult = await page.evaluate(
        ({ warm }) => {
          const hooks = (window as unknown as { quinticLoops: Hooks }).quinticLoops;
          hooks.configure({ mode: "pen" });
          hooks.benchmark(10, false);
          return hooks.benchmark(warm, false);
        },
        { warm: WARM_FRAMES },
      );
      const warm = stats(result.warm),
        cold = stats(result.cold),
        pen = stats(penResult);
      rows.push({
        viaPoints: n,
        targetMs: target,
        frameMs: { median: round(warm.median), p95: round(warm.p95), max: round(warm.max) },
        penFrameMs: { median: round(pen.median), p95: round(pen.p95) },
        uncachedFrameMs: { median: round(cold.median), max: round(cold.max) },
        meetsTarget: warm.p95 <= target,
      });
      console.log(`n = ${n}: ${JSON.stringify(rows[rows.length - 1])}`);
      await context.close();
    }

    const dragRows = [];
    for (const { n, targetMs } of DRAG_CASES) {
      const context = await browser.newContext({ viewport: VIEWPORT, deviceScaleFactor: DPR });
      const page = await context.newPage();
      await page.goto(`${served.url}?seed=${SEED}&n=${n}`);
      await page.waitForFunction(
        () => ((window as unknown as { quinticLoops?: Hooks }).quinticLoops?.snapshot().frames ?? 0) > 0,
        undefined,
        { timeout: 120_000 },
      );
      const times = await page.evaluate(
        ({ frames, index }) => {
          const hooks = (window as unknown as { quinticLoops: Hooks }).quinticLoops;
          hooks.configure({ playing: false, mode: "trail" });
          hooks.dragBenchmark(5, index); // warm-up
          return hooks.dragBenchmark(frames, index);
        },
        { frames: DRAG_FRAMES, index: Math.floor(n / 2) },
      );
      const drag = stats(times);
      dragRows.push({
        viaPoints: n,
        targetMs,
        dragFrameMs: { median: round(drag.median), p95: round(drag.p95), max: round(drag.max) },
        meetsTarget: targetMs === null ? null : drag.median <= targetMs,
      });
      progress(`drag, n = ${n}: ${JSON.stringify(dragRows[dragRows.length - 1])}`);
      await context.close();
    }

    const accuracy = await dragAccuracy(browser, served.url);
    progress(`drag accuracy: ${JSON.stringify(accuracy)}`);
    const morphRows = [];
    const pointerDragRows = [];
    for (const size of INTERACTION_SIZES) {
      for (const n of MORPH_CASES) {
        morphRows.push(await morphRate(browser, served.url, size, n));
        progress(`morph, ${JSON.stringify(morphRows[morphRows.length - 1])}`);
      }
      for (const { n, targetMs } of POINTER_DRAG_CASES) {
        pointerDragRows.push(await pointerDrag(browser, served.url, size, n, targetMs));
        progress(`pointer drag, ${JSON.stringify(pointerDragRows[pointerDragRows.length - 1])}`);
      }
    }

    const firstFrames: number[] = [];
    for (let k = 0; k < FIRST_FRAME_RUNS; k++) {
      const context = await browser.newContext({ viewport: VIEWPORT, deviceScaleFactor: DPR });
      const page = await context.newPage();
      await page.goto(`${served.url}?seed=${SEED}`);
      await page.waitForFunction(() => performance.getEntriesByName("quintic:first-frame").length > 0);
      const ms = await page.evaluate(() => performance.getEntriesByName("quintic:first-frame")[0].startTime);
      firstFrames.push(ms);
      await context.close();
    }
    const first = stats(firstFrames);

    const report = {
      date: new Date().toISOString(),
      browser: `Chromium ${browser.version()} (headless, --disable-gpu)`,
      viewport: { ...VIEWPORT, devicePixelRatio: DPR },
      frame:
        "full redraw: canvas (contour, fading trail, via points, random points, tracing point, velocity and acceleration arrows) and plots, flushed to pixels",
      rows,
      drag: "a frame of a via-point drag in edit mode: the store step, the incremental rebuild of the touched segments, random points, scene and a full redraw, flushed to pixels",
      dragRows,
      dragAccuracy: {
        what: "seed tidal-orbit-84 at 1366×768, paused, the real mouse: via point 2's velocity square dragged straight down in 2 px steps, and via point 3 dragged 450 px in 15 px steps; the largest distance between the grabbed mark and the cursor (px, and world units), the largest distance of vy from the value the cursor's travel means (units of v), and how far vx moved",
        ...accuracy,
      },
      morph:
        "a 3 s morph (M) of a playing loop: animation frames a second from its first frame to its last, the longest frame and task, and the morph frames shown; baselineFps is the same page playing before it",
      morphRows,
      pointerDrag:
        "a via point dragged with the real mouse in edit mode: from each pointermove event to its frame's pixels (input handling, store step, incremental rebuild, redraw, and a pixel read of every layer), without the wait for the animation frame",
      pointerDragRows,
      firstFrameMs: {
        median: round(first.median),
        max: round(first.max),
        targetMs: FIRST_FRAME_TARGET,
        meetsTarget: first.median <= FIRST_FRAME_TARGET,
      },
    };

    console.log(`\nRender benchmark, ${report.browser}, ${VIEWPORT.width}×${VIEWPORT.height} @ dpr ${DPR}\n`);
    console.log("via points | frame median | frame p95 | pen p95 | uncached median | target | ok");
    console.log("-----------|--------------|-----------|---------|-----------------|--------|---");
    for (const r of rows) {
      console.log(
        `${String(r.viaPoints).padStart(10)} | ${r.frameMs.median.toFixed(2).padStart(9)} ms | ${r.frameMs.p95.toFixed(2).padStart(6)} ms | ${r.penFrameMs.p95.toFixed(2).padStart(4)} ms | ${r.uncachedFrameMs.median.toFixed(2).padStart(12)} ms | ${String(r.targetMs).padStart(3)} ms | ${r.meetsTarget ? "yes" : "NO"}`,
      );
    }
    console.log("\nvia points | drag frame median | p95     | target");
    console.log("-----------|-------------------|---------|-------");
    for (const r of dragRows) {
      console.log(
        `${String(r.viaPoints).padStart(10)} | ${r.dragFrameMs.median.toFixed(2).padStart(14)} ms | ${r.dragFrameMs.p95.toFixed(2).padStart(4)} ms | ${r.targetMs === null ? "interactive" : `${r.targetMs} ms ${r.meetsTarget ? "yes" : "NO"}`}`,
      );
    }
    const h = accuracy.handle,
      p = accuracy.point;
    console.log(
      `\ndrag accuracy (${accuracy.seed}): velocity square ${h.steps} × ${h.stepPx} px down: off the cursor ≤ ${h.maxPx} px (${h.maxWorld} world units), vy off the cursor's travel ≤ ${h.maxUnitsOfV} units of v, vx moved ${h.vxChange}; via point ${p.steps} × ${p.stepPx} px: off the cursor ≤ ${p.maxPx} px (${p.maxWorld} world units)`,
    );
    console.log(
      "\nmorph (3 s)     | via points | fps   | baseline fps | frame p95 | longest frame | morph frames | ≥ 30 fps",
    );
    console.log(
      "----------------|------------|-------|--------------|-----------|---------------|--------------|---------",
    );
    for (const r of morphRows) {
      console.log(
        `${r.viewport.padEnd(15)} | ${String(r.viaPoints).padStart(10)} | ${r.fps.toFixed(1).padStart(5)} | ${r.baselineFps.toFixed(1).padStart(12)} | ${r.frameMs.p95.toFixed(1).padStart(6)} ms | ${r.frameMs.max.toFixed(1).padStart(10)} ms | ${String(r.morphFramesShown).padStart(12)} | ${r.meetsTarget ? "yes" : "NO"}`,
      );
    }
    console.log("\npointer drag    | via points | frame median | p95      | max      | target");
    console.log("----------------|------------|--------------|----------|----------|-------");
    for (const r of pointerDragRows) {
      console.log(
        `${r.viewport.padEnd(15)} | ${String(r.viaPoints).padStart(10)} | ${r.dragFrameMs.median.toFixed(1).padStart(9)} ms | ${r.dragFrameMs.p95.toFixed(1).padStart(5)} ms | ${r.dragFrameMs.max.toFixed(1).padStart(5)} ms | ${r.targetMs === null ? "reported" : `${r.targetMs} ms ${r.meetsTarget ? "yes" : "NO"}`}`,
      );
    }
    console.log(
      `\nfirst frame after navigation: median ${report.firstFrameMs.median} ms, max ${report.firstFrameMs.max} ms (target ${FIRST_FRAME_TARGET} ms) ${report.firstFrameMs.meetsTarget ? "ok" : "NOT MET"}\n`,
    );

    writeResults("render", report);
  } finally {
    await browser.close();
    await served.close();
  }
}

await main();
