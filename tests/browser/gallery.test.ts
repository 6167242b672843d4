// gallery.html: 24 loops of a reproducible seed list, each a link to the app with the query's
// parameters; "More" adds 24; tiles trace only while hovered or focused, draw nothing far
// off-screen; a bad query is a notice naming value and range; it runs from a sub-path under the
// strict CSP and passes axe in both themes. The app links to it with its parameters.

import type { Browser, BrowserContextOptions, Page } from "playwright-core";
import { afterAll, beforeAll, describe, expect, inject, it } from "vitest";
import { DEFAULT_FROM, PAGE_SIZE, gallerySeeds } from "../../src/gallery/seeds.ts";
import { axeViolations } from "./support/axe.ts";
import { launchChromium } from "./support/browser.ts";
import { snapshot } from "./support/page.ts";
import { STRICT_CSP, serveUnder, type SubpathServer } from "./support/subpath.ts";
import { instrument, watchConsole } from "./support/widget.ts";

const base = inject("baseURL");
let browser: Browser;

beforeAll(async () => {
  browser = await launchChromium();
});
afterAll(async () => {
  await browser?.close();
});

interface TileInfo {
  seed: string;
  state: string;
  painted: boolean;
  tracing: boolean;
}

interface Opened {
  page: Page;
  errors: string[];
  close(): Promise<void>;
}

/** A tall viewport: the whole first page lies within the tiles' drawing margin. */
async function openGallery(
  query = "",
  options: BrowserContextOptions = {},
  url = `${base}gallery.html`,
): Promise<Opened> {
  const context = await browser.newContext({ viewport: { width: 1280, height: 900 }, ...options });
  const page = await context.newPage();
  const { errors } = await watchConsole(page);
  await page.goto(`${url}${query}`);
  await firstPageDrawn(page);
  return { page, errors, close: () => context.close() };
}

const firstPageDrawn = (page: Page) =>
  page.waitForSelector("#tiles[data-first-page=drawn]", { state: "attached", timeout: 60_000 });

const tiles = (page: Page): Promise<TileInfo[]> =>
  page.evaluate(() => (window as unknown as { quinticGallery: { tiles(): TileInfo[] } }).quinticGallery.tiles());

/** A hash of each drawn tile canvas's pixels (FNV-1a over the RGBA bytes). */
const pixelHashes = (page: Page, count: number): Promise<string[]> =>
  page.evaluate((n) => {
    const canvases = [...document.querySelectorAll<HTMLCanvasElement>("#tiles .picture canvas:first-child")];
    return canvases.slice(0, n).map((canvas) => {
      const data = canvas.getContext("2d")!.getImageData(0, 0, canvas.width, canvas.height).data;
      let h = 0x811c9dc5;
      for (let i = 0; i < data.length; i++) h = Math.imul(h ^ data[i], 0x01000193);
      return `${canvas.width}x${canvas.height}:${(h >>> 0).toString(16)}`;
    });
  }, count);

/** Distinct colours in a canvas: 1 would be a blank tile. */
const colours = (page: Page, index: number): Promise<number> =>
  page.evaluate((i) => {
    const canvas = document.querySelectorAll<HTMLCanvasElement>("#tiles .picture canvas:first-child")[i];
    const data = canvas.getContext("2d")!.getImageData(0, 0, canvas.width, canvas.height).data;
    const seen = new Set<number>();
    for (let k = 0; k < data.length; k += 4) seen.add((data[k] << 16) | (data[k + 1] << 8) | data[k + 2]);
    return seen.size;
  }, index);

describe("gallery.html", () => {
  it("shows 24 loops of the list with distinct seeds and pictures; More adds the next 24", async () => {
    const g = await openGallery();
    try {
      const { page } = g;
      const first = await tiles(page);
      expect(first).toHaveLength(PAGE_SIZE);
      const seeds = await page.locator("#tiles .seed").allTextContents();
      expect(seeds).toEqual(gallerySeeds(DEFAULT_FROM, 0, PAGE_SIZE));
      expect(new Set(seeds).size).toBe(PAGE_SIZE);
      expect(first.every((t) => t.painted && t.state === "drawn")).toBe(true);
      const hashes = await pixelHashes(page, PAGE_SIZE);
      expect(new Set(hashes).size).toBe(PAGE_SIZE);
      expect(await colours(page, 0)).toBeGreaterThan(3);
      // Each tile is a link named by its seed, to the app beside the gallery.
      const link = page.getByRole("link", { name: `Loop seed ${seeds[5]}, n = 5`, exact: true });
      expect(await link.getAttribute("href")).toBe(`./?seed=${seeds[5]}`);
      expect(await page.locator("#count").textContent()).toBe("24 loops shown.");

      await page.getByRole("button", { name: "More loops" }).click();
      await expect.poll(async () => (await tiles(page)).length).toBe(2 * PAGE_SIZE);
      const all = await page.locator("#tiles .seed").allTextContents();
      expect(all.slice(PAGE_SIZE)).toEqual(gallerySeeds(DEFAULT_FROM, PAGE_SIZE, PAGE_SIZE));
      expect(new Set(all).size).toBe(2 * PAGE_SIZE);
      expect(await page.locator("#count").textContent()).toBe("48 loops shown.");
      expect(g.errors).toEqual([]);
    } finally {
      await g.close();
    }
  });

  it("applies the query's parameters to every tile, and a click opens the app on that loop", async () => {
    const g = await openGallery("?n=9&T=4&from=coral-reef");
    try {
      const { page } = g;
      const seeds = (await tiles(page)).map((t) => t.seed);
      expect(seeds).toEqual(gallerySeeds("coral-reef", 0, PAGE_SIZE));
      const hrefs = await page.locator("#tiles a").evaluateAll((links) => links.map((a) => a.getAttribute("href")));
      expect(hrefs).toEqual(seeds.map((seed) => `./?seed=${seed}&n=9&T=4`));
      expect(await page.locator("#summary").textContent()).toContain("n = 9, T = 4");
      expect(await page.locator("#app-link").getAttribute("href")).toBe("./?n=9&T=4");

      await page.locator("#tiles a").nth(3).click();
      await page.waitForFunction(
        () =>
          ((window as unknown as { quinticLoops?: { snapshot(): { frames: number } } }).quinticLoops?.snapshot()
            .frames ?? 0) > 0,
      );
      const url = new URL(page.url());
      expect(url.pathname).toBe("/");
      expect(url.searchParams.get("seed")).toBe(seeds[3]);
      const state = await snapshot(page);
      expect(state.seed).toBe(seeds[3]);
      expect(state.period).toBe(36);

      // And back: the app's Gallery link carries its parameters, without the seed.
      await expect.poll(() => page.locator("#gallery-link").getAttribute("href")).toBe("./gallery.html?n=9&T=4");
      await page.locator("#gallery-link").click();
      await firstPageDrawn(page);
      expect(new URL(page.url()).search).toBe("?n=9&T=4");
      const back = await page.locator("#tiles a").first().getAttribute("href");
      expect(back).toMatch(/^\.\/\?seed=[a-z]+-[a-z]+-\d\d&n=9&T=4$/);
      expect(g.errors).toEqual([]);
    } finally {
      await g.close();
    }
  });

  it("a bad query is a notice naming the value and the range, never NaN, and the loops still draw", async () => {
    const g = await openGallery("?n=abc&T=-3&start=zz&seed=x");
    try {
      const { page } = g;
      const notice = page.getByRole("alert");
      await expect.poll(() => notice.isVisible()).toBe(true);
      const text = (await notice.textContent()) ?? "";
      expect(text).toContain("This link had values that were corrected:");
      expect(text).toContain('n="abc" is not a number; using 5 (allowed: a whole number from 1 to 10000)');
      expect(text).toContain('T="-3" is out of range; using 0.001 (allowed: a number from 0.001 to 10000)');
      expect(text).toContain('start="zz" is not usable; using 0');
      expect(text).toContain("seed ignored");
      expect(await page.locator("body").innerText()).not.toContain("NaN");
      const hrefs = await page.locator("#tiles a").evaluateAll((links) => links.map((a) => a.getAttribute("href")));
      expect(hrefs.every((h) => /^\.\/\?seed=[^&]+&T=0\.001$/.test(h ?? ""))).toBe(true);
      await page.getByRole("button", { name: "Dismiss" }).click();
      expect(await notice.count()).toBe(0);
      expect(g.errors).toEqual([]);
    } finally {
      await g.close();
    }
  });

  it("traces a tile only while it is hovered or focused, and not at all under reduced motion", async () => {
    const g = await openGallery();
    try {
      const { page } = g;
      const tracing = async () => (await tiles(page)).map((t) => t.tracing);
      expect((await tracing()).some(Boolean)).toBe(false);
      await page.locator("#tiles a").nth(2).hover();
      expect((await tracing()).map((t, i) => (t ? i : -1)).filter((i) => i >= 0)).toEqual([2]);
      const before = await page.locator("#tiles .trace").count();
      expect(before).toBe(1);
      await page.mouse.move(5, 5);
      expect((await tracing()).some(Boolean)).toBe(false);
      // Keyboard: Tab goes through the header's links to the tiles, and focus traces too.
      await page.keyboard.press("Tab");
      await page.keyboard.press("Tab");
      await page.keyboard.press("Tab");
      expect(await page.evaluate(() => document.activeElement?.getAttribute("aria-label"))).toMatch(/^Loop seed /);
      expect((await tracing())[0]).toBe(true);
      await page.keyboard.press("Tab");
      expect((await tracing()).map((t, i) => (t ? i : -1)).filter((i) => i >= 0)).toEqual([1]);
    } finally {
      await g.close();
    }
    const still = await openGallery("", { reducedMotion: "reduce" });
    try {
      await still.page.locator("#tiles a").nth(2).hover();
      await still.page.locator("#tiles a").nth(4).focus();
      expect((await tiles(still.page)).some((t) => t.tracing)).toBe(false);
      expect(still.errors).toEqual([]);
    } finally {
      await still.close();
    }
  });

  it("with 240 tiles loaded, only those near the viewport hold a picture", async () => {
    const g = await openGallery("", { viewport: { width: 1280, height: 800 } });
    try {
      const { page } = g;
      const more = page.getByRole("button", { name: "More loops" });
      for (let k = 1; k < 10; k++) await more.click();
      await expect.poll(async () => (await tiles(page)).length).toBe(240);
      await more.scrollIntoViewIfNeeded();
      const last = page.locator("#tiles li").last();
      await expect.poll(() => last.getAttribute("data-state")).toBe("drawn");
      const state = await tiles(page);
      expect(state[0].painted).toBe(false);
      expect(state[239].painted).toBe(true);
      expect(state.filter((t) => t.painted).length).toBeLessThan(120);
      expect(new Set(state.map((t) => t.seed)).size).toBe(240);
      expect(g.errors).toEqual([]);
    } finally {
      await g.close();
    }
  });

  it("follows the colour scheme: the tiles are drawn again in the dark theme", async () => {
    const g = await openGallery("", { colorScheme: "light" });
    try {
      const { page } = g;
      const light = await pixelHashes(page, PAGE_SIZE);
      await page.emulateMedia({ colorScheme: "dark" });
      await expect.poll(async () => (await pixelHashes(page, 1))[0]).not.toBe(light[0]);
      await expect.poll(async () => (await tiles(page)).every((t) => t.painted)).toBe(true);
      const dark = await pixelHashes(page, PAGE_SIZE);
      expect(dark.filter((h) => light.includes(h))).toEqual([]);
      expect(new Set(dark).size).toBe(PAGE_SIZE);
      expect(await page.evaluate(() => document.documentElement.dataset.theme)).toBe("dark");
      expect(g.errors).toEqual([]);
    } finally {
      await g.close();
    }
  });

  for (const colorScheme of ["light", "dark"] as const) {
    it(`passes axe (wcag2a/2aa/21aa/22aa), ${colorScheme}, with and without a notice`, async () => {
      for (const query of ["", "?n=abc"]) {
        const g = await openGallery(query, { colorScheme, reducedMotion: "reduce" });
        try {
          expect(await axeViolations(g.page)).toEqual([]);
          await g.page.locator("#tiles a").first().focus();
          expect(await axeViolations(g.page)).toEqual([]);
          expect(g.errors).toEqual([]);
        } finally {
          await g.close();
        }
      }
    });
  }
});

describe("gallery.html under a sub-path and the strict CSP", () => {
  const PREFIX = "/some/sub/path/";
  let site: SubpathServer;
  beforeAll(async () => {
    site = await serveUnder({
      prefix: PREFIX,
      headers: (file) =>
        file === "gallery.html"
          ? { "content-security-policy": STRICT_CSP }
          : file === "index.html"
            ? { "content-security-policy": `${STRICT_CSP}; font-src 'self' data:` }
            : {},
    });
  });
  afterAll(async () => {
    await site?.close();
  });

  it("loads everything from the sub-path, computes large loops in its worker, and opens the app there", async () => {
    const context = await browser.newContext({ viewport: { width: 1280, height: 900 } });
    await context.addInitScript(instrument);
    const foreign: string[] = [];
    context.on("request", (request) => {
      if (!request.url().startsWith(site.url) && !request.url().startsWith("data:")) foreign.push(request.url());
    });
    try {
      const page = await context.newPage();
      const { errors, warnings } = await watchConsole(page);
      // Every state a tile shows, with its note: large loops say "computing…" until drawn.
      await page.addInitScript(() => {
        const seen: string[] = [];
        (window as unknown as { __states: string[] }).__states = seen;
        new MutationObserver((records) => {
          for (const r of records) {
            const item = r.target as HTMLElement;
            seen.push(`${item.dataset.state}:${item.querySelector(".state")?.textContent ?? ""}`);
          }
        }).observe(document, { subtree: true, attributes: true, attributeFilter: ["data-state"] });
      });
      // n = 600: past what a tile may cost on the page's thread, so the worker draws them.
      await page.goto(`${site.url}gallery.html?n=600&from=sub-path`);
      await firstPageDrawn(page);
      const seeds = (await tiles(page)).map((t) => t.seed);
      expect(seeds).toEqual(gallerySeeds("sub-path", 0, PAGE_SIZE));
      expect(new Set(await pixelHashes(page, PAGE_SIZE)).size).toBe(PAGE_SIZE);
      expect(await page.evaluate(() => (window as unknown as { __violations: string[] }).__violations)).toEqual([]);
      const states = await page.evaluate(() => (window as unknown as { __states: string[] }).__states);
      expect(states).toContain("computing:computing…");
      expect(states).toContain("drawn:");
      expect(await page.locator("#heavy").isVisible()).toBe(false); // n = 600 is quick enough to need no warning
      const paths = site.log.map((l) => l.path);
      expect(paths.some((p) => /^\/some\/sub\/path\/assets\/tile\.worker-.*\.js$/.test(p))).toBe(true);

      await page.locator("#tiles a").nth(7).click();
      await page.waitForFunction(
        () =>
          ((window as unknown as { quinticLoops?: { snapshot(): { frames: number } } }).quinticLoops?.snapshot()
            .frames ?? 0) > 0,
        undefined,
        { timeout: 60_000 },
      );
      expect(page.url()).toBe(`${site.url}?seed=${seeds[7]}&n=600`);
      expect((await snapshot(page)).seed).toBe(seeds[7]);
      expect(await page.evaluate(() => (window as unknown as { __violations: string[] }).__violations)).toEqual([]);
      expect(site.log.filter((l) => l.status !== 200)).toEqual([]);
      expect(foreign).toEqual([]);
      expect(errors).toEqual([]);
      expect(warnings).toEqual([]);
    } finally {
      await context.close();
    }
  });
});
