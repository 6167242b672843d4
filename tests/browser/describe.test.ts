// The canvas's text alternative: a description that follows the loop once a change settles, and
// a polite announcement of a new loop; the page's own description for search engines.

import type { Browser } from "playwright-core";
import { afterAll, beforeAll, describe, expect, inject, it } from "vitest";
import { generate } from "../../src/core/index.ts";
import { describeLoop } from "../../src/render/index.ts";
import { launchChromium } from "./support/browser.ts";
import { openApp, type OpenedPage } from "./support/page.ts";

const base = inject("baseURL");
let browser: Browser;
let app: OpenedPage;

beforeAll(async () => {
  browser = await launchChromium();
  app = await openApp(browser, `${base}?seed=told-in-words&n=4&r=3`, { reducedMotion: "reduce" });
});
afterAll(async () => {
  await app?.close();
  await browser?.close();
});

describe("text alternative", () => {
  it("describes the loop for a screen reader and announces a new one, not the first", async () => {
    const { page } = app;
    const description = page.locator("#stage-description");
    const wanted = describeLoop(generate({ viaPointCount: 4, randPointCount: 3 }, "told-in-words"));
    await expect.poll(() => description.textContent()).toBe(wanted);
    expect(await page.locator("#stage-moving").getAttribute("aria-describedby")).toBe("stage-description");
    expect(await page.locator("#announce").textContent()).toBe("");

    await page.keyboard.press("n");
    await expect.poll(() => page.locator("#announce").textContent()).toMatch(/^New loop\. A closed quintic loop/);
    const seed = new URL(page.url()).searchParams.get("seed")!;
    expect(await description.textContent()).toContain(`seed “${seed}”`);
    expect(app.errors).toEqual([]);
  });

  it("has a meta description and a robots.txt", async () => {
    const content = await app.page.locator('meta[name="description"]').getAttribute("content");
    expect(content!.length).toBeGreaterThan(50);
    const robots = await app.page.request.get(`${base}robots.txt`);
    expect(robots.status()).toBe(200);
    expect(await robots.text()).toContain("User-agent: *");
  });
});
