// The app in a real browser: it draws, animates, pauses, reacts to the panel and the keyboard,
// and sizes its canvas for HiDPI screens.

import type { Browser } from "playwright-core";
import { afterAll, beforeAll, describe, expect, inject, it } from "vitest";
import { launchChromium } from "./support/browser.ts";
import { animationFrames, canvasColours, canvasImage, openApp, snapshot, type OpenedPage } from "./support/page.ts";

const base = inject("baseURL");
let browser: Browser;
let app: OpenedPage;

beforeAll(async () => {
  browser = await launchChromium();
  app = await openApp(browser, base); // a first visit: no query at all
});
afterAll(async () => {
  await app?.close();
  await browser?.close();
});

function paramInput(name: string) {
  return app.page.locator(".lil-gui .lil-controller", { hasText: name }).first().locator("input");
}

describe("the app page", () => {
  it("loads without console errors, draws a non-blank canvas and writes a fresh seed into the URL", async () => {
    expect(await canvasColours(app.page)).toBeGreaterThan(3);
    const url = new URL(app.page.url());
    expect(url.searchParams.get("seed")).toMatch(/^[a-z]+-[a-z]+-\d\d$/);
    expect([...url.searchParams.keys()]).toEqual(["seed"]);
    expect(app.errors).toEqual([]);
  });

  it("moves the tracing point while playing and holds it when paused", async () => {
    const a = await snapshot(app.page);
    await app.page.waitForFunction(
      (frames) =>
        (window as unknown as { quinticLoops: { snapshot(): { frames: number } } }).quinticLoops.snapshot().frames >
        frames + 2,
      a.frames,
    );
    const b = await snapshot(app.page);
    expect(a.playing).toBe(true);
    expect(b.frames).toBeGreaterThan(a.frames);
    expect(b.t).not.toBe(a.t);

    await app.page.keyboard.press("Space");
    const paused = await snapshot(app.page);
    expect(paused.playing).toBe(false);
    await animationFrames(app.page, 10); // playing, each of them would have moved the point
    expect((await snapshot(app.page)).t).toBe(paused.t);

    await app.page.keyboard.press("ArrowRight");
    const stepped = await snapshot(app.page);
    expect(stepped.t).toBeCloseTo(paused.t + 10 / 20, 9);
  });

  it("changing a parameter in the panel changes the picture and the URL", async () => {
    expect((await snapshot(app.page)).playing).toBe(false);
    const before = await canvasImage(app.page);
    await paramInput("VIA_POINT_COUNT").fill("7");
    await paramInput("VIA_POINT_COUNT").press("Enter");
    await app.page.waitForFunction(() => new URLSearchParams(location.search).get("n") === "7");
    await app.page.waitForFunction(
      () =>
        (window as unknown as { quinticLoops: { snapshot(): { period: number } } }).quinticLoops.snapshot().period ===
        70,
    );
    expect(await canvasImage(app.page)).not.toBe(before);
  });

  it("corrects invalid panel input to the nearest valid value with a visible message", async () => {
    const input = paramInput("VIA_POINT_COUNT");
    await input.fill("0");
    await input.press("Enter");
    await expect.poll(() => app.page.locator("#toast").textContent()).toContain("VIA_POINT_COUNT");
    expect(await input.inputValue()).toBe("1");
    expect((await snapshot(app.page)).period).toBe(10);

    await input.fill("abc");
    await input.press("Enter");
    await expect.poll(() => app.page.locator("#toast").textContent()).toContain("is not a number");
    expect(await input.inputValue()).toBe("1");

    await paramInput("MIN_X_POS").fill("900");
    await paramInput("MIN_X_POS").press("Enter");
    await app.page.waitForFunction(() => new URLSearchParams(location.search).get("x1") === "900");
    expect(await app.page.locator("body").innerText()).not.toMatch(/NaN|undefined/);
    expect(app.errors).toEqual([]);
  });

  it("typing a bound digit by digit keeps the other bound; the order is enforced when typing ends", async () => {
    const opened = await openApp(browser, `${base}?seed=bound-test-1&x0=500`);
    try {
      const field = (name: string) =>
        opened.page.locator(".lil-gui .lil-controller", { hasText: name }).first().locator("input");
      const query = () => opened.page.evaluate(() => location.search);
      const typeInto = async (name: string, text: string) => {
        await field(name).fill("");
        await field(name).pressSequentially(text); // "1", "12", "120": below MIN_X_POS on the way
        await field(name).press("Enter");
      };
      await typeInto("MAX_X_POS", "1200");
      await expect.poll(query).toBe("?seed=bound-test-1&x0=500&x1=1200");
      expect(await field("MIN_X_POS").inputValue()).toBe("500");

      await typeInto("MAX_X_POS", "7");
      await expect.poll(query).toBe("?seed=bound-test-1&x0=7&x1=7");
      expect(await opened.page.locator("#toast").textContent()).toContain("MIN_X_POS moved to 7");
      expect(await field("MIN_X_POS").inputValue()).toBe("7");
      expect(opened.errors).toEqual([]);
    } finally {
      await opened.close();
    }
  });

  it("keeps a seed's blanks, as a share link does", async () => {
    const opened = await openApp(browser, `${base}?seed=plain`);
    try {
      const field = opened.page.locator(".lil-gui .lil-controller", { hasText: "seed" }).first().locator("input");
      await field.fill(" x");
      await field.press("Enter");
      await expect.poll(async () => (await snapshot(opened.page)).seed).toBe(" x");
      await expect.poll(() => opened.page.evaluate(() => new URLSearchParams(location.search).get("seed"))).toBe(" x");
      expect(opened.errors).toEqual([]);
    } finally {
      await opened.close();
    }
  });

  it("shows the keyboard help and makes a new seed with N", async () => {
    const seed = (await snapshot(app.page)).seed;
    await app.page.locator("#stage-moving").click({ position: { x: 500, y: 300 } });
    await app.page.keyboard.press("?");
    await expect.poll(() => app.page.locator("#help").isVisible()).toBe(true);
    expect(await app.page.locator("#help").innerText()).toContain("new seed");
    await app.page.keyboard.press("Escape");
    await expect.poll(() => app.page.locator("#help").isVisible()).toBe(false);
    await app.page.keyboard.press("n");
    await expect.poll(async () => (await snapshot(app.page)).seed).not.toBe(seed);
    await app.page.waitForFunction((old) => new URLSearchParams(location.search).get("seed") !== old, seed);
  });

  it("a shortcut still works after clicking a panel folder's title (as before keys were caught early)", async () => {
    const title = app.page.locator(".lil-gui .lil-title", { hasText: "Animation" }).first();
    await title.click(); // closes the folder, and leaves the focus on its title
    await title.click();
    const before = (await snapshot(app.page)).playing;
    const open = () =>
      app.page.locator(".lil-gui .lil-title", { hasText: "Animation" }).first().getAttribute("aria-expanded");
    expect(await open()).toBe("true");
    await app.page.keyboard.press("Space");
    await expect.poll(async () => (await snapshot(app.page)).playing).toBe(!before);
    expect(await open()).toBe("true");
    await app.page.keyboard.press("Space"); // back as it was
  });

  it("Space on a focused page button presses it, not play/pause (keyboard use)", async () => {
    const before = (await snapshot(app.page)).playing;
    await app.page.locator("#help-button").focus();
    await app.page.keyboard.press("Space");
    await expect.poll(() => app.page.locator("#help").isVisible()).toBe(true);
    expect((await snapshot(app.page)).playing).toBe(before);
    await app.page.keyboard.press("Escape");
    await expect.poll(() => app.page.locator("#help").isVisible()).toBe(false);
  });

  it("sizes the canvas for devicePixelRatio 2 and starts paused for reduced motion", async () => {
    const hidpi = await openApp(browser, `${base}?seed=hidpi`, {
      viewport: { width: 800, height: 600 },
      deviceScaleFactor: 2,
      reducedMotion: "reduce",
      colorScheme: "dark",
    });
    try {
      const s = await snapshot(hidpi.page);
      expect(s.canvas.dpr).toBe(2);
      expect(s.canvas.width).toBe(2 * s.canvas.cssWidth);
      expect(s.canvas.height).toBe(2 * s.canvas.cssHeight);
      expect(s.canvas.cssWidth).toBe(800);
      expect(s.playing).toBe(false);
      expect(await hidpi.page.evaluate(() => document.documentElement.dataset.theme)).toBe("dark");
      expect(await canvasColours(hidpi.page)).toBeGreaterThan(3);
      expect(hidpi.errors).toEqual([]);
    } finally {
      await hidpi.close();
    }
  });
});
