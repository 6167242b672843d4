// Phone and tablet sizes: the loop gets the screen (the panel a drawer behind "Controls", the plots
// folded behind "Plots", the status line on one or two lines clear of the curve), opening the
// drawer or the plots keeps the animation and moves an automatic view clear of them (and back
// when they close), and touch works: one finger pans, two pinch-zoom about
// their midpoint, a double tap fits the view. Touches go in through the DevTools protocol
// (Input.dispatchTouchEvent), so Chromium turns them into touch PointerEvents as on a phone.

import type { Browser, BrowserContextOptions, Page } from "playwright-core";
import { afterAll, beforeAll, describe, expect, inject, it } from "vitest";
import { launchChromium } from "./support/browser.ts";
import { openApp, snapshot } from "./support/page.ts";

const base = inject("baseURL");
let browser: Browser;

beforeAll(async () => {
  browser = await launchChromium();
});
afterAll(async () => {
  await browser?.close();
});

const phone = (width: number, height: number): BrowserContextOptions => ({
  viewport: { width, height },
  deviceScaleFactor: 3,
  hasTouch: true,
  isMobile: true,
});
const PORTRAIT = phone(390, 844);
const LANDSCAPE = phone(844, 390);
/** A small tablet in portrait: under 720 px wide, so compact too. */
const SMALL_TABLET = { ...phone(600, 960), deviceScaleFactor: 2 };

type Point = { x: number; y: number };

/**
 * The share of a grid of points over the viewport whose top element is the stage canvas, and a
 * stricter share: points inside no rendered element's box at all (canvases excepted), so that a
 * line of text that lets pointers through (the status line) still counts as covering.
 */
function coverage(page: Page): Promise<{ hit: number; clear: number }> {
  return page.evaluate(() => {
    const stage = document.getElementById("stage-moving");
    const boxes: DOMRect[] = [];
    for (const el of document.body.querySelectorAll<HTMLElement>("*")) {
      if (el instanceof HTMLCanvasElement && el.classList.contains("layer")) continue;
      if (el.closest(".visually-hidden") !== null) continue;
      const style = getComputedStyle(el);
      if (style.visibility === "hidden" || Number(style.opacity) === 0) continue;
      const r = el.getBoundingClientRect();
      if (r.width > 0 && r.height > 0) boxes.push(r);
    }
    const cols = 39,
      rows = 84;
    let hit = 0,
      clear = 0;
    for (let i = 0; i < cols; i++) {
      for (let j = 0; j < rows; j++) {
        const x = ((i + 0.5) * innerWidth) / cols,
          y = ((j + 0.5) * innerHeight) / rows;
        if (document.elementFromPoint(x, y) === stage) hit++;
        if (!boxes.some((r) => x >= r.left && x <= r.right && y >= r.top && y <= r.bottom)) clear++;
      }
    }
    return { hit: hit / (cols * rows), clear: clear / (cols * rows) };
  });
}

/** Where via points 0 and 1 are on screen: the view, as far as a test can see it. */
function viewMarks(page: Page): Promise<Point[]> {
  return page.evaluate(() => {
    const hooks = (window as unknown as { quinticLoops: { viaPointOnScreen(i: number): Point | null } }).quinticLoops;
    return [hooks.viaPointOnScreen(0)!, hooks.viaPointOnScreen(1)!];
  });
}

/** Points of the curve over one lap, on screen. */
function curveOnScreen(page: Page): Promise<Point[]> {
  return page.evaluate(() => {
    const hooks = (
      window as unknown as {
        quinticLoops: { snapshot(): { period: number }; curvePointOnScreen(t: number): Point };
      }
    ).quinticLoops;
    const { period } = hooks.snapshot();
    return Array.from({ length: 400 }, (_, k) => hooks.curvePointOnScreen((k / 400) * period));
  });
}

function rectOf(page: Page, selector: string) {
  return page.locator(selector).evaluate((el) => el.getBoundingClientRect().toJSON() as DOMRect);
}

/**
 * The app's start-up done: in the task after its first animation frame it refits the view around
 * the status line, which has its text by then, and asks for a frame (app.ts). The same path, so
 * after that task, then one frame more.
 */
function startedUp(page: Page): Promise<void> {
  return page.evaluate(
    () =>
      new Promise<void>((done) => requestAnimationFrame(() => setTimeout(() => requestAnimationFrame(() => done())))),
  );
}

/** t keeps advancing: two snapshots apart differ and more frames were drawn. */
async function expectAnimating(page: Page): Promise<void> {
  const a = await snapshot(page);
  // Frames keep coming, however slowly a busy machine draws them.
  await expect.poll(async () => (await snapshot(page)).frames, { timeout: 10_000 }).toBeGreaterThan(a.frames + 2);
  const b = await snapshot(page);
  expect(b.playing).toBe(true);
  expect(b.t).not.toBe(a.t);
}

function expectSameView(after: Point[], before: Point[], tolerance = 0.01): void {
  expect(viewMoved(after, before)).toBeLessThan(tolerance);
}

/** How far the view has moved, as the largest move of a mark in x or y (CSS px). */
function viewMoved(after: Point[], before: Point[]): number {
  return Math.max(...before.map((b, k) => Math.max(Math.abs(after[k].x - b.x), Math.abs(after[k].y - b.y))));
}

/** How many of the curve's points are under the element or off the screen. */
async function curveHiddenBy(page: Page, selector: string): Promise<number> {
  const r = await rectOf(page, selector);
  const { width, height } = page.viewportSize()!;
  return (await curveOnScreen(page)).filter(
    (p) =>
      (p.x >= r.left && p.x <= r.right && p.y >= r.top && p.y <= r.bottom) ||
      !(p.x >= 0 && p.x <= width && p.y >= 0 && p.y <= height),
  ).length;
}

/** Fingers from `from` to `to` (one list per finger) in `steps` moves, then lifted. */
async function gesture(page: Page, from: Point[], to: Point[], steps = 10): Promise<void> {
  const cdp = await page.context().newCDPSession(page);
  const touch = (type: "touchStart" | "touchMove" | "touchEnd", points: Point[]) =>
    cdp.send("Input.dispatchTouchEvent", {
      type,
      touchPoints: points.map((p, id) => ({ x: p.x, y: p.y, id, radiusX: 1, radiusY: 1, force: 1 })),
    });
  try {
    await touch("touchStart", from);
    for (let s = 1; s <= steps; s++) {
      const f = s / steps;
      await touch(
        "touchMove",
        from.map((p, k) => ({ x: p.x + (to[k].x - p.x) * f, y: p.y + (to[k].y - p.y) * f })),
      );
    }
    await touch("touchEnd", []);
  } finally {
    await cdp.detach();
  }
}

describe("phone and tablet layout", () => {
  for (const [name, options] of [
    ["390×844 portrait phone", PORTRAIT],
    ["844×390 landscape phone", LANDSCAPE],
    ["600×960 small tablet", SMALL_TABLET],
  ] as const) {
    it(`${name}: the stage has at least 60% of the screen, the status line is clear of the curve`, async () => {
      const app = await openApp(browser, `${base}?seed=mobile-layout-1`, options);
      try {
        const { page } = app;
        await startedUp(page);
        const controls = page.getByRole("button", { name: "Controls", exact: true });
        await expect.poll(() => controls.isVisible()).toBe(true);
        expect(await controls.getAttribute("aria-expanded")).toBe("false");
        // The panel is built when its drawer first opens: a phone spends nothing on it before.
        expect(await page.locator(".lil-gui.lil-root").count()).toBe(0);
        expect(await page.locator("#plots").isVisible()).toBe(false);
        expect(await page.locator("#plots-button").getAttribute("aria-expanded")).toBe("false");

        const { hit, clear } = await coverage(page);
        console.log(`${name}: stage on top at ${(hit * 100).toFixed(1)}%, no box at ${(clear * 100).toFixed(1)}%`);
        expect(hit).toBeGreaterThanOrEqual(0.6);
        expect(clear).toBeGreaterThanOrEqual(0.6);

        // The status line: one or two lines, and no point of the curve under it or under the buttons.
        const status = await rectOf(page, "#status");
        const line = await page.locator("#readout").evaluate((el) => parseFloat(getComputedStyle(el).lineHeight));
        expect(status.height).toBeLessThanOrEqual(2 * Math.max(line, 28) + 4);
        const bar = await rectOf(page, "#compact-bar");
        const inside = (p: Point, r: DOMRect) => p.x >= r.left && p.x <= r.right && p.y >= r.top && p.y <= r.bottom;
        const curve = await curveOnScreen(page);
        expect(curve.filter((p) => inside(p, status) || inside(p, bar))).toEqual([]);
        const size = options.viewport!;
        expect(curve.every((p) => p.x >= 0 && p.x <= size.width && p.y >= 0 && p.y <= size.height)).toBe(true);

        // Nothing wider than the screen.
        expect(await page.evaluate(() => document.documentElement.scrollWidth)).toBeLessThanOrEqual(size.width);
        expect(await page.locator("#stage-moving").evaluate((el) => getComputedStyle(el).touchAction)).toBe("none");
        expect(app.errors).toEqual([]);
      } finally {
        await app.close();
      }
    });
  }

  for (const [name, options] of [
    ["portrait", PORTRAIT],
    ["landscape", LANDSCAPE],
  ] as const) {
    it(`${name}: the drawer and the plots open and close with the animation going, the loop clear of them`, async () => {
      const app = await openApp(browser, `${base}?seed=mobile-drawer-1`, options);
      try {
        const { page } = app;
        await startedUp(page);
        const view = await viewMarks(page);
        await expectAnimating(page);

        const controls = page.getByRole("button", { name: "Controls", exact: true });
        await controls.tap();
        expect(await controls.getAttribute("aria-expanded")).toBe("true");
        await expect.poll(() => page.locator(".lil-gui.lil-root").isVisible()).toBe(true);
        await expectAnimating(page);
        // An automatic view fits the loop into what the drawer leaves.
        await expect.poll(() => curveHiddenBy(page, "#gui-host")).toBe(0);

        // Finger-sized: every control row and button in the drawer's open folders is at least 44 px tall.
        const heights = await page.$$eval("#gui-host .lil-controller", (rows) =>
          rows.map((row) => row.getBoundingClientRect().height).filter((h) => h > 0),
        );
        expect(heights.length).toBeGreaterThan(5);
        expect(Math.min(...heights)).toBeGreaterThanOrEqual(44);
        const buttons = await page.$$eval("#gui-host .lil-controller button, #gui-host .lil-title", (els) =>
          els.map((el) => el.getBoundingClientRect().height).filter((h) => h > 0),
        );
        expect(Math.min(...buttons)).toBeGreaterThanOrEqual(44);
        // The button stays reachable with the drawer open.
        expect(
          await page.evaluate(() => {
            const b = document.getElementById("controls-button")!.getBoundingClientRect();
            return document.elementFromPoint(b.left + b.width / 2, b.top + b.height / 2)?.id;
          }),
        ).toBe("controls-button");

        await controls.tap();
        expect(await controls.getAttribute("aria-expanded")).toBe("false");
        expect(await page.locator(".lil-gui.lil-root").isVisible()).toBe(false);
        await expectAnimating(page);
        await expect.poll(async () => viewMoved(await viewMarks(page), view)).toBeLessThan(0.01);

        // By keyboard: the button takes focus and Enter opens; Escape closes and gives focus back.
        await controls.focus();
        await page.keyboard.press("Enter");
        expect(await controls.getAttribute("aria-expanded")).toBe("true");
        await page.keyboard.press("Tab");
        expect(await page.evaluate(() => document.activeElement?.closest("#gui-host") !== null)).toBe(true);
        await page.keyboard.press("Escape");
        expect(await controls.getAttribute("aria-expanded")).toBe("false");
        expect(await page.evaluate(() => document.activeElement?.id)).toBe("controls-button");

        // The plots unfold behind their own toggle, the loop moving clear of them, and fold again.
        await expect.poll(async () => viewMoved(await viewMarks(page), view)).toBeLessThan(0.01);
        const plots = page.getByRole("button", { name: "Plots", exact: true });
        await plots.tap();
        expect(await plots.getAttribute("aria-expanded")).toBe("true");
        await expect.poll(() => page.locator("#plots").isVisible()).toBe(true);
        await expect.poll(() => curveHiddenBy(page, "#plots")).toBe(0);
        await plots.tap();
        expect(await page.locator("#plots").isVisible()).toBe(false);
        await expectAnimating(page);
        await expect.poll(async () => viewMoved(await viewMarks(page), view)).toBeLessThan(0.01);
        expect(app.errors).toEqual([]);
      } finally {
        await app.close();
      }
    });
  }

  it("one finger pans, two fingers pinch-zoom about their midpoint, a double tap fits the view", async () => {
    const app = await openApp(browser, `${base}?seed=mobile-touch-1`, { ...PORTRAIT, reducedMotion: "reduce" });
    try {
      const { page } = app;
      await startedUp(page);
      const fitted = await viewMarks(page);

      await gesture(page, [{ x: 150, y: 400 }], [{ x: 210, y: 470 }]);
      const panned = await viewMarks(page);
      for (let k = 0; k < 2; k++) {
        expect(panned[k].x - fitted[k].x).toBeCloseTo(60, 1);
        expect(panned[k].y - fitted[k].y).toBeCloseTo(70, 1);
      }

      // Fingers 80 px apart about M, spread to 240 px: three times the scale, M fixed.
      const m = { x: 170, y: 380 };
      await gesture(
        page,
        [
          { x: m.x - 40, y: m.y - 10 },
          { x: m.x + 40, y: m.y + 10 },
        ],
        [
          { x: m.x - 120, y: m.y - 30 },
          { x: m.x + 120, y: m.y + 30 },
        ],
      );
      const pinched = await viewMarks(page);
      for (let k = 0; k < 2; k++) {
        expect(pinched[k].x).toBeCloseTo(m.x + 3 * (panned[k].x - m.x), 0);
        expect(pinched[k].y).toBeCloseTo(m.y + 3 * (panned[k].y - m.y), 0);
      }
      const spread = (p: Point[]) => Math.hypot(p[0].x - p[1].x, p[0].y - p[1].y);
      expect(spread(pinched) / spread(panned)).toBeCloseTo(3, 2);

      // The page itself did not scroll or zoom.
      expect(await page.evaluate(() => [scrollX, scrollY, visualViewport?.scale ?? 1])).toEqual([0, 0, 1]);

      // A double tap: the view fits again, as on load.
      await page.touchscreen.tap(200, 420);
      await page.touchscreen.tap(200, 420);
      await expect.poll(async () => spread(await viewMarks(page))).toBeCloseTo(spread(fitted), 3);
      expectSameView(await viewMarks(page), fitted, 0.5);
      expect(app.errors).toEqual([]);
    } finally {
      await app.close();
    }
  });
});
