// Edit mode in the real app, with a real mouse: drag a via point and its handles, type values,
// insert and delete points; the URL carries the edit, a fresh page shows the same loop, and
// undo gives back the very bytes of before.

import type { Browser, Page } from "playwright-core";
import { afterAll, beforeAll, describe, expect, inject, it } from "vitest";
import { generate, toJSON } from "../../src/core/index.ts";
import { launchChromium } from "./support/browser.ts";
import { download, openApp, type OpenedPage } from "./support/page.ts";

const base = inject("baseURL");
const seed = "edit-test-7";
let browser: Browser;
let app: OpenedPage;

interface Hooks {
  viaPointOnScreen(i: number, handle?: "velocity" | "acceleration"): { x: number; y: number } | null;
  curvePointOnScreen(t: number): { x: number; y: number };
}

type Via = { x: number; y: number; vx: number; vy: number; ax: number; ay: number };

const onScreen = (page: Page, i: number, handle?: "velocity" | "acceleration") =>
  page.evaluate(
    ([i, handle]) =>
      (window as unknown as { quinticLoops: Hooks }).quinticLoops.viaPointOnScreen(
        i as number,
        handle as "velocity" | "acceleration" | undefined,
      ),
    [i, handle] as const,
  );

async function drag(page: Page, from: { x: number; y: number }, dx: number, dy: number, modifier?: string) {
  await page.mouse.move(from.x, from.y);
  if (modifier) await page.keyboard.down(modifier);
  await page.mouse.down();
  await page.mouse.move(from.x + dx / 2, from.y + dy / 2, { steps: 4 });
  await page.mouse.move(from.x + dx, from.y + dy, { steps: 4 });
  await page.mouse.up();
  if (modifier) await page.keyboard.up(modifier);
}

const exported = async (page: Page) => JSON.parse((await download(page, "Export JSON")).text) as { viaPoints: Via[] };
const query = async (page: Page) => new URLSearchParams(await page.evaluate(() => location.search));

beforeAll(async () => {
  browser = await launchChromium();
  // Reduced motion: the tracing point holds still, so pictures and clicks are steady.
  app = await openApp(browser, `${base}?seed=${seed}`, { reducedMotion: "reduce" });
  await app.page.locator("#stage-moving").click({ position: { x: 5, y: 300 } });
  await app.page.keyboard.press("e");
});
afterAll(async () => {
  await app?.close();
  await browser?.close();
});

describe("edit mode", () => {
  it("drags via point 0: the URL carries via, only that point changed, a fresh page agrees, undo restores the bytes", async () => {
    const before = await download(app.page, "Export JSON");
    const original = JSON.parse(before.text) as { viaPoints: Via[] };
    const start = (await onScreen(app.page, 0))!;
    await drag(app.page, start, 40, -30);
    await expect.poll(async () => (await query(app.page)).has("via")).toBe(true);

    const after = await exported(app.page);
    expect(after.viaPoints).toHaveLength(original.viaPoints.length);
    expect(after.viaPoints[0]).not.toEqual(original.viaPoints[0]);
    expect(after.viaPoints.slice(1)).toEqual(original.viaPoints.slice(1));
    // Whole numbers, moved right and up (world y points up), velocities kept.
    expect(Number.isInteger(after.viaPoints[0].x) && Number.isInteger(after.viaPoints[0].y)).toBe(true);
    expect(after.viaPoints[0].x).toBeGreaterThan(original.viaPoints[0].x);
    expect(after.viaPoints[0].y).toBeGreaterThan(original.viaPoints[0].y);
    expect(after.viaPoints[0].vx).toBe(original.viaPoints[0].vx);

    const fresh = await openApp(browser, app.page.url());
    try {
      const again = await download(fresh.page, "Export JSON");
      expect(again.text).toBe(JSON.stringify(after, null, 2) + "\n");
      expect(fresh.errors).toEqual([]);
    } finally {
      await fresh.close();
    }

    await app.page.keyboard.press("Control+z");
    await expect.poll(async () => (await query(app.page)).has("via")).toBe(false);
    const undone = await download(app.page, "Export JSON");
    expect(undone.bytes.equals(before.bytes)).toBe(true);
    expect(before.text).toBe(toJSON(generate({}, seed)));
  });

  it("drags the selected point's velocity handle, with Shift keeping it horizontal", async () => {
    const original = await exported(app.page);
    await app.page.mouse.click((await onScreen(app.page, 1))!.x, (await onScreen(app.page, 1))!.y);
    const tip = await onScreen(app.page, 1, "velocity");
    expect(tip).not.toBeNull();
    await drag(app.page, tip!, 50, 35, "Shift");
    const after = await exported(app.page);
    const [a, b] = [original.viaPoints[1], after.viaPoints[1]];
    expect([b.x, b.y, b.ax, b.ay]).toEqual([a.x, a.y, a.ax, a.ay]);
    expect(b.vx).toBeGreaterThan(a.vx);
    expect(b.vy).toBe(a.vy);
    expect(after.viaPoints.filter((p, i) => i !== 1)).toEqual(original.viaPoints.filter((p, i) => i !== 1));
  });

  it("takes typed values in the via-point table, and refuses junk with a message", async () => {
    await app.page.locator("#via-details summary").click();
    const field = app.page.getByLabel("via point 2 x", { exact: true });
    await field.fill("123.5");
    await field.press("Enter");
    await expect.poll(async () => (await exported(app.page)).viaPoints[2].x).toBe(123.5);
    await field.fill("12abc");
    await field.press("Enter");
    await expect.poll(() => app.page.locator("#toast").textContent()).toContain("is not a number");
    expect(await field.inputValue()).toBe("123.5");
    await field.fill("5e7");
    await field.press("Enter");
    await expect.poll(() => app.page.locator("#toast").textContent()).toContain("out of range");
    expect((await exported(app.page)).viaPoints[2].x).toBe(1_000_000);
    await app.page.locator("#via-details summary").click(); // closed again: the plots box shrinks back
  });

  it("inserts a via point where the curve is double-clicked, and deletes the selected one", async () => {
    const before = await exported(app.page);
    const n = before.viaPoints.length;
    const at = await app.page.evaluate(() =>
      (window as unknown as { quinticLoops: Hooks }).quinticLoops.curvePointOnScreen(5),
    );
    await app.page.mouse.dblclick(at.x, at.y);
    await expect.poll(async () => (await exported(app.page)).viaPoints.length).toBe(n + 1);
    const inserted = (await exported(app.page)).viaPoints;
    // Between via points 0 and 1 (t = 5 is inside segment 0), where the curve was.
    expect(inserted[0]).toEqual(before.viaPoints[0]);
    expect(inserted.slice(2)).toEqual(before.viaPoints.slice(1));
    const p = await onScreen(app.page, 1);
    expect(Math.hypot(p!.x - at.x, p!.y - at.y)).toBeLessThan(12);

    await app.page.keyboard.press("Delete");
    await expect.poll(async () => (await exported(app.page)).viaPoints).toEqual(before.viaPoints);
    expect(app.errors).toEqual([]);
  });
});
