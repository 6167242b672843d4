// Large loops are generated in a module worker: from a sub-path, under a strict CSP with
// worker-src 'self'. While one is being generated the page keeps drawing frames and handling
// input (the previous loop stays on screen), the newest request wins, the JSON is Node's to the
// byte, and a page that cannot make a worker still gets its loop, generated in the page.

import type { Browser, BrowserContext, Page } from "playwright-core";
import { afterAll, beforeAll, describe, expect, it } from "vitest";
import { generate, toJSON } from "../../src/core/index.ts";
import { launchChromium } from "./support/browser.ts";
import { animationFrames, download, snapshot } from "./support/page.ts";
import { STRICT_CSP, serveUnder, type SubpathServer } from "./support/subpath.ts";

const PREFIX = "/worker/sub/path/";
const APP_CSP = `${STRICT_CSP}; font-src 'self' data:; worker-src 'self'`;
const SEED = "worker-test-1";

let browser: Browser;
let site: SubpathServer;

beforeAll(async () => {
  browser = await launchChromium();
  site = await serveUnder({
    prefix: PREFIX,
    headers: (file) => (file === "index.html" ? { "content-security-policy": APP_CSP } : {}),
  });
});
afterAll(async () => {
  await browser?.close();
  await site?.close();
});

/** Long tasks, CSP violations, the requests sent to workers and when each reply arrived, recorded from the start. */
function watch(): void {
  const w = window as unknown as {
    __longTasks: { start: number; duration: number }[];
    __takeLongTasks: () => void;
    __violations: string[];
    __requests: number;
    __replies: number[];
    Worker: typeof Worker;
  };
  w.__longTasks = [];
  w.__violations = [];
  w.__requests = 0;
  w.__replies = [];
  const Real = w.Worker;
  w.Worker = class extends Real {
    constructor(url: string | URL, options?: WorkerOptions) {
      super(url, options);
      this.addEventListener("message", () => w.__replies.push(performance.now()));
    }
    override postMessage(message: unknown, options?: Transferable[] | StructuredSerializeOptions): void {
      w.__requests++;
      super.postMessage(message, options as StructuredSerializeOptions);
    }
  };
  const record = (entries: PerformanceEntryList) => {
    for (const entry of entries) w.__longTasks.push({ start: entry.startTime, duration: entry.duration });
  };
  const longTasks = new PerformanceObserver((list) => record(list.getEntries()));
  longTasks.observe({ type: "longtask", buffered: true });
  // A long task's entry is queued for the observer when the task ends; its callback comes in a
  // later task. takeRecords() takes what is queued and not yet delivered.
  w.__takeLongTasks = () => record(longTasks.takeRecords());
  addEventListener("securitypolicyviolation", (e) => w.__violations.push(`${e.violatedDirective} ${e.blockedURI}`));
}

function noWorker(): void {
  (window as unknown as { Worker: unknown }).Worker = function () {
    throw new Error("no workers here");
  };
}

async function open(
  query: string,
  init: (() => void)[] = [],
): Promise<{ page: Page; context: BrowserContext; errors: string[] }> {
  const context = await browser.newContext({ viewport: { width: 1280, height: 800 }, acceptDownloads: true });
  await context.addInitScript(watch);
  for (const script of init) await context.addInitScript(script);
  const page = await context.newPage();
  const errors: string[] = [];
  page.on("console", (m) => m.type() === "error" && errors.push(m.text()));
  page.on("pageerror", (e) => errors.push(e.message));
  await page.goto(`${site.url}?${query}`);
  await page.waitForFunction(
    () =>
      ((window as unknown as { quinticLoops?: { snapshot(): { frames: number } } }).quinticLoops?.snapshot().frames ??
        0) > 0,
  );
  // The panel is built after the first frame.
  await page.locator(".lil-gui").first().waitFor();
  return { page, context, errors };
}

const field = (page: Page, name: string) =>
  page.locator(".lil-gui .lil-controller", { hasText: name }).first().locator("input");

async function setCount(page: Page, n: number): Promise<void> {
  await field(page, "VIA_POINT_COUNT").fill(String(n));
  await field(page, "VIA_POINT_COUNT").press("Enter");
}

const settled = (page: Page, period: number) =>
  page.waitForFunction(
    (p) => {
      const s = (
        window as unknown as { quinticLoops: { snapshot(): { pending: boolean; period: number } } }
      ).quinticLoops.snapshot();
      return !s.pending && s.period === p;
    },
    period,
    { timeout: 30_000 },
  );

interface Tasks {
  /** The longest main-thread task from `since` until the last worker reply (ms). */
  pending: number;
  /** The longest from that reply on: taking the loop over and drawing it the first time. */
  arrival: number;
}

/** Long tasks since `since` (performance.now()), once the new loop has been drawn. */
const longestTasks = async (page: Page, since: number): Promise<Tasks> => {
  await page.evaluate(() => new Promise((done) => requestAnimationFrame(() => requestAnimationFrame(done))));
  return page.evaluate((t) => {
    const w = window as unknown as {
      __longTasks: { start: number; duration: number }[];
      __takeLongTasks: () => void;
      __replies: number[];
    };
    w.__takeLongTasks(); // the entries of the tasks so far that the observer has not been given yet
    const reply = w.__replies.at(-1) ?? Infinity;
    const tasks = w.__longTasks.filter((task) => task.start >= t);
    const longest = (list: { duration: number }[]) => Math.max(0, ...list.map((task) => task.duration));
    return {
      pending: longest(tasks.filter((task) => task.start < reply - 1)),
      arrival: longest(tasks.filter((task) => task.start >= reply - 1)),
    };
  }, since);
};

const now = (page: Page) => page.evaluate(() => performance.now());

describe("the generator worker", () => {
  it("n = 10 000: frames and input go on while it generates; the JSON is Node's; no CSP violation", async () => {
    const { page, context, errors } = await open(`seed=${SEED}&n=5&r=3`);
    try {
      const since = await now(page);
      await setCount(page, 10_000);
      await page.waitForFunction(
        () =>
          (window as unknown as { quinticLoops: { snapshot(): { pending: boolean } } }).quinticLoops.snapshot().pending,
      );
      const pending = await snapshot(page);
      expect(pending.period).toBe(50); // the previous loop is still the one drawn
      // Frames keep coming and a key is handled while the worker works.
      await page.waitForFunction((f) => {
        const s = (
          window as unknown as { quinticLoops: { snapshot(): { frames: number; pending: boolean } } }
        ).quinticLoops.snapshot();
        return s.frames >= f + 3 || !s.pending;
      }, pending.frames);
      const during = await snapshot(page);
      await page.locator("#stage-moving").click({ position: { x: 400, y: 300 } });
      await page.keyboard.press("Space");
      const toggled = await snapshot(page);
      expect(during.pending && toggled.pending).toBe(true);
      expect(during.frames).toBeGreaterThanOrEqual(pending.frames + 3);
      expect(toggled.playing).toBe(!pending.playing);
      await settled(page, 100_000);
      const tasks = await longestTasks(page, since);
      console.log(
        `n = 10 000 in the worker: longest main-thread task ${tasks.pending.toFixed(0)} ms while generating, ` +
          `${tasks.arrival.toFixed(0)} ms taking the loop over and drawing it`,
      );
      // The page keeps answering while the worker works (frames and a key above); how long its
      // tasks take is a figure for the closing note and the benchmarks, not a timed assertion.

      const json = (await download(page, "Export JSON")).text;
      expect(json).toBe(toJSON(generate({ viaPointCount: 10_000, randPointCount: 3 }, SEED)));
      expect(await page.evaluate(() => (window as unknown as { __violations: string[] }).__violations)).toEqual([]);
      expect(site.log.filter((l) => l.status !== 200)).toEqual([]);
      expect(site.log.some((l) => /^\/worker\/sub\/path\/assets\/generator\.worker-.*\.js$/.test(l.path))).toBe(true);
      expect(errors).toEqual([]);
    } finally {
      await context.close();
    }
  });

  it("a first loop heavy with random points: the curve in the page at once, its points from the worker", async () => {
    const { page, context, errors } = await open(`seed=${SEED}&n=5&r=100000`);
    try {
      await settled(page, 50);
      // The page drew the curve alone first; the 10^5 points came back from the worker.
      expect(await page.evaluate(() => (window as unknown as { __replies: number[] }).__replies.length)).toBe(1);
      await expect.poll(() => page.locator("#stage-description").textContent()).toContain("100000 random points");
      const json = (await download(page, "Export JSON")).text;
      expect(json).toBe(toJSON(generate({ viaPointCount: 5, randPointCount: 100_000 }, SEED)));
      expect(errors).toEqual([]);
    } finally {
      await context.close();
    }
  });

  it("the newest request wins: a count typed over a pending one gives that count's loop", async () => {
    const { page, context, errors } = await open(`seed=${SEED}&n=5&r=3`);
    try {
      await setCount(page, 4000);
      await setCount(page, 3000);
      await setCount(page, 2500);
      await settled(page, 25_000);
      // Nothing later replaces it: every request sent to the worker has had its reply, and the
      // frames after the last one are drawn.
      await page.waitForFunction(() => {
        const w = window as unknown as { __requests: number; __replies: number[] };
        return w.__replies.length === w.__requests;
      });
      await animationFrames(page, 2);
      expect((await snapshot(page)).period).toBe(25_000);
      const json = (await download(page, "Export JSON")).text;
      expect(json).toBe(toJSON(generate({ viaPointCount: 2500, randPointCount: 3 }, SEED)));
      // An export asked for while a loop is pending is the new loop's.
      await setCount(page, 2000);
      const early = (await download(page, "Export JSON")).text;
      expect(early).toBe(toJSON(generate({ viaPointCount: 2000, randPointCount: 3 }, SEED)));
      expect(errors).toEqual([]);
    } finally {
      await context.close();
    }
  });

  it("without workers the loop is generated in the page (and blocks it: the figure the worker removes)", async () => {
    const { page, context, errors } = await open(`seed=${SEED}&n=5&r=3`, [noWorker]);
    try {
      const since = await now(page);
      await setCount(page, 10_000);
      await settled(page, 100_000);
      const tasks = await longestTasks(page, since);
      console.log(
        `n = 10 000 in the page: longest main-thread task ${Math.max(tasks.pending, tasks.arrival).toFixed(0)} ms`,
      );
      const json = (await download(page, "Export JSON")).text;
      expect(json).toBe(toJSON(generate({ viaPointCount: 10_000, randPointCount: 3 }, SEED)));
      expect(errors).toEqual([]);
    } finally {
      await context.close();
    }
  });
});
