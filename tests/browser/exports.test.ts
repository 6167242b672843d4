// Each export button downloads a valid file of its kind.

import type { Browser } from "playwright-core";
import { afterAll, beforeAll, describe, expect, inject, it } from "vitest";
import { evenlySpacedPoints, generate, toCSV, toJSON } from "../../src/core/index.ts";
import { launchChromium } from "./support/browser.ts";
import { download, openApp, snapshot, type OpenedPage } from "./support/page.ts";

const base = inject("baseURL");
const seed = "quiet-heron-33";
let browser: Browser;
let app: OpenedPage;

beforeAll(async () => {
  browser = await launchChromium();
  app = await openApp(browser, `${base}?seed=${seed}&r=25`, {
    deviceScaleFactor: 2,
    viewport: { width: 900, height: 640 },
  });
});
afterAll(async () => {
  await app?.close();
  await browser?.close();
});

describe("exports", () => {
  it("Export PNG: a PNG at the canvas's device resolution", async () => {
    const file = await download(app.page, "Export PNG");
    expect(file.name).toBe(`quintic-loop-${seed}.png`);
    expect(file.bytes.subarray(0, 8)).toEqual(Buffer.from([0x89, 0x50, 0x4e, 0x47, 0x0d, 0x0a, 0x1a, 0x0a]));
    const s = await snapshot(app.page);
    expect(file.bytes.readUInt32BE(16)).toBe(s.canvas.width);
    expect(file.bytes.readUInt32BE(20)).toBe(s.canvas.height);
    expect(s.canvas.width).toBe(1800);
  });

  it("Export SVG: a well-formed SVG document with the path and the random points", async () => {
    const file = await download(app.page, "Export SVG");
    expect(file.name).toBe(`quintic-loop-${seed}.svg`);
    const parsed = await app.page.evaluate((text) => {
      const doc = new DOMParser().parseFromString(text, "image/svg+xml");
      return {
        error: doc.querySelector("parsererror") !== null,
        root: doc.documentElement.nodeName,
        paths: doc.querySelectorAll("path").length,
        red: doc.querySelectorAll('g[fill="#dc2626"] circle').length,
      };
    }, file.text);
    expect(parsed).toEqual({ error: false, root: "svg", paths: 1, red: 25 });
  });

  it("Export JSON: the core's toJSON of the current state", async () => {
    const file = await download(app.page, "Export JSON");
    expect(file.name).toBe(`quintic-loop-${seed}.json`);
    expect(file.text).toBe(toJSON(generate({ randPointCount: 25 }, seed)));
    expect(JSON.parse(file.text).randomPoints).toHaveLength(25);
  });

  it("Export CSV: the random points, or evenly spaced points when selected", async () => {
    const random = await download(app.page, "Export CSV");
    expect(random.name).toBe(`quintic-loop-${seed}-random.csv`);
    const rows = random.text.trim().split("\n");
    expect(rows[0]).toBe("x,y,t,s");
    expect(rows).toHaveLength(26);
    expect(rows.slice(1).every((row) => row.split(",").every((v) => Number.isFinite(Number(v))))).toBe(true);

    await app.page
      .locator(".lil-gui .lil-controller", { hasText: "CSV points" })
      .locator("select")
      .selectOption({ label: "evenly spaced points" });
    const m = app.page.locator(".lil-gui .lil-controller", { hasText: "evenly spaced m" }).locator("input");
    await m.fill("50");
    await m.press("Enter");
    const even = await download(app.page, "Export CSV");
    expect(even.name).toBe(`quintic-loop-${seed}-even-50.csv`);
    expect(even.text).toBe(toCSV(evenlySpacedPoints(generate({ randPointCount: 25 }, seed).contour, 50)));
    expect(app.errors).toEqual([]);
  });
});
