// Gallery benchmark, on the production build in headless Chromium at 1920×1080, devicePixelRatio 2:
// - first paint: navigation start to the 24th tile drawn (the page's "gallery:first-page" mark);
// - with 240 tiles loaded, frame times (requestAnimationFrame deltas) and long tasks (> 50 ms,
//   PerformanceObserver) while the page scrolls down and up with the pointer over the tiles.
// Wall-clock figures swing with whatever else the machine runs, so each comes with the page's
// main-thread CPU time from a Chromium trace (thread time of its tasks), which does not.
// Prints a summary and writes bench/results/gallery.json.
//
//   npm run bench:gallery

import { cpus, loadavg } from "node:os";
import type { Browser, Page } from "playwright-core";
import { launchChromium } from "../tests/browser/support/browser.ts";
import { buildApp, serve } from "../tests/browser/support/server.ts";
import { writeResults } from "./results.ts";

const VIEWPORT = { width: 1920, height: 1080 };
const DPR = 2;
const FIRST_PAINT_RUNS = 5;
const FIRST_PAINT_TARGET_MS = 300;
const LONG_TASK_MS = 50;
const TILES = 240;
/** A loop big enough for the tile worker: first paint reported, no target. */
const HEAVY_N = 1000;

function stats(times: number[]): { median: number; p95: number; max: number } {
  const sorted = [...times].sort((a, b) => a - b);
  const at = (q: number) => sorted[Math.min(sorted.length - 1, Math.floor(q * sorted.length))];
  return { median: round(at(0.5)), p95: round(at(0.95)), max: round(sorted[sorted.length - 1]) };
}
const round = (v: number) => Math.round(v * 100) / 100;

const started = performance.now();
const progress = (what: string) => console.error(`[${((performance.now() - started) / 1000).toFixed(1)} s] ${what}`);

/** Records long tasks from the start of the page. */
function observeLongTasks(): void {
  const w = window as unknown as { __longTasks: { start: number; duration: number }[] };
  w.__longTasks = [];
  new PerformanceObserver((list) => {
    for (const entry of list.getEntries()) w.__longTasks.push({ start: entry.startTime, duration: entry.duration });
  }).observe({ type: "longtask", buffered: true });
}

interface TraceEvent {
  name: string;
  cat: string;
  ph: string;
  pid: number;
  tid: number;
  ts: number;
  tts?: number;
  dur?: number;
  tdur?: number;
  args?: { name?: string; data?: { documentLoaderURL?: string } };
}

/** The page's main thread: the renderer main thread that ran the most task time. */
function mainThread(events: TraceEvent[]): (e: TraceEvent) => boolean {
  const mains = new Set(
    events.filter((e) => e.ph === "M" && e.args?.name === "CrRendererMain").map((e) => `${e.pid}/${e.tid}`),
  );
  const busy = new Map<string, number>();
  for (const e of events)
    if (e.cat === "toplevel" && e.ph === "X" && mains.has(`${e.pid}/${e.tid}`))
      busy.set(`${e.pid}/${e.tid}`, (busy.get(`${e.pid}/${e.tid}`) ?? 0) + (e.tdur ?? 0));
  const [key] = [...busy].sort((a, b) => b[1] - a[1])[0] ?? [""];
  return (e) => `${e.pid}/${e.tid}` === key;
}

const TRACE_CATEGORIES = ["toplevel", "blink.user_timing"];

async function firstPaint(
  browser: Browser,
  url: string,
): Promise<{ firstPage: number; scriptStart: number; cpuMs: number }> {
  const context = await browser.newContext({ viewport: VIEWPORT, deviceScaleFactor: DPR });
  const page = await context.newPage();
  await browser.startTracing(page, { categories: TRACE_CATEGORIES });
  await page.goto(url);
  await page.waitForFunction(() => performance.getEntriesByName("gallery:first-page").length > 0, undefined, {
    timeout: 120_000,
  });
  const events = (JSON.parse((await browser.stopTracing()).toString()) as { traceEvents: TraceEvent[] }).traceEvents;
  const ms = await page.evaluate(() => ({
    firstPage: performance.getEntriesByName("gallery:first-page")[0].startTime,
    scriptStart: performance.getEntriesByName("gallery:start")[0].startTime,
  }));
  await context.close();
  // Main-thread CPU from the gallery's navigation to the mark: thread time of the tasks between.
  const onMain = mainThread(events);
  const start = events.find(
    (e) => e.name === "navigationStart" && e.args?.data?.documentLoaderURL?.includes("gallery"),
  );
  const mark = events.find((e) => e.name === "gallery:first-page" && onMain(e));
  let cpu = Number.NaN; // the trace did not hold both ends (it happens): left out of the figures
  if (start !== undefined && mark !== undefined) {
    cpu = 0;
    for (const e of events) {
      if (e.cat !== "toplevel" || e.ph !== "X" || !onMain(e) || e.ts + (e.dur ?? 0) < start.ts || e.ts > mark.ts)
        continue;
      cpu += e.tdur ?? 0;
    }
  }
  return { ...ms, cpuMs: cpu / 1000 };
}

async function tileCount(page: Page): Promise<number> {
  return page.locator("#tiles li").count();
}

async function main(): Promise<void> {
  await buildApp();
  progress("built");
  const served = await serve();
  const browser = await launchChromium();
  try {
    const loadBefore = loadavg()[0];
    const firstPaints: number[] = [];
    const scriptStarts: number[] = [];
    const firstCpu: number[] = [];
    for (let k = 0; k < FIRST_PAINT_RUNS; k++) {
      const run = await firstPaint(browser, `${served.url}gallery.html`);
      firstPaints.push(run.firstPage);
      scriptStarts.push(run.scriptStart);
      if (Number.isFinite(run.cpuMs)) firstCpu.push(run.cpuMs);
    }
    const first = stats(firstPaints);
    const scriptStart = stats(scriptStarts);
    const cpuFirst = stats(firstCpu);
    progress(`first paint of 24 tiles: ${JSON.stringify(first)}`);
    const heavyFirst = (await firstPaint(browser, `${served.url}gallery.html?n=${HEAVY_N}`)).firstPage;
    progress(`first paint of 24 tiles, n = ${HEAVY_N} (worker): ${round(heavyFirst)} ms`);

    const context = await browser.newContext({ viewport: VIEWPORT, deviceScaleFactor: DPR });
    await context.addInitScript(observeLongTasks);
    const page = await context.newPage();
    await page.goto(`${served.url}gallery.html`);
    await page.waitForFunction(() => performance.getEntriesByName("gallery:first-page").length > 0);
    const more = page.getByRole("button", { name: "More loops" });
    while ((await tileCount(page)) < TILES) await more.click();
    await page.evaluate(() => window.scrollTo(0, 0));
    await page.waitForTimeout(500);
    progress(`${TILES} tiles loaded`);

    // Frame deltas from here on, in the page's own clock.
    // A string, not a function: tsx's helpers (__name) do not exist in the page.
    const since = (await page.evaluate(`(() => {
      window.__frames = [];
      window.__recording = true;
      let last = performance.now();
      const step = (now) => {
        window.__frames.push(now - last);
        last = now;
        if (window.__recording) requestAnimationFrame(step);
      };
      requestAnimationFrame((now) => {
        last = now;
        requestAnimationFrame(step);
      });
      return performance.now();
    })()`)) as number;
    await browser.startTracing(page, { categories: TRACE_CATEGORIES });
    const height = await page.evaluate(() => document.documentElement.scrollHeight - innerHeight);
    let hovers = 0;
    for (const direction of [1, -1]) {
      for (let y = 0; y < height; y += 240) {
        await page.mouse.move(200 + ((y / 240) % 8) * 200, 300 + ((y / 120) % 4) * 120);
        hovers++;
        await page.mouse.wheel(0, 240 * direction);
        await page.waitForTimeout(40);
      }
    }
    await page.waitForTimeout(300);
    const events = (JSON.parse((await browser.stopTracing()).toString()) as { traceEvents: TraceEvent[] }).traceEvents;
    const onMain = mainThread(events);
    const tasks = events.filter((e) => e.cat === "toplevel" && e.ph === "X" && onMain(e));
    const taskCpu = tasks.map((e) => (e.tdur ?? 0) / 1000);
    const taskWall = tasks.map((e) => (e.dur ?? 0) / 1000);
    const result = await page.evaluate((from) => {
      const w = window as unknown as {
        __frames: number[];
        __recording: boolean;
        __longTasks: { start: number; duration: number }[];
      };
      w.__recording = false;
      return { frames: w.__frames.slice(1), longTasks: w.__longTasks.filter((t) => t.start >= from) };
    }, since);
    const painted = await page.evaluate(
      () =>
        (window as unknown as { quinticGallery: { tiles(): { painted: boolean }[] } }).quinticGallery
          .tiles()
          .filter((t) => t.painted).length,
    );
    await context.close();
    const frames = stats(result.frames);
    const longest = result.longTasks.reduce((m, t) => Math.max(m, t.duration), 0);

    const report = {
      date: new Date().toISOString(),
      browser: `Chromium ${browser.version()} (headless, --disable-gpu)`,
      viewport: { ...VIEWPORT, devicePixelRatio: DPR },
      // Shared machines make wall-clock figures noisy: the load says how busy this one was.
      machine: { cpus: cpus().length, loadAverage1m: { before: round(loadBefore), after: round(loadavg()[0]) } },
      firstPaint: {
        what: "navigation start to the 24th tile drawn (performance mark gallery:first-page), default parameters",
        runs: firstPaints.map(round),
        medianMs: first.median,
        maxMs: first.max,
        scriptStartMedianMs: scriptStart.median,
        mainThreadCpuMs: { runs: firstCpu.map(round), median: cpuFirst.median },
        targetMs: FIRST_PAINT_TARGET_MS,
        meetsTarget: first.median <= FIRST_PAINT_TARGET_MS,
      },
      heavyFirstPaint: { viaPoints: HEAVY_N, ms: round(heavyFirst), note: "tiles computed in the tile worker" },
      scrolling: {
        what: `${TILES} tiles loaded; scrolled down and up by 240 px steps every ~40 ms with the pointer over a tile`,
        frames: result.frames.length,
        hoverMoves: hovers,
        frameMs: frames,
        longTasks: result.longTasks.length,
        longestTaskMs: round(longest),
        longTaskLimitMs: LONG_TASK_MS,
        mainThreadTasks: {
          count: tasks.length,
          cpuMs: stats(taskCpu),
          wallMs: stats(taskWall),
          overLimitByCpu: taskCpu.filter((t) => t > LONG_TASK_MS).length,
        },
        meetsTarget: result.longTasks.length === 0,
        meetsTargetByCpu: taskCpu.every((t) => t <= LONG_TASK_MS),
        tilesHoldingAPictureAtEnd: painted,
      },
    };
    console.log(`\nGallery benchmark, ${report.browser}, ${VIEWPORT.width}×${VIEWPORT.height} @ dpr ${DPR}\n`);
    console.log(
      `first paint of 24 tiles: median ${first.median} ms, max ${first.max} ms (target ${FIRST_PAINT_TARGET_MS} ms) ${report.firstPaint.meetsTarget ? "ok" : "NOT MET"}`,
    );
    console.log(
      `  (main-thread CPU to that point: median ${cpuFirst.median} ms; the page's script starts at ${scriptStart.median} ms; load average ${report.machine.loadAverage1m.before} → ${report.machine.loadAverage1m.after} on ${report.machine.cpus} CPUs)`,
    );
    console.log(`first paint of 24 tiles at n = ${HEAVY_N} (worker): ${round(heavyFirst)} ms`);
    console.log(
      `${TILES} tiles, scrolling and hovering: ${result.frames.length} frames, median ${frames.median} ms, p95 ${frames.p95} ms, max ${frames.max} ms; long tasks > ${LONG_TASK_MS} ms: ${result.longTasks.length}${result.longTasks.length > 0 ? ` (longest ${round(longest)} ms)` : ""} ${report.scrolling.meetsTarget ? "ok" : "NOT MET"}\n`,
    );
    console.log(
      `  main-thread tasks while scrolling: ${tasks.length}, CPU per task median ${report.scrolling.mainThreadTasks.cpuMs.median} ms, max ${report.scrolling.mainThreadTasks.cpuMs.max} ms; over ${LONG_TASK_MS} ms of CPU: ${report.scrolling.mainThreadTasks.overLimitByCpu}\n`,
    );
    writeResults("gallery", report);
  } finally {
    await browser.close();
    await served.close();
  }
}

await main();
