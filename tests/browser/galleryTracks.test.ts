// gallery.html?track=… (issue 17): every tile is the seed's track from core's generateTrack, its
// edges and start line drawn by the renderer's track painter; a seed with no valid track says "no track" instead of waiting; bad
// track keys are the link's sentences and the tiles are ordinary loops. And the first page is the
// same pixels whether the page or its worker computed a tile (issue 21).

import type { Browser, BrowserContextOptions, Page } from "playwright-core";
import { afterAll, beforeAll, describe, expect, inject, it } from "vitest";
import { DEFAULT_PARAMS, generateTrack, trackEdges, type ContourParams } from "../../src/core/index.ts";
import { DEFAULT_FROM, PAGE_SIZE, gallerySeeds } from "../../src/gallery/seeds.ts";
import { TILE_MARGIN } from "../../src/gallery/loopLine.ts";
import { deviceTransform, fitView, themeFor, trackColours } from "../../src/render/index.ts";
import { launchChromium } from "./support/browser.ts";
import { watchConsole } from "./support/widget.ts";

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
  by: "page" | "worker" | null;
}

async function open(
  query: string,
  options: BrowserContextOptions = {},
  init?: () => void,
): Promise<{ page: Page; errors: string[]; close(): Promise<void> }> {
  const context = await browser.newContext({ viewport: { width: 1280, height: 900 }, ...options });
  if (init) await context.addInitScript(init);
  const page = await context.newPage();
  const { errors } = await watchConsole(page);
  await page.goto(`${base}gallery.html${query}`);
  await page.waitForSelector("#tiles[data-first-page=drawn]", { state: "attached", timeout: 60_000 });
  return { page, errors, close: () => context.close() };
}

const tiles = (page: Page): Promise<TileInfo[]> =>
  page.evaluate(() => (window as unknown as { quinticGallery: { tiles(): TileInfo[] } }).quinticGallery.tiles());

const hashes = (page: Page, count: number): Promise<string[]> =>
  page.evaluate((n) => {
    const canvases = [...document.querySelectorAll<HTMLCanvasElement>("#tiles .picture canvas:first-child")];
    return canvases.slice(0, n).map((canvas) => {
      const data = canvas.getContext("2d")!.getImageData(0, 0, canvas.width, canvas.height).data;
      let h = 0x811c9dc5;
      for (let i = 0; i < data.length; i++) h = Math.imul(h ^ data[i], 0x01000193);
      return `${canvas.width}x${canvas.height}:${(h >>> 0).toString(16)}`;
    });
  }, count);

const hrefs = (page: Page) =>
  page.locator("#tiles a").evaluateAll((links) => links.map((a) => a.getAttribute("href") ?? ""));

/** No Worker at all (as under a policy that forbids them): the page computes every tile. */
function noWorkers(): void {
  Object.defineProperty(window, "Worker", {
    value: class {
      constructor() {
        throw new Error("no workers here");
      }
    },
  });
}

describe("gallery.html with tracks", () => {
  it("?track=20&gap=10 draws each seed's track: its start line where core's generateTrack puts it", async () => {
    const g = await open("?n=6&track=20&gap=10");
    try {
      const { page } = g;
      const seeds = gallerySeeds(DEFAULT_FROM, 0, PAGE_SIZE);
      const first = await tiles(page);
      expect(first.map((t) => t.seed)).toEqual(seeds);
      expect(first.every((t) => t.painted && t.state === "drawn")).toBe(true);
      expect(await hrefs(page)).toEqual(seeds.map((seed) => `./?seed=${seed}&n=6&track=20&gap=10`));
      expect(await page.locator("#summary").textContent()).toContain("Tracks of width 20, gap 10");
      expect(await page.locator("#app-link").getAttribute("href")).toBe("./?n=6&track=20&gap=10");
      const label = await page.locator("#tiles a").first().getAttribute("aria-label");
      expect(label).toBe(`Track seed ${seeds[0]}, n = 6, width 20`);
      expect(new Set(await hashes(page, PAGE_SIZE)).size).toBe(PAGE_SIZE);

      // Where the core, in Node, puts the track: both edges w/2 either side of the centre line
      // are drawn in ink (the edge colour) along the loop, and the start/finish line (plain or
      // chequered, the renderer's choice) in its dark colours at the start pose. Each checked as
      // the darkest pixel near the point, so that antialiasing and the line's style do not matter.
      const params: ContourParams = { ...DEFAULT_PARAMS, viaPointCount: 6 };
      const light = themeFor(false);
      const rgb = (hex: string) => [1, 3, 5].map((k) => parseInt(hex.slice(k, k + 2), 16));
      const close = (p: number[], hex: string, by: number) => rgb(hex).every((v, c) => Math.abs(p[c] - v) < by);
      const lines = trackColours(light);
      for (const k of [0, 4, 9, 13, 18, 23]) {
        const { contour, track } = generateTrack(params, seeds[k], { width: 20, gap: 10 });
        const box = contour.bounds;
        const grown = { minX: box.minX - 10, minY: box.minY - 10, maxX: box.maxX + 10, maxY: box.maxY + 10 };
        const probe = await page.evaluate((i) => {
          const picture = document.querySelectorAll<HTMLElement>("#tiles .picture")[i];
          const canvas = picture.querySelector("canvas")!;
          const r = picture.getBoundingClientRect();
          return { width: r.width, height: r.height, w: canvas.width };
        }, k);
        const viewport = { width: probe.width, height: probe.height, dpr: probe.w / probe.width };
        const [a, d, e, f] = deviceTransform(fitView(grown, viewport, TILE_MARGIN), viewport);
        const edges = trackEdges(contour, 20, 16);
        const points: [number, number][] = [[a * track.start.x + e, d * track.start.y + f]];
        for (let j = 0; j < 16; j += 3) {
          points.push([a * edges.left[2 * j] + e, d * edges.left[2 * j + 1] + f]);
          points.push([a * edges.right[2 * j] + e, d * edges.right[2 * j + 1] + f]);
        }
        const darkest = await page.evaluate(
          ([i, pts]) => {
            const canvas = document.querySelectorAll<HTMLCanvasElement>("#tiles .picture canvas:first-child")[i];
            const ctx = canvas.getContext("2d")!;
            // 3 × 3 at the start pose (the edges are 2 px away there), 5 × 5 on the edges.
            return pts.map(([px, py], n) => {
              const r = n === 0 ? 1 : 2;
              const data = ctx.getImageData(Math.round(px) - r, Math.round(py) - r, 2 * r + 1, 2 * r + 1).data;
              let best = [255, 255, 255];
              for (let q = 0; q < data.length; q += 4)
                if (data[q] + data[q + 1] + data[q + 2] < best[0] + best[1] + best[2])
                  best = [data[q], data[q + 1], data[q + 2]];
              return best;
            });
          },
          [k, points] as const,
        );
        const [start, ...onEdges] = darkest;
        expect(close(start, lines.chequerDark, 40) || close(start, light.text, 40), `tile ${k} start ${start}`).toBe(
          true,
        );
        for (const p of onEdges) expect(close(p, lines.edge, 90), `tile ${k} edge ${p}`).toBe(true);
      }
      expect(g.errors).toEqual([]);
    } finally {
      await g.close();
    }
  });

  it("a seed with no valid track says “no track” (with the core's sentence) instead of waiting", async () => {
    // κ max 10⁻⁶ with n = 3: no draw can be that straight, so every seed fails its 1 000 draws.
    const g = await open("?n=3&track=1&kmax=0.000001");
    try {
      const { page } = g;
      const all = await tiles(page);
      expect(all.map((t) => t.state)).toEqual(Array(PAGE_SIZE).fill("no-track"));
      expect(all.every((t) => !t.painted)).toBe(true);
      const states = await page.locator("#tiles .state").allTextContents();
      expect(states).toEqual(Array(PAGE_SIZE).fill("no track"));
      const link = page.locator("#tiles a").first();
      expect(await link.getAttribute("aria-label")).toMatch(
        /^Track seed [a-z]+-[a-z]+-\d\d, n = 3, width 1: no valid track$/,
      );
      expect(await link.getAttribute("title")).toMatch(/^no valid track for seed .* in 1000 attempts: /);
      expect(await page.locator("body").innerText()).not.toContain("NaN");
      expect(g.errors).toEqual([]);
    } finally {
      await g.close();
    }
  });

  it("bad track keys give the link's sentences, and the tiles are the seeds' ordinary loops", async () => {
    const g = await open("?track=abc&gap=-1&kmax=0.01");
    try {
      const { page } = g;
      const notice = page.getByRole("alert");
      await expect.poll(() => notice.isVisible()).toBe(true);
      const text = (await notice.textContent()) ?? "";
      expect(text).toContain("This link had values that were corrected:");
      expect(text).toContain("is not a number (allowed: 0 < track ≤ 100000); ignored, not a track");
      expect(text).toContain("gap=-1 is out of range (allowed: 0 ≤ gap ≤ 100000); ignored, using gap=0");
      expect(text).toContain("kmax ignored: they apply only to a track of width track, and track is not valid");
      const seeds = gallerySeeds(DEFAULT_FROM, 0, PAGE_SIZE);
      expect(await hrefs(page)).toEqual(seeds.map((seed) => `./?seed=${seed}`));
      expect((await tiles(page)).every((t) => t.state === "drawn")).toBe(true);
      expect(await page.locator("#summary").textContent()).toMatch(/^Loops from/);
      expect(await page.locator("body").innerText()).not.toContain("NaN");
    } finally {
      await g.close();
    }
    // A track that cannot be (n past 100) is refused before any attempt, with the sentence.
    const h = await open("?n=200&track=20");
    try {
      const text = (await h.page.getByRole("alert").textContent()) ?? "";
      expect(text).toContain("a track needs n from 3 to 100, got n=200; track ignored, not a track");
      expect((await hrefs(h.page))[0]).toMatch(/^\.\/\?seed=[^&]+&n=200$/);
    } finally {
      await h.close();
    }
  });
});

describe("gallery.html: the page and its worker draw the same tiles", () => {
  it("n = 600 (every tile from the worker) is the same pixels as with no worker (every tile on the page)", async () => {
    const withWorker = await open("?n=600");
    const without = await open("?n=600", {}, noWorkers);
    try {
      const a = await tiles(withWorker.page);
      const b = await tiles(without.page);
      expect(a.every((t) => t.by === "worker")).toBe(true);
      expect(b.every((t) => t.by === "page")).toBe(true);
      expect(await hashes(withWorker.page, PAGE_SIZE)).toEqual(await hashes(without.page, PAGE_SIZE));
      expect(withWorker.errors).toEqual([]);
      expect(without.errors).toEqual([]);
    } finally {
      await withWorker.close();
      await without.close();
    }
  });

  it("the first page at the defaults, shared with workers or not, is the same pixels", async () => {
    // Workers share the first page only with cores to spare: 8 here, so they do when ready in time.
    const shared = await open("", { deviceScaleFactor: 2 }, () =>
      Object.defineProperty(navigator, "hardwareConcurrency", { get: () => 8 }),
    );
    const alone = await open("", { deviceScaleFactor: 2 }, noWorkers);
    try {
      const a = await tiles(shared.page);
      expect(a.every((t) => t.by === "page" || t.by === "worker")).toBe(true);
      expect((await tiles(alone.page)).every((t) => t.by === "page")).toBe(true);
      expect(await hashes(shared.page, PAGE_SIZE)).toEqual(await hashes(alone.page, PAGE_SIZE));
    } finally {
      await shared.close();
      await alone.close();
    }
  });
});

describe("gallery.html: tiles in view first", () => {
  it("after a jump down the list, the tiles in view are drawn before those only near it", async () => {
    const g = await open("");
    try {
      const { page } = g;
      // Clicked in the page, not by the pointer, which would scroll down to the button first.
      for (let k = 0; k < 4; k++) await page.evaluate(() => document.getElementById("more")!.click());
      await expect.poll(async () => (await tiles(page)).length).toBe(5 * PAGE_SIZE);
      expect(await page.evaluate(() => scrollY)).toBe(0);
      // Whatever is near the top is drawn by now; then note the order tiles are drawn in.
      await expect.poll(async () => (await tiles(page)).filter((t) => t.state === "computing").length).toBe(0);
      // Tiles near the old view (within a viewport's height of it) may still be finishing.
      const nearTop = await page.evaluate(() =>
        [...document.querySelectorAll("#tiles li")]
          .map((li, i) => ({ i, r: li.getBoundingClientRect() }))
          .filter(({ r }) => r.top < 2 * innerHeight)
          .map(({ i }) => i),
      );
      expect(nearTop).not.toContain(90);
      await page.evaluate(() => {
        const order: number[] = [];
        (window as unknown as { __drawn: number[] }).__drawn = order;
        const items = [...document.querySelectorAll("#tiles li")];
        new MutationObserver((records) => {
          for (const r of records) {
            const item = r.target as HTMLElement;
            if (item.dataset.state === "drawn") order.push(items.indexOf(item));
          }
        }).observe(document.querySelector("#tiles")!, {
          subtree: true,
          attributes: true,
          attributeFilter: ["data-state"],
        });
        document.querySelectorAll("#tiles li")[110].scrollIntoView({ block: "center" });
      });
      const inView = await page.evaluate(() =>
        [...document.querySelectorAll("#tiles li")]
          .map((li, i) => ({ i, r: li.getBoundingClientRect() }))
          .filter(({ r }) => r.bottom > 0 && r.top < innerHeight)
          .map(({ i }) => i),
      );
      expect(inView).toContain(110);
      await expect
        .poll(async () => (await tiles(page)).filter((t, i) => inView.includes(i) && t.painted).length, {
          timeout: 30_000,
        })
        .toBe(inView.length);
      const drawn = (await page.evaluate(() => (window as unknown as { __drawn: number[] }).__drawn)).filter(
        (i) => !nearTop.includes(i),
      );
      // None was drawn before the jump; then the ones in view came first, the near ones after.
      expect(drawn.length).toBeGreaterThan(inView.length);
      expect([...drawn.slice(0, inView.length)].sort((a, b) => a - b)).toEqual(inView);
      expect(g.errors).toEqual([]);
    } finally {
      await g.close();
    }
  });
});
