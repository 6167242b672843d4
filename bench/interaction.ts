// What a hand on the app gets, through the real input path (issue 23), for bench/render.ts:
//  - drag accuracy: a velocity square dragged straight down and a via point dragged 450 px with
//    the mouse, in 2 px and 15 px steps: how far the grabbed mark is from the cursor (px and world
//    units), how far the dragged value is from the one the cursor's travel means (units of v),
//    and how much a vertical drag moved the horizontal component;
//  - a morph's frame rate at n = 300 and 1 000: animation frames a second while the via points
//    move (and the longest frame), from the M key to the target's own loop;
//  - a drag frame at n = 1 000 and 10 000: from the pointermove event to the frame's pixels
//    (its input handling, store step, incremental rebuild and redraw, flushed by a pixel read).
// Each figure is measured in the page; the page code is plain text, not a transpiled function.

import type { Browser, BrowserContextOptions, Page } from "playwright-core";

export interface Size {
  readonly label: string;
  readonly viewport: { width: number; height: number };
  readonly dpr: number;
}

type Point = { x: number; y: number };

const round = (v: number, digits = 2) => Math.round(v * 10 ** digits) / 10 ** digits;

function quantiles(values: number[]): { median: number; p95: number; max: number } {
  const sorted = [...values].sort((a, b) => a - b);
  const at = (q: number) => sorted[Math.min(sorted.length - 1, Math.floor(q * sorted.length))] ?? NaN;
  return { median: round(at(0.5)), p95: round(at(0.95)), max: round(sorted[sorted.length - 1] ?? NaN) };
}

async function openPage(browser: Browser, url: string, options: BrowserContextOptions): Promise<Page> {
  const context = await browser.newContext(options);
  const page = await context.newPage();
  await page.goto(url);
  await page.waitForFunction(
    "window.quinticLoops !== undefined && window.quinticLoops.snapshot().frames > 0 && !window.quinticLoops.snapshot().pending",
    undefined,
    { timeout: 120_000 },
  );
  return page;
}

const frames = (page: Page) => page.evaluate("window.quinticLoops.snapshot().frames") as Promise<number>;

/** Resolves once the app has drawn a frame after `before` (what a mouse move asked for). */
async function drawnAfter(page: Page, before: number): Promise<void> {
  await page.waitForFunction(`window.quinticLoops.snapshot().frames > ${before}`, undefined, { timeout: 60_000 });
}

const onScreen = (page: Page, i: number, handle?: string) =>
  page.evaluate(`window.quinticLoops.viaPointOnScreen(${i}${handle ? `, "${handle}"` : ""})`) as Promise<Point>;

const viaPoint = (page: Page, i: number) =>
  page.evaluate(`JSON.parse(window.quinticLoops.json()).viaPoints[${i}]`) as Promise<Record<string, number>>;

export interface DragAccuracy {
  seed: string;
  handle: { steps: number; stepPx: number; maxPx: number; maxWorld: number; maxUnitsOfV: number; vxChange: number };
  point: { steps: number; stepPx: number; maxPx: number; maxWorld: number };
}

/** The handle and via point drags of the issue's report, at 1366 × 768, paused. */
export async function dragAccuracy(browser: Browser, base: string): Promise<DragAccuracy> {
  const seed = "tidal-orbit-84";
  const page = await openPage(browser, `${base}?seed=${seed}`, {
    viewport: { width: 1366, height: 768 },
    reducedMotion: "reduce",
  });
  try {
    await page.mouse.click(5, 300);
    await page.keyboard.press("e");
    const point = await onScreen(page, 2);
    let before = await frames(page);
    await page.mouse.click(point.x, point.y);
    await drawnAfter(page, before);
    const tip = await onScreen(page, 2, "velocity");
    const start = await viaPoint(page, 2);
    await page.mouse.move(tip.x, tip.y);
    await page.mouse.down();
    const handle = { steps: 30, stepPx: 2, maxPx: 0, maxWorld: 0, maxUnitsOfV: 0, vxChange: 0 };
    for (let k = 1; k <= handle.steps; k++) {
      const cursor = { x: tip.x, y: tip.y + handle.stepPx * k };
      before = await frames(page);
      await page.mouse.move(cursor.x, cursor.y);
      await drawnAfter(page, before);
      const square = await onScreen(page, 2, "velocity");
      const { scale } = (await page.evaluate("window.quinticLoops.view()")) as { scale: number };
      const { velocityScale } = (await page.evaluate("window.quinticLoops.handleScales()")) as {
        velocityScale: number;
      };
      const now = await viaPoint(page, 2);
      const px = Math.hypot(square.x - cursor.x, square.y - cursor.y);
      // The cursor's travel in units of v, in the view of the press (the one the drag should hold).
      const wanted = start.vy - (handle.stepPx * k) / (scale * velocityScale);
      handle.maxPx = Math.max(handle.maxPx, px);
      handle.maxWorld = Math.max(handle.maxWorld, px / scale);
      handle.maxUnitsOfV = Math.max(handle.maxUnitsOfV, Math.abs(now.vy - wanted));
      handle.vxChange = Math.max(handle.vxChange, Math.abs(now.vx - start.vx));
    }
    await page.mouse.up();

    const from = await onScreen(page, 3);
    const pointDrag = { steps: 30, stepPx: 15, maxPx: 0, maxWorld: 0 };
    await page.mouse.move(from.x, from.y);
    await page.mouse.down();
    const direction = { x: from.x < 683 ? 0.8 : -0.8, y: from.y < 384 ? 0.6 : -0.6 };
    for (let k = 1; k <= pointDrag.steps; k++) {
      const cursor = {
        x: from.x + direction.x * pointDrag.stepPx * k,
        y: from.y + direction.y * pointDrag.stepPx * k,
      };
      before = await frames(page);
      await page.mouse.move(cursor.x, cursor.y);
      await drawnAfter(page, before);
      const at = await onScreen(page, 3);
      const { scale } = (await page.evaluate("window.quinticLoops.view()")) as { scale: number };
      const px = Math.hypot(at.x - cursor.x, at.y - cursor.y);
      pointDrag.maxPx = Math.max(pointDrag.maxPx, px);
      pointDrag.maxWorld = Math.max(pointDrag.maxWorld, px / scale);
    }
    await page.mouse.up();
    const r = (o: Record<string, number>) => Object.fromEntries(Object.entries(o).map(([k, v]) => [k, round(v, 3)]));
    return { seed, handle: r(handle) as DragAccuracy["handle"], point: r(pointDrag) as DragAccuracy["point"] };
  } finally {
    await page.context().close();
  }
}

/** 90 animation frames of the loop playing: their times. */
const BASELINE = `new Promise((done) => {
  const seen = [];
  requestAnimationFrame(function tick(now) {
    seen.push(now);
    if (seen.length < 90) requestAnimationFrame(tick);
    else done(seen);
  });
})`;

/** Records animation frames while a morph runs: their times and the morph frames shown. */
const RECORD_MORPH = `(() => {
  const q = window.quinticLoops;
  const seen = [];
  window.__morph = seen;
  let started = false;
  requestAnimationFrame(function tick(now) {
    const s = q.snapshot();
    seen.push([now, s.morphing ? 1 : 0, s.morphFrames, s.pending ? 1 : 0]);
    started = started || s.morphing;
    if (!started || s.morphing || s.pending) requestAnimationFrame(tick);
  });
  window.__long = [];
  new PerformanceObserver((list) => {
    for (const e of list.getEntries()) window.__long.push([e.startTime, e.duration]);
  }).observe({ type: "longtask" });
})()`;

export interface MorphRow {
  viewport: string;
  viaPoints: number;
  /** The same page playing, before the morph: what this machine and size allow at all. */
  baselineFps: number;
  seconds: number;
  fps: number;
  frameMs: { median: number; p95: number; max: number };
  morphFramesShown: number;
  longestTaskMs: number;
  targetFps: number;
  meetsTarget: boolean;
}

/** A 3 s morph (the default) of a playing loop, started with M. */
export async function morphRate(browser: Browser, base: string, size: Size, n: number): Promise<MorphRow> {
  const page = await openPage(browser, `${base}?seed=bench-morph-${n}&n=${n}`, {
    viewport: size.viewport,
    deviceScaleFactor: size.dpr,
  });
  try {
    await page.mouse.click(5, size.viewport.height / 2);
    const base = (await page.evaluate(BASELINE)) as number[];
    const baselineFps = ((base.length - 1) * 1000) / (base[base.length - 1] - base[0]);
    await page.evaluate(RECORD_MORPH);
    await page.keyboard.press("m");
    await page.waitForFunction(
      "window.__morph.some((f) => f[1] === 1) && window.__morph.at(-1)[1] === 0 && window.__morph.at(-1)[3] === 0",
      undefined,
      { timeout: 120_000 },
    );
    const seen = (await page.evaluate("window.__morph")) as [number, number, number, number][];
    const long = (await page.evaluate("window.__long")) as [number, number][];
    const during = seen.filter((f) => f[1] === 1);
    const first = during[0][0],
      last = during[during.length - 1][0];
    const intervals = during.slice(1).map((f, k) => f[0] - during[k][0]);
    const fps = ((during.length - 1) * 1000) / (last - first);
    const longest = Math.max(0, ...long.filter(([at]) => at >= first - 50 && at <= last).map(([, d]) => d));
    return {
      viewport: size.label,
      viaPoints: n,
      baselineFps: round(baselineFps, 1),
      seconds: round((last - first) / 1000),
      fps: round(fps, 1),
      frameMs: quantiles(intervals),
      morphFramesShown: during[during.length - 1][2] - during[0][2] + 1,
      longestTaskMs: round(longest, 0),
      targetFps: 30,
      meetsTarget: fps >= 30,
    };
  } finally {
    await page.context().close();
  }
}

/**
 * Times each pointermove of a drag to its pixels: the capture listener marks the event's start,
 * a listener after the app's asks for a frame after the app's own, which reads a pixel of every
 * layer (forcing the raster) and records the input handling plus the frame's work (the wait
 * between them, for the next animation frame, is idle time and not counted).
 */
const TIME_DRAG = `(() => {
  window.__drag = [];
  const layers = [...document.querySelectorAll("canvas.layer"), document.getElementById("plot-canvas")];
  const raf = window.requestAnimationFrame.bind(window);
  let frameStart = 0;
  window.requestAnimationFrame = (cb) => raf((now) => {
    if (frameStart === 0) frameStart = performance.now();
    cb(now);
  });
  let begin = 0;
  window.addEventListener("pointermove", () => { begin = performance.now(); }, true);
  window.addEventListener("pointermove", () => {
    const handled = performance.now() - begin;
    frameStart = 0;
    window.requestAnimationFrame(() => {
      for (const c of layers) c.getContext("2d").getImageData(0, 0, 1, 1);
      window.__drag.push(handled + (performance.now() - frameStart));
    });
  });
})()`;

export interface PointerDragRow {
  viewport: string;
  viaPoints: number;
  steps: number;
  dragFrameMs: { median: number; p95: number; max: number };
  targetMs: number | null;
  meetsTarget: boolean | null;
}

/** A via point half way round the loop dragged with the mouse in edit mode, paused. */
export async function pointerDrag(
  browser: Browser,
  base: string,
  size: Size,
  n: number,
  targetMs: number | null,
): Promise<PointerDragRow> {
  const page = await openPage(browser, `${base}?seed=bench-loop-42&n=${n}`, {
    viewport: size.viewport,
    deviceScaleFactor: size.dpr,
    reducedMotion: "reduce",
  });
  try {
    await page.mouse.click(5, size.viewport.height / 2);
    await page.keyboard.press("e");
    await page.evaluate(TIME_DRAG);
    const index = Math.floor(n / 2);
    const from = await onScreen(page, index);
    await page.mouse.move(from.x, from.y);
    await page.mouse.down();
    const steps = 60;
    for (let k = 1; k <= steps + 5; k++) {
      await page.mouse.move(from.x + (k % 40), from.y + ((3 * k) % 40));
      await page.waitForFunction(`window.__drag.length >= ${k}`, undefined, { timeout: 60_000 });
    }
    await page.mouse.up();
    const times = ((await page.evaluate("window.__drag")) as number[]).slice(5); // the first moves warm up
    const stats = quantiles(times);
    return {
      viewport: size.label,
      viaPoints: n,
      steps,
      dragFrameMs: stats,
      targetMs,
      meetsTarget: targetMs === null ? null : stats.median <= targetMs,
    };
  } finally {
    await page.context().close();
  }
}
