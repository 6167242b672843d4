// Issue 23, items 2 and 3: the via-point table with the keyboard. A value typed and entered
// shows at once as the value in use, with a notice that is about it; tabbing past rows does not
// move the selection, and "Delete point" names the point it deletes.

import type { Browser, Page } from "playwright-core";
import { afterAll, beforeAll, describe, expect, inject, it } from "vitest";
import { launchChromium } from "./support/browser.ts";
import { openApp, type OpenedPage } from "./support/page.ts";

const base = inject("baseURL");
const seed = "tidal-orbit-84";
let browser: Browser;
let app: OpenedPage;

type Via = { x: number; y: number; vx: number; vy: number; ax: number; ay: number };

const viaPoints = (page: Page) =>
  page.evaluate(
    () =>
      JSON.parse((window as unknown as { quinticLoops: { json(): string } }).quinticLoops.json()).viaPoints as Via[],
  );
const toast = (page: Page) => page.locator("#toast").innerText();
const query = (page: Page) => page.evaluate(() => new URLSearchParams(location.search).get("via"));

beforeAll(async () => {
  browser = await launchChromium();
  app = await openApp(browser, `${base}?seed=${seed}`, { reducedMotion: "reduce" });
  await app.page.locator(".lil-gui.lil-root").waitFor();
  await app.page.locator("#via-details summary").click();
});
afterAll(async () => {
  await app?.close();
  await browser?.close();
});

describe("the via-point table", () => {
  it("shows the value entered as soon as Enter is pressed, and says what it did", async () => {
    const { page } = app;
    const field = page.getByLabel("via point 0 x", { exact: true });
    expect(await field.inputValue()).toBe("168");
    await field.fill("400");
    await field.press("Enter");
    await expect.poll(() => query(page)).toMatch(/^400,/);
    expect(await field.inputValue()).toBe("400");
    expect(await toast(page)).toContain("via point 0 x = 400");

    // Clamped: the field shows the value in use, and the notice is this one.
    await field.fill("5e7");
    await field.press("Enter");
    await expect.poll(() => toast(page)).toContain("out of range");
    expect(await field.inputValue()).toBe("1000000");
    // A valid value after it: the notice says so, not the clamp of before.
    await field.fill("300");
    await field.press("Enter");
    await expect.poll(() => toast(page)).toContain("via point 0 x = 300");
    expect(await toast(page)).not.toContain("out of range");
    expect(await field.inputValue()).toBe("300");
    expect((await viaPoints(page))[0].x).toBe(300);
    expect(app.errors).toEqual([]);
  });

  it("keeps the selection on the row worked on while Tab passes other rows; Delete names and deletes that point", async () => {
    const { page } = app;
    await page.locator("#stage-moving").click({ position: { x: 5, y: 300 } });
    await page.keyboard.press("e");
    const before = await viaPoints(page);
    // Work on row 2: type a value there.
    const field = page.getByLabel("via point 2 y", { exact: true });
    await field.fill("250");
    await field.press("Enter");
    await expect.poll(async () => (await viaPoints(page))[2].y).toBe(250);
    const worked = await viaPoints(page);
    const deleteButton = page.locator(".lil-gui button", { hasText: /^Delete point/ });
    await expect.poll(() => deleteButton.innerText()).toContain("Delete point 2");
    // Tab on through rows 2 to 4 and on to the panel's Delete button, as a keyboard user does.
    await field.focus();
    let reached = false;
    for (let k = 0; k < 80 && !reached; k++) {
      await page.keyboard.press("Tab");
      reached = await page.evaluate(() => document.activeElement?.textContent?.startsWith("Delete point") ?? false);
    }
    expect(reached).toBe(true);
    expect(await deleteButton.innerText()).toContain("Delete point 2");
    await page.keyboard.press("Enter");
    await expect.poll(async () => (await viaPoints(page)).length).toBe(before.length - 1);
    expect(await viaPoints(page)).toEqual(worked.filter((_, i) => i !== 2));
    expect(app.errors).toEqual([]);
  });
});
