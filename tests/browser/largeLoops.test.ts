// Issue 23, item 10: marks thinned where they are denser than the pixels can show. At n = 10 000
// with 100 000 random points the via-point markers and the red dots must not bury the curve:
// no numbers, small translucent markers and dots; zoomed in with the wheel, they are all back.
// (The drag frame at n = 1 000 and 10 000 is a figure of bench/render.ts, not a test.)

import type { Browser, Page } from "playwright-core";
import { afterAll, beforeAll, describe, expect, inject, it } from "vitest";
import { launchChromium } from "./support/browser.ts";
import { openApp } from "./support/page.ts";

const base = inject("baseURL");
let browser: Browser;

beforeAll(async () => {
  browser = await launchChromium();
});
afterAll(async () => {
  await browser?.close();
});

interface MarkStyle {
  labels: boolean;
  viaRadius: number;
  viaAlpha: number;
  dotAlpha: number;
}

interface Hooks {
  snapshot(): { pending: boolean; frames: number };
  marks(): MarkStyle | null;
  curvePointOnScreen(t: number): { x: number; y: number };
}

const hooks = <T>(page: Page, read: (h: Hooks) => T) =>
  page.evaluate(`(${read.toString()})(window.quinticLoops)`) as Promise<T>;

/** Of the marks layer's inked pixels, the share that is opaque: 1 when the marks hide what is under them. */
const opaqueShare = (page: Page) =>
  page.$eval("#stage-marks", (canvas) => {
    const c = canvas as HTMLCanvasElement;
    const data = c.getContext("2d")!.getImageData(0, 0, c.width, c.height).data;
    let inked = 0,
      opaque = 0;
    for (let k = 3; k < data.length; k += 4) {
      if (data[k] === 0) continue;
      inked++;
      if (data[k] >= 250) opaque++;
    }
    return { inked, share: inked === 0 ? 0 : opaque / inked };
  });

describe("a large loop's marks", () => {
  it("are thinned at n = 10 000 with 100 000 random points, and come back when the wheel zooms in", async () => {
    const app = await openApp(browser, `${base}?seed=x&n=10000&r=100000`, {
      viewport: { width: 1366, height: 768 },
      reducedMotion: "reduce",
    });
    try {
      const { page } = app;
      await page.waitForFunction(
        () => !(window as unknown as { quinticLoops: Hooks }).quinticLoops.snapshot().pending,
        undefined,
        { timeout: 60_000 },
      );
      await expect.poll(async () => (await opaqueShare(page)).inked).toBeGreaterThan(0);
      // Translucent: the curve shows through the dots and the markers.
      expect((await opaqueShare(page)).share).toBeLessThan(0.05);
      const thin = (await hooks(page, (h) => h.marks()))!;
      expect(thin.labels).toBe(false);
      expect(thin.viaRadius).toBeLessThan(4);
      expect(thin.viaAlpha).toBeLessThan(1);
      expect(thin.dotAlpha).toBeLessThan(1);

      // Zoom in with the wheel on the curve until few enough marks are in view.
      const at = await hooks(page, (h) => h.curvePointOnScreen(0));
      await page.mouse.move(at.x, at.y);
      for (let k = 0; k < 3; k++) await page.mouse.wheel(0, -800);
      await expect.poll(async () => (await hooks(page, (h) => h.marks()))?.labels, { timeout: 10_000 }).toBe(true);
      const full = (await hooks(page, (h) => h.marks()))!;
      expect(full).toEqual({ labels: true, viaRadius: 4, viaAlpha: 1, dotAlpha: 1 });
      expect((await opaqueShare(page)).share).toBeGreaterThan(0.3);
      expect(app.errors).toEqual([]);
    } finally {
      await app.close();
    }
  });

  it("keep their numbers and full markers on a small loop", async () => {
    const app = await openApp(browser, `${base}?seed=x`, { viewport: { width: 1366, height: 768 } });
    try {
      expect(await hooks(app.page, (h) => h.marks())).toEqual({ labels: true, viaRadius: 4, viaAlpha: 1, dotAlpha: 1 });
      expect(app.errors).toEqual([]);
    } finally {
      await app.close();
    }
  });
});
