// Issue 23, item 7: one rule for every number field of the panel. A number out of range is
// replaced by the nearest allowed one and a sentence names the value, the range and the value
// used; text that is no number changes nothing and says so, with the range. No two controls
// share a label.

import type { Browser, Page } from "playwright-core";
import { afterAll, beforeAll, describe, expect, inject, it } from "vitest";
import { launchChromium } from "./support/browser.ts";
import { openApp, type OpenedPage } from "./support/page.ts";

const base = inject("baseURL");
let browser: Browser;
let app: OpenedPage;

beforeAll(async () => {
  browser = await launchChromium();
  // n = 5, T = 10: the lap n·T is 50 s.
  app = await openApp(browser, `${base}?seed=number-rule`, { reducedMotion: "reduce" });
  await app.page.locator(".lil-gui.lil-root").waitFor();
  // Every folder open, so that every field can be typed in.
  const titles = app.page.locator(".lil-gui .lil-title[aria-expanded='false']");
  while ((await titles.count()) > 0) await titles.first().click();
});
afterAll(async () => {
  await app?.close();
  await browser?.close();
});

const input = (page: Page, label: string) =>
  page
    .locator(".lil-gui .lil-controller")
    .filter({ has: page.locator(".lil-name", { hasText: new RegExp(`^${label.replace(/[()|.]/g, "\\$&")}$`) }) })
    .locator("input");
const toast = (page: Page) => page.locator("#toast").innerText();

async function typeInto(page: Page, label: string, text: string): Promise<void> {
  const field = input(page, label);
  await field.fill(text);
  await field.press("Enter");
}

/** Each number field: a value out of range, the value it is replaced by, the range in words. */
const FIELDS: readonly [label: string, bad: string, used: string, range: string][] = [
  ["speed (laps / 12 s)", "1e9", "8", "a number from 0.05 to 8"],
  ["t", "-5", "0", "a number from 0 to 50"],
  ["line width", "1e9", "6", "a number from 0.5 to 6"],
  ["evenly spaced m", "2.5", "3", "a whole number from 1 to 100000"],
  ["morph time (s)", "1000", "60", "a number from 0.1 to 60"],
  ["rows", "1e9", "1000000", "a whole number from 1 to 1000000"],
  ["margin (mm)", "500", "200", "a number from 0 to 200"],
  ["pen width (mm)", "50", "10", "a number from 0.01 to 10"],
  ["seam (arc length s)", "1e13", "1000000000000", "a number from -1000000000000 to 1000000000000"],
  ["lap duration (s)", "1e300", "50000000000", "a number from 5e-8 to 50000000000"],
  // Last: n = 1 makes the lap 10 s.
  ["VIA_POINT_COUNT", "0", "1", "a whole number from 1 to 10000"],
];

describe("the panel's number fields", () => {
  it("no two controls share a label", async () => {
    const names = await app.page.locator(".lil-gui .lil-controller .lil-name").allInnerTexts();
    const seen = new Map<string, number>();
    for (const name of names) seen.set(name.trim(), (seen.get(name.trim()) ?? 0) + 1);
    expect([...seen].filter(([, count]) => count > 1)).toEqual([]);
  });

  for (const [label, bad, used, range] of FIELDS) {
    it(`${label}: ${bad} becomes ${used}, in a sentence with the range; letters change nothing, also said`, async () => {
      const { page } = app;
      await typeInto(page, label, bad);
      await expect.poll(() => toast(page)).toContain(`${label}: ${bad} is`);
      expect(await toast(page)).toContain(`using ${used} (allowed: ${range})`);
      await expect.poll(() => input(page, label).inputValue()).toMatch(new RegExp(`^${used}(\\.0+)?$`));
      const kept = await input(page, label).inputValue();

      await typeInto(page, label, "12abc");
      await expect.poll(() => toast(page)).toContain(`${label}: "12abc" is not a number; keeping`);
      expect(await toast(page)).toContain(`(allowed: ${range})`);
      expect(await input(page, label).inputValue()).toBe(kept);
    });
  }

  it("nothing on the page shows NaN after all that", async () => {
    expect(await app.page.locator("body").innerText()).not.toMatch(/NaN|undefined/);
    expect(app.errors).toEqual([]);
  });
});
