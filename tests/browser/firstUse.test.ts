// Issue 23, item 9: a first visit explains itself. One line says what the app is, a legend of
// the marks is on screen (and can be put away, and brought back from the help), and on a touch
// device the help puts touch first with its Close button in view, and the words are the
// device's (tap, not click).

import type { Browser, BrowserContextOptions, Page } from "playwright-core";
import { afterAll, beforeAll, describe, expect, inject, it } from "vitest";
import { launchChromium } from "./support/browser.ts";
import { openApp } from "./support/page.ts";

const base = inject("baseURL");
let browser: Browser;

const DESKTOP: BrowserContextOptions = { viewport: { width: 1366, height: 768 }, reducedMotion: "reduce" };
const PHONE: BrowserContextOptions = {
  viewport: { width: 390, height: 844 },
  deviceScaleFactor: 3,
  hasTouch: true,
  isMobile: true,
  reducedMotion: "reduce",
};

beforeAll(async () => {
  browser = await launchChromium();
});
afterAll(async () => {
  await browser?.close();
});

const legend = (page: Page) => page.getByRole("region", { name: "What the marks are" });

/** How many of 400 points of the curve lie under the element (the view keeps clear of it). */
const curveUnder = (page: Page, selector: string) =>
  page.evaluate((selector) => {
    type Hooks = { snapshot(): { period: number }; curvePointOnScreen(t: number): { x: number; y: number } };
    const hooks = (window as unknown as { quinticLoops: Hooks }).quinticLoops;
    const r = document.querySelector(selector)!.getBoundingClientRect();
    const { period } = hooks.snapshot();
    let under = 0;
    for (let k = 0; k < 400; k++) {
      const p = hooks.curvePointOnScreen((k * period) / 400);
      if (p.x >= r.left && p.x <= r.right && p.y >= r.top && p.y <= r.bottom) under++;
    }
    return under;
  }, selector);

/** Whether the element's box lies inside the viewport. */
const inView = (page: Page, selector: string) =>
  page.$eval(selector, (el) => {
    const r = el.getBoundingClientRect();
    return r.width > 0 && r.top >= 0 && r.left >= 0 && r.bottom <= innerHeight && r.right <= innerWidth;
  });

describe("first use at a desktop", () => {
  it("says in one line what the app is, and shows a legend of the marks that can be put away and brought back", async () => {
    const app = await openApp(browser, `${base}?seed=first-visit`, DESKTOP);
    try {
      const { page } = app;
      const about = page.locator("#about");
      expect(await about.isVisible()).toBe(true);
      expect(await about.innerText()).toMatch(/closed curves/i);
      expect(await about.innerText()).toContain("press ?");

      expect(await legend(page).isVisible()).toBe(true);
      await expect.poll(() => curveUnder(page, "#marks-legend")).toBe(0);
      const text = await legend(page).innerText();
      for (const mark of ["via point", "random point", "via-point box", "tracing point"]) expect(text).toContain(mark);
      // Only the marks on screen: the amber sample is off at first.
      expect(text).not.toContain("uniformly in t");
      // Each entry says in full what it is, on hover.
      const random = legend(page).locator("li", { hasText: "random point" });
      expect(await random.getAttribute("title")).toMatch(/uniformly along/);

      const hide = legend(page).getByRole("button", { name: "Hide the legend" });
      const box = (await hide.boundingBox())!;
      await page.mouse.click(box.x + box.width / 2, box.y + box.height / 2);
      await expect.poll(() => legend(page).isVisible()).toBe(false);
      // Put away for good on this browser: a reload keeps it away.
      await page.reload();
      await page.locator("#stage-moving").waitFor();
      await expect.poll(() => page.evaluate(() => document.readyState)).toBe("complete");
      expect(await legend(page).isVisible()).toBe(false);
      // The help brings it back.
      await page.locator("#stage-moving").click({ position: { x: 5, y: 300 } });
      await page.keyboard.press("?");
      await page.getByRole("button", { name: "Show the legend of the marks" }).click();
      await expect.poll(() => legend(page).isVisible()).toBe(true);
      expect(app.errors).toEqual([]);
    } finally {
      await app.close();
    }
  });
});

describe("first use on a phone", () => {
  it("shows the name and what it is, touch-first help with Close in view, and tap where a mouse would click", async () => {
    const app = await openApp(browser, `${base}?seed=first-visit`, PHONE);
    try {
      const { page } = app;
      // The name and what it is, with the legend, above the bottom buttons: clear of the loop.
      const about = page.locator("#about");
      expect(await about.isVisible()).toBe(true);
      expect(await about.locator(".about-name").innerText()).toContain("Quintic Loops");
      expect(await about.innerText()).toMatch(/closed curves/i);
      expect(await about.innerText()).toContain("tap ?");
      expect(await legend(page).isVisible()).toBe(true);
      for (const selector of ["#about", "#marks-legend"]) {
        expect(await inView(page, selector)).toBe(true);
        await expect.poll(() => curveUnder(page, selector)).toBe(0);
      }

      await page.locator("#help-button").tap();
      const help = page.locator("#help");
      await expect.poll(() => help.isVisible()).toBe(true);
      const first = await help.locator("dt").first().innerText();
      expect(first).toMatch(/finger|tap/i);
      expect(await help.locator("h2").innerText()).toMatch(/^Touch/);
      expect(await inView(page, "#help button.help-close")).toBe(true);
      await page.locator("#help button.help-close").tap();
      await expect.poll(() => help.isVisible()).toBe(false);

      // Edit mode from the drawer: its words are a touch screen's.
      await page.locator("#controls-button").tap();
      const edit = page.locator(".lil-gui .lil-controller", { hasText: "Edit mode" }).locator("input");
      await edit.tap();
      await expect.poll(() => page.locator("#toast").innerText()).toContain("double-tap");
      expect(await page.locator("#toast").innerText()).not.toContain("click");
      const hints = await page.locator(".lil-gui .gui-hint").allInnerTexts();
      expect(hints.join(" ")).not.toMatch(/double-click/i);
      expect(hints.join(" ")).toMatch(/double-tap/i);
      expect(app.errors).toEqual([]);
    } finally {
      await app.close();
    }
  });
});
