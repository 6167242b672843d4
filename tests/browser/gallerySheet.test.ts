// The gallery's "Export plot sheet" (issue 20): the loops of the tiles in view on one A4 landscape
// plotter page, a layer each named by its seed, each seed as a single-stroke label (open paths,
// no <text>) when "seed labels" is ticked. The file is read back with the browser's XML parser.

import type { Browser, Page } from "playwright-core";
import { readFile } from "node:fs/promises";
import { afterAll, beforeAll, describe, expect, inject, it } from "vitest";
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

interface Sheet {
  width: string | null;
  layers: { label: string | null; paths: { d: string; fill: string | null }[] }[];
  texts: number;
}

/** Clicks the button and reads the saved file in the page's own XML parser. */
async function exportSheet(page: Page): Promise<{ name: string; sheet: Sheet }> {
  const [download] = await Promise.all([
    page.waitForEvent("download"),
    page.getByRole("button", { name: "Export plot sheet" }).click(),
  ]);
  const text = await readFile((await download.path())!, "utf8");
  const sheet = await page.evaluate((svg) => {
    const doc = new DOMParser().parseFromString(svg, "image/svg+xml");
    if (doc.querySelector("parsererror")) throw new Error("not well-formed");
    const INK = "http://www.inkscape.org/namespaces/inkscape";
    return {
      width: doc.documentElement.getAttribute("width"),
      layers: [...doc.querySelectorAll("g")].map((g) => ({
        label: g.getAttributeNS(INK, "label"),
        paths: [...g.querySelectorAll("path")].map((p) => ({
          d: p.getAttribute("d") ?? "",
          fill: p.getAttribute("fill"),
        })),
      })),
      texts: doc.querySelectorAll("text, tspan").length,
    };
  }, text);
  return { name: download.suggestedFilename(), sheet };
}

/** The seeds of the tiles whose picture is in the viewport. */
const seedsInView = (page: Page): Promise<string[]> =>
  page.evaluate(() =>
    [...document.querySelectorAll<HTMLElement>("#tiles li")]
      .filter((li) => {
        const r = li.getBoundingClientRect();
        return r.bottom > 0 && r.top < innerHeight && r.right > 0 && r.left < innerWidth;
      })
      .map((li) => li.querySelector(".seed")!.textContent ?? ""),
  );

describe("gallery.html: Export plot sheet", () => {
  it("saves the tiles in view as one sheet, a layer each named by its seed, labelled in single strokes", async () => {
    const context = await browser.newContext({ viewport: { width: 1000, height: 700 }, acceptDownloads: true });
    try {
      const page = await context.newPage();
      const { errors } = await watchConsole(page);
      await page.goto(`${base}gallery.html?n=6&from=plot-room`);
      await page.waitForSelector("#tiles[data-first-page=drawn]", { state: "attached", timeout: 60_000 });
      await page.evaluate(() => window.scrollBy(0, 260));
      await page.waitForFunction(() => document.querySelector("#tiles li")!.getBoundingClientRect().bottom < 0);
      const inView = await seedsInView(page);
      expect(inView.length).toBeGreaterThan(3);
      expect(inView.length).toBeLessThan(24);

      const { name, sheet } = await exportSheet(page);
      expect(name).toBe("quintic-loops-sheet-plot-room.svg");
      expect(sheet.width).toBe("297mm");
      expect(sheet.texts).toBe(0);
      expect(sheet.layers.map((l) => l.label)).toEqual(inView);
      for (const layer of sheet.layers) {
        expect(layer.paths).toHaveLength(2);
        expect(layer.paths.every((p) => p.fill === "none")).toBe(true);
        expect(layer.paths[1].d).toMatch(/^(?:[ML]-?[\d.]+ -?[\d.]+)+$/);
      }
      await expect
        .poll(() => page.locator("#sheet-status").textContent())
        .toBe(`Plot sheet of ${inView.length} loops saved.`);

      // Without labels: one path a layer.
      await page.getByLabel("seed labels").uncheck();
      const plain = (await exportSheet(page)).sheet;
      expect(plain.layers.map((l) => l.label)).toEqual(inView);
      expect(plain.layers.every((l) => l.paths.length === 1)).toBe(true);
      expect(errors).toEqual([]);
    } finally {
      await context.close();
    }
  });

  it("leaves out the tiles with no valid track, and says so when none is left", async () => {
    const context = await browser.newContext({ viewport: { width: 1000, height: 700 }, acceptDownloads: true });
    try {
      const page = await context.newPage();
      await page.goto(`${base}gallery.html?n=3&track=1&kmax=0.000001`);
      await page.waitForSelector("#tiles[data-first-page=drawn]", { state: "attached", timeout: 60_000 });
      await page.getByRole("button", { name: "Export plot sheet" }).click();
      await expect
        .poll(() => page.locator("#sheet-status").textContent(), { timeout: 30_000 })
        .toBe("None of the tiles in view has a valid track: there is nothing to plot.");
      expect(await page.getByRole("button", { name: "Export plot sheet" }).isEnabled()).toBe(true);
    } finally {
      await context.close();
    }
  });
});
