// Issue 23, item 4: the Contour fields on a loop with hand-set via points. The panel says what
// a new VIA_POINT_COUNT does to the edits before anything is dropped (nothing changes while the
// number is typed), and marks the fields that apply only to freshly drawn via points.

import type { Browser, Page } from "playwright-core";
import { afterAll, beforeAll, describe, expect, inject, it } from "vitest";
import { launchChromium } from "./support/browser.ts";
import { animationFrames, openApp, type OpenedPage } from "./support/page.ts";

const base = inject("baseURL");
const via = "0,0,100,0,0,20;300,200,-50,80,0,0;-120,90,0,-60,5,0";
let browser: Browser;
let app: OpenedPage;

const controller = (page: Page, name: string) => page.locator(".lil-gui .lil-controller", { hasText: name }).first();
const field = (page: Page, name: string) => controller(page, name).locator("input");
const toast = (page: Page) => page.locator("#toast").innerText();
const exported = (page: Page) =>
  page.evaluate(
    () =>
      JSON.parse((window as unknown as { quinticLoops: { json(): string } }).quinticLoops.json()) as {
        edited?: boolean;
        viaPoints: unknown[];
        params: { viaPointCount: number; velThresh: number };
      },
  );

beforeAll(async () => {
  browser = await launchChromium();
  app = await openApp(browser, `${base}?seed=edited-fields&via=${via}`, { reducedMotion: "reduce" });
  await app.page.locator(".lil-gui.lil-root").waitFor();
});
afterAll(async () => {
  await app?.close();
  await browser?.close();
});

describe("Contour fields on an edited loop", () => {
  it("say before anything is dropped what a new VIA_POINT_COUNT does, and change nothing while it is typed", async () => {
    const { page } = app;
    const hint = page.locator(".lil-gui .gui-hint", { hasText: "hand-set" });
    await expect.poll(() => hint.isVisible()).toBe(true);
    expect(await hint.innerText()).toContain("VIA_POINT_COUNT");

    await field(page, "VIA_POINT_COUNT").click();
    await expect.poll(() => toast(page)).toContain("VIA_POINT_COUNT");
    expect(await toast(page)).toContain("hand-set via points");
    expect((await exported(page)).edited).toBe(true);

    await field(page, "VIA_POINT_COUNT").fill("");
    await field(page, "VIA_POINT_COUNT").pressSequentially("12");
    await animationFrames(page, 5); // a change applied while typing would have been drawn by now
    const typing = await exported(page);
    expect(typing.edited).toBe(true);
    expect(typing.viaPoints).toHaveLength(3);

    await field(page, "VIA_POINT_COUNT").press("Enter");
    await expect.poll(async () => (await exported(page)).params.viaPointCount).toBe(12);
    expect((await exported(page)).edited ?? false).toBe(false);
    expect(await toast(page)).toContain("Undo brings them back");
    await expect.poll(() => hint.isVisible()).toBe(false);

    await page.locator("#stage-moving").click({ position: { x: 5, y: 300 } });
    await page.keyboard.press("Control+z");
    await expect.poll(async () => (await exported(page)).edited).toBe(true);
    expect((await exported(page)).viaPoints).toHaveLength(3);
    await expect.poll(() => hint.isVisible()).toBe(true);
    expect(app.errors).toEqual([]);
  });

  it("marks the range fields as applying only to freshly drawn points, and says so when one changes", async () => {
    const { page } = app;
    for (const name of ["MIN_X_POS", "MAX_X_POS", "MIN_Y_POS", "MAX_Y_POS", "VEL_THRESH", "ACC_THRESH"])
      expect(await controller(page, name).locator(".fresh-only").isVisible()).toBe(true);
    for (const name of ["VIA_POINT_COUNT", "RAND_POINT_COUNT", "STEP_SIZE"])
      expect(await controller(page, name).locator(".fresh-only").count()).toBe(0);

    const before = await exported(page);
    await field(page, "VEL_THRESH").fill("900");
    await field(page, "VEL_THRESH").press("Enter");
    await expect.poll(async () => (await exported(page)).params.velThresh).toBe(900);
    expect(await toast(page)).toContain("VEL_THRESH applies to via points drawn from now on");
    expect((await exported(page)).viaPoints).toEqual(before.viaPoints);

    // Without hand edits every point is freshly drawn: no marks.
    await page.getByRole("button", { name: "Reset to seed", exact: true }).click();
    await expect.poll(async () => (await exported(page)).edited ?? false).toBe(false);
    await expect.poll(() => controller(page, "VEL_THRESH").locator(".fresh-only").isVisible()).toBe(false);
    expect(app.errors).toEqual([]);
  });
});
