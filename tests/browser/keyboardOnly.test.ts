// The app without a mouse: Tab walks every control in reading order with a visible focus ring,
// the view zooms and pans from the keys, and the help lists every key and gesture.

import type { Browser, Page } from "playwright-core";
import { afterAll, beforeAll, describe, expect, inject, it } from "vitest";
import { SHORTCUTS } from "../../src/app/page/keyboard.ts";
import { launchChromium } from "./support/browser.ts";
import { openApp, type OpenedPage } from "./support/page.ts";

const base = inject("baseURL");
let browser: Browser;
let app: OpenedPage;

beforeAll(async () => {
  browser = await launchChromium();
  app = await openApp(browser, `${base}?seed=keyboard-only-1`, { reducedMotion: "reduce" });
  await app.page.locator(".lil-gui.lil-root").waitFor();
});
afterAll(async () => {
  await app?.close();
  await browser?.close();
});

type Point = { x: number; y: number };
const onScreen = (page: Page, i: number) =>
  page.evaluate(
    (k) =>
      (window as unknown as { quinticLoops: { viaPointOnScreen(i: number): Point } }).quinticLoops.viaPointOnScreen(k),
    i,
  );

interface Stop {
  label: string;
  ring: boolean;
  visible: boolean;
}

/** The focused element: a name for it, whether a focus ring shows, whether it is on screen. */
const focused = (page: Page) =>
  page.evaluate((): Stop | null => {
    const el = document.activeElement as HTMLElement | null;
    if (el === null || el === document.body) return null;
    const style = getComputedStyle(el);
    const ring =
      (style.outlineStyle !== "none" && parseFloat(style.outlineWidth) >= 2) ||
      (style.boxShadow !== "none" && style.boxShadow !== "");
    const box = el.getBoundingClientRect();
    const label =
      (el.getAttribute("aria-label") ?? el.textContent ?? "").trim() ||
      el.closest(".lil-controller")?.textContent?.trim() ||
      el.tagName;
    return { label: label.slice(0, 40), ring, visible: box.width > 0 && box.height > 0 };
  });

describe("keyboard alone", () => {
  it("Tab reaches every control, each with a visible focus ring, and comes back round", async () => {
    const { page } = app;
    const stops: Stop[] = [];
    for (let k = 0; k < 200; k++) {
      await page.keyboard.press("Tab");
      const stop = await focused(page);
      if (stop === null) break; // past the last control: the browser's own UI is next
      stops.push(stop);
    }
    const labels = stops.map((s) => s.label);
    expect(stops.length).toBeGreaterThan(20);
    expect(stops.length).toBeLessThan(200);
    for (const name of ["New seed", "Export PNG", "Export JSON", "Copy link", "Edit"])
      expect(
        labels.some((l) => l.startsWith(name)),
        name,
      ).toBe(true);
    expect(labels).toContain("Keyboard, mouse and touch help");
    expect(stops.filter((s) => !s.ring || !s.visible)).toEqual([]);
    expect(app.errors).toEqual([]);
  });

  it("+ and − zoom about the middle, W A S D pan, F fits again", async () => {
    const { page } = app;
    await page.locator("body").click({ position: { x: 5, y: 5 } });
    await page.evaluate(() => (document.activeElement as HTMLElement | null)?.blur());
    const a0 = await onScreen(page, 0);
    const b0 = await onScreen(page, 1);
    const gap = (a: Point, b: Point) => Math.hypot(a.x - b.x, a.y - b.y);

    await page.keyboard.press("+");
    const a1 = await onScreen(page, 0);
    const b1 = await onScreen(page, 1);
    expect(gap(a1, b1) / gap(a0, b0)).toBeCloseTo(1.25, 6);

    await page.keyboard.press("-");
    const a2 = await onScreen(page, 0);
    expect(a2.x).toBeCloseTo(a0.x, 6);
    expect(a2.y).toBeCloseTo(a0.y, 6);

    const width = await page.locator("#stage-moving").evaluate((el) => el.clientWidth);
    const height = await page.locator("#stage-moving").evaluate((el) => el.clientHeight);
    await page.keyboard.press("d"); // look further right: the loop moves left
    const a3 = await onScreen(page, 0);
    expect(a3.x - a2.x).toBeCloseTo(-0.1 * width, 6);
    expect(a3.y).toBeCloseTo(a2.y, 6);
    await page.keyboard.press("w"); // look further up: the loop moves down
    const a4 = await onScreen(page, 0);
    expect(a4.y - a3.y).toBeCloseTo(0.1 * height, 6);

    await page.keyboard.press("f");
    const a5 = await onScreen(page, 0);
    expect(a5.x).toBeCloseTo(a0.x, 6);
    expect(a5.y).toBeCloseTo(a0.y, 6);
  });

  it("the help lists every key and every pointer and touch gesture", async () => {
    const { page } = app;
    await page.keyboard.press("?");
    await page.locator("#help").waitFor();
    const terms = await page.locator("#help dt").allTextContents();
    for (const shortcut of SHORTCUTS) expect(terms).toContain(shortcut.label);
    for (const gesture of ["Wheel, pinch", "Drag", "Double-click", "One finger", "Two fingers", "Double tap"])
      expect(terms).toContain(gesture);
    await page.keyboard.press("Escape");
    expect(await page.locator("#help").isHidden()).toBe(true);
  });
});
