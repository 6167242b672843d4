// WCAG 2.2 AA as axe-core checks it, in the states a user meets: both themes, the panel open and
// closed, the help open, a notice shown, desktop and phone sizes; and the embed pages.

import type { Browser } from "playwright-core";
import { afterAll, beforeAll, describe, expect, inject, it } from "vitest";
import { axeViolations } from "./support/axe.ts";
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

const SIZES = [
  { width: 1280, height: 800 },
  // A tablet in portrait: the middle range's layout (issue 22), the plots folding by the room.
  { width: 768, height: 1024 },
  { width: 390, height: 844 },
] as const;

describe("accessibility (axe-core, wcag2a/2aa/21aa/22aa)", () => {
  for (const colorScheme of ["light", "dark"] as const) {
    for (const viewport of SIZES) {
      it(`the app, ${colorScheme}, ${viewport.width}×${viewport.height}: panel open and folded, plots toggled, help open`, async () => {
        const app = await openApp(browser, `${base}?seed=axe-check-1`, {
          viewport,
          colorScheme,
          reducedMotion: "reduce",
        });
        try {
          const { page } = app;
          // Phone size: the panel is a drawer, closed at first; checked closed, then opened.
          const controls = page.locator("#controls-button");
          if (await controls.isVisible()) {
            expect(await axeViolations(page)).toEqual([]);
            await controls.click();
          }
          await page.waitForSelector(".lil-gui.lil-root");
          expect(await axeViolations(page)).toEqual([]);
          await page.locator(".lil-gui.lil-root > .lil-title").click();
          await expect.poll(() => page.locator(".lil-gui.lil-root").getAttribute("class")).toContain("lil-closed");
          // Checked once lil-gui's closing transition has ended: mid-fade its text is half transparent.
          await page.waitForFunction(() => document.querySelector(".lil-gui.lil-transition") === null);
          expect(await axeViolations(page)).toEqual([]);
          // The plots' toggle, at every size: folded if they were open, unfolded if they were folded.
          const plots = page.locator("#plots-button");
          const expanded = await plots.getAttribute("aria-expanded");
          await plots.click();
          await expect.poll(() => plots.getAttribute("aria-expanded")).not.toBe(expanded);
          expect(await axeViolations(page)).toEqual([]);
          await page.locator("#help-button").click();
          await expect.poll(() => page.locator("#help").isVisible()).toBe(true);
          expect(await axeViolations(page)).toEqual([]);
          expect(app.errors).toEqual([]);
        } finally {
          await app.close();
        }
      });
    }
  }

  it("the app with a notice shown (a link with bad values)", async () => {
    const app = await openApp(browser, `${base}?seed=axe-check-2&n=abc&T=-1`, { reducedMotion: "reduce" });
    try {
      await expect.poll(() => app.page.locator("#notice").isVisible()).toBe(true);
      expect(await axeViolations(app.page)).toEqual([]);
    } finally {
      await app.close();
    }
  });

  for (const page of ["embed.html?seed=axe-check-3", "embed-demo.html"]) {
    it(`${page.split("?")[0]}`, async () => {
      const context = await browser.newContext({ viewport: { width: 1000, height: 700 }, reducedMotion: "reduce" });
      try {
        const tab = await context.newPage();
        await tab.goto(`${base}${page}`);
        await tab.waitForLoadState("load");
        // Each loop's text alternative is written once its first loop settles (SETTLE_MS after it).
        await tab.waitForFunction(() => {
          const loops = [...document.querySelectorAll("quintic-loop")];
          return (
            loops.length > 0 &&
            loops.every((el) => (el.shadowRoot?.querySelector(".visually-hidden")?.textContent ?? "") !== "")
          );
        });
        expect(await axeViolations(tab)).toEqual([]);
      } finally {
        await context.close();
      }
    });
  }
});
