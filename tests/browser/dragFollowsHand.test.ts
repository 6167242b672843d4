// Issue 23, item 1: a drag in edit mode follows the hand. With the automatic view (the default,
// which follows the loop) the view holds still for the whole drag, so the grabbed square or
// point stays under the cursor at every step and a vertical drag changes only the vertical
// component. Driven by the real mouse in 2 px steps, as a user drags.

import type { Browser, Page } from "playwright-core";
import { afterAll, beforeAll, describe, expect, inject, it } from "vitest";
import { launchChromium } from "./support/browser.ts";
import { openApp, type OpenedPage } from "./support/page.ts";

const base = inject("baseURL");
let browser: Browser;

type Point = { x: number; y: number };
type Via = { x: number; y: number; vx: number; vy: number; ax: number; ay: number };

interface Hooks {
  viaPointOnScreen(i: number, handle?: "velocity" | "acceleration"): Point | null;
  json(): string;
}

const onScreen = (page: Page, i: number, handle?: "velocity" | "acceleration") =>
  page.evaluate(
    ([i, handle]) =>
      (window as unknown as { quinticLoops: Hooks }).quinticLoops.viaPointOnScreen(
        i as number,
        handle as "velocity" | "acceleration" | undefined,
      ),
    [i, handle] as const,
  );

/** The via points the app shows now: its Export JSON's (the seed's draw before any edit). */
const viaPoints = (page: Page) =>
  page.evaluate(
    () => JSON.parse((window as unknown as { quinticLoops: Hooks }).quinticLoops.json()).viaPoints as Via[] | undefined,
  );

const distance = (a: Point, b: Point) => Math.hypot(a.x - b.x, a.y - b.y);

beforeAll(async () => {
  browser = await launchChromium();
});
afterAll(async () => {
  await browser?.close();
});

async function editPage(seed: string): Promise<OpenedPage> {
  // Reduced motion: paused, as in the report (the tracing point holds still).
  const app = await openApp(browser, `${base}?seed=${seed}`, { reducedMotion: "reduce" });
  await app.page.locator("#stage-moving").click({ position: { x: 5, y: 300 } });
  await app.page.keyboard.press("e");
  return app;
}

describe("a drag in edit mode with the automatic view", () => {
  it("drags a velocity square straight down: under the cursor at every step, the view still, vx unchanged", async () => {
    const app = await editPage("tidal-orbit-84");
    try {
      const { page } = app;
      const point = (await onScreen(page, 2))!;
      await page.mouse.click(point.x, point.y);
      const tip = (await onScreen(page, 2, "velocity"))!;
      expect(tip).not.toBeNull();
      const other = (await onScreen(page, 0))!;
      // The square is grabbed where the cursor is, a little off its centre as a hand would.
      const grab = { x: tip.x + 1.5, y: tip.y - 1 };
      const offset = { x: tip.x - grab.x, y: tip.y - grab.y };
      await page.mouse.move(grab.x, grab.y);
      await page.mouse.down();
      let worst = 0;
      for (let k = 1; k <= 30; k++) {
        const cursor = { x: grab.x, y: grab.y + 2 * k };
        await page.mouse.move(cursor.x, cursor.y);
        const wanted = { x: cursor.x + offset.x, y: cursor.y + offset.y };
        // The square follows at the next frame; a square that runs away never gets there.
        await expect.poll(async () => distance((await onScreen(page, 2, "velocity"))!, wanted)).toBeLessThan(1.5);
        worst = Math.max(worst, distance((await onScreen(page, 2, "velocity"))!, wanted));
        // The view holds still: a via point nobody touches stays where it was on screen.
        expect(distance((await onScreen(page, 0))!, other)).toBeLessThan(0.01);
      }
      // Whole-number velocities: the square moves in steps of one unit of v, under a pixel here.
      expect(worst).toBeLessThan(1.5);
      const dragged = (await viaPoints(page))![2];
      await page.mouse.up();
      const after = (await viaPoints(page))![2];
      expect(after).toEqual(dragged);
      // Straight down: vy fell (world y points up), vx and everything else kept.
      expect(after.vy).toBeLessThan(-318);
      expect(after.vy).toBeGreaterThan(-1_000);
      expect([after.x, after.y, after.vx, after.ax, after.ay]).toEqual([361, 231, -473, -57, -77]);
      expect(app.errors).toEqual([]);
    } finally {
      await app.close();
    }
  });

  it("drags a via point 450 px: it ends under the cursor, the other points never move on screen", async () => {
    const app = await editPage("tidal-orbit-84");
    try {
      const { page } = app;
      const start = (await onScreen(page, 3))!;
      const others = await Promise.all([0, 1, 2, 4].map((i) => onScreen(page, i)));
      await page.mouse.move(start.x, start.y);
      await page.mouse.down();
      // About 450 px, towards the far side of the page so that the whole drag stays on it.
      const toward = { x: start.x < 640 ? 400 : -400, y: start.y < 400 ? 200 : -200 };
      const steps = 30;
      for (let k = 1; k <= steps; k++) {
        const cursor = { x: start.x + (k * toward.x) / steps, y: start.y + (k * toward.y) / steps };
        await page.mouse.move(cursor.x, cursor.y);
        await expect.poll(async () => distance((await onScreen(page, 3))!, cursor)).toBeLessThan(1.5);
      }
      const moved = await Promise.all([0, 1, 2, 4].map((i) => onScreen(page, i)));
      for (let j = 0; j < others.length; j++) expect(distance(moved[j]!, others[j]!)).toBeLessThan(0.01);
      await page.mouse.up();
      expect(app.errors).toEqual([]);
    } finally {
      await app.close();
    }
  });
});
