// Issue 23, item 8: Open JSON… reads the app's own trajectory table. The table carries the seed
// and the parameters (SPEC's trajectory JSON) but no via points: it opens an unedited loop
// whole, and for an edited loop's table it says which file to open instead.

import type { Browser, Page } from "playwright-core";
import { afterAll, beforeAll, describe, expect, inject, it } from "vitest";
import { generate, toJSON } from "../../src/core/index.ts";
import { launchChromium } from "./support/browser.ts";
import { download, openApp, type OpenedPage } from "./support/page.ts";

const base = inject("baseURL");
let browser: Browser;
let app: OpenedPage;

beforeAll(async () => {
  browser = await launchChromium();
  app = await openApp(browser, `${base}?seed=table-source&n=7&T=4`, { reducedMotion: "reduce" });
  await app.page.locator(".lil-gui.lil-root").waitFor();
});
afterAll(async () => {
  await app?.close();
  await browser?.close();
});

async function choose(page: Page, name: string, text: string): Promise<void> {
  const [chooser] = await Promise.all([
    page.waitForEvent("filechooser"),
    page.getByRole("button", { name: "Open file…", exact: true }).click(),
  ]);
  await chooser.setFiles({ name, mimeType: "application/json", buffer: Buffer.from(text) });
}

async function openFolder(page: Page, title: string): Promise<void> {
  const folder = page.locator(".lil-gui .lil-title", { hasText: title }).first();
  if ((await folder.getAttribute("aria-expanded")) !== "true") await folder.click();
}

const search = (page: Page) => page.evaluate(() => location.search);

describe("Open JSON… with a trajectory table", () => {
  it("opens the unedited loop an exported trajectory JSON was made from", async () => {
    await openFolder(app.page, "Trajectory table");
    const table = await download(app.page, "Export trajectory JSON");
    expect(JSON.parse(table.text).seed).toBe("table-source");
    const other = await openApp(browser, `${base}?seed=somewhere-else`, { reducedMotion: "reduce" });
    try {
      await choose(other.page, table.name, table.text);
      await expect.poll(() => search(other.page)).toBe("?seed=table-source&n=7&T=4");
      expect((await download(other.page, "Export JSON")).text).toBe(
        toJSON(generate({ viaPointCount: 7, stepSize: 4 }, "table-source")),
      );
      expect(await other.page.locator("#notice").isVisible()).toBe(false);
      expect(other.errors).toEqual([]);
    } finally {
      await other.close();
    }
  });

  it("says to open the JSON export for an edited loop's table, and changes nothing", async () => {
    const { page } = app;
    await page.locator("#via-details summary").click();
    const field = page.getByLabel("via point 1 y", { exact: true });
    await field.fill("123");
    await field.press("Enter");
    await expect.poll(async () => new URLSearchParams(await search(page)).has("via")).toBe(true);
    const table = await download(page, "Export trajectory JSON");
    const other = await openApp(browser, `${base}?seed=stays-here`, { reducedMotion: "reduce" });
    try {
      await choose(other.page, table.name, table.text);
      const notice = other.page.locator("#notice");
      await expect.poll(() => notice.isVisible()).toBe(true);
      expect(await notice.innerText()).toContain("this is a trajectory table of an edited loop: open its JSON export");
      expect(await search(other.page)).toBe("?seed=stays-here");
      expect(other.errors).toEqual([]);
    } finally {
      await other.close();
    }
    expect(app.errors).toEqual([]);
  });
});
