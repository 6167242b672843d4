// The loop for real work, in the app: the trajectory and coefficient tables, the plotter SVG,
// the lap duration, the speed and curvature plots and the figures that move the tracing point.

import type { Browser, Page } from "playwright-core";
import { afterAll, beforeAll, describe, expect, inject, it } from "vitest";
import {
  contourStats,
  fileMetadata,
  generate,
  toCoefficientCSV,
  toSVG,
  toTrajectoryCSV,
  toTrajectoryJSON,
} from "../../src/core/index.ts";
import { launchChromium } from "./support/browser.ts";
import { canvasColours, download, openApp, snapshot, type OpenedPage } from "./support/page.ts";

const base = inject("baseURL");
const seed = "working-loop-8";
const generated = generate({ viaPointCount: 6, stepSize: 4 }, seed);
const { contour } = generated;
let browser: Browser;
let app: OpenedPage;

beforeAll(async () => {
  browser = await launchChromium();
  app = await openApp(browser, `${base}?seed=${seed}&n=6&T=4`, {
    reducedMotion: "reduce",
    viewport: { width: 1280, height: 900 },
  });
});
afterAll(async () => {
  await app?.close();
  await browser?.close();
});

function field(page: Page, label: string) {
  return page.locator(".lil-gui .lil-controller", { hasText: label });
}

async function openFolder(page: Page, title: string): Promise<void> {
  const folder = page.locator(".lil-gui .lil-title", { hasText: title }).first();
  if ((await folder.getAttribute("aria-expanded")) !== "true") await folder.click();
}

async function type(page: Page, label: string, value: string): Promise<void> {
  const input = field(page, label).locator("input").first();
  await input.fill(value);
  await input.press("Enter");
}

function canvasPicture(page: Page, id: string): Promise<{ url: string; inked: number }> {
  return page.$eval(`#${id}`, (canvas) => {
    const c = canvas as HTMLCanvasElement;
    const data = c.getContext("2d")!.getImageData(0, 0, c.width, c.height).data;
    let inked = 0;
    for (let k = 3; k < data.length; k += 4) if (data[k] > 0) inked++;
    return { url: c.toDataURL(), inked };
  });
}

describe("trajectory, coefficients and plotter exports", () => {
  it("Export trajectory CSV: SPEC's table at the chosen rows and spacing, the bytes core writes", async () => {
    const { page } = app;
    await openFolder(page, "Trajectory table");
    await type(page, "rows", "500");
    await field(page, "rows").locator("select").selectOption({ label: "by arc length (s evenly spaced)" });
    const file = await download(page, "Export trajectory CSV");
    expect(file.name).toBe(`quintic-loop-${seed}-trajectory-500-by-length.csv`);
    expect(file.text).toBe(toTrajectoryCSV(contour, { count: 500, by: "length", duration: contour.period }));
    expect(file.text.split("\n")[0]).toBe("t,s,x,y,vx,vy,ax,ay,jx,jy,speed,curvature");
  });

  it("a lap duration rescales time in the JSON table and shows in the readout; letters are refused, out of range corrected", async () => {
    const { page } = app;
    await openFolder(page, "Analysis");
    await type(page, "lap duration (s)", "60");
    await expect.poll(() => page.locator("#readout").innerText()).toContain("lap 60.00 s");
    const file = await download(page, "Export trajectory JSON");
    expect(file.text).toBe(toTrajectoryJSON(generated, { count: 500, by: "length", duration: 60 }));
    const rows = JSON.parse(file.text).rows as number[][];
    expect(rows).toHaveLength(500);

    await type(page, "lap duration (s)", "abc");
    await expect
      .poll(() => page.locator("#toast").innerText())
      .toContain('lap duration (s): "abc" is not a number; keeping 60 (allowed: a number from');
    expect((await download(page, "Export trajectory JSON")).text).toBe(file.text);
    await type(page, "lap duration (s)", "-3");
    await expect
      .poll(() => page.locator("#toast").innerText())
      .toContain(`lap duration (s): -3 is out of range; using ${24 / 1e9} (allowed: a number from ${24 / 1e9}`);
    await page.getByRole("button", { name: "lap = n·T", exact: true }).click();
    await expect.poll(() => page.locator("#readout").innerText()).not.toContain("lap ");
  });

  it("Export coefficients CSV: one row per segment and coordinate, as core writes it", async () => {
    const file = await download(app.page, "Export coefficients CSV");
    expect(file.name).toBe(`quintic-loop-${seed}-coefficients.csv`);
    expect(file.text).toBe(toCoefficientCSV(contour));
    expect(file.text.trim().split("\n")).toHaveLength(1 + 2 * 6);
  });

  it("Export plotter SVG: the page's true size in mm, its viewBox, one closed path", async () => {
    const { page } = app;
    await openFolder(page, "Plotter SVG");
    await field(page, "paper").locator("select").selectOption("A3");
    await field(page, "orientation").locator("select").selectOption("portrait");
    await type(page, "pen width (mm)", "0.5");
    const file = await download(page, "Export plotter SVG");
    expect(file.name).toBe(`quintic-loop-${seed}-A3-portrait.svg`);
    // The core's page, with the loop's link and JSON in its metadata (issue 20), and nothing else added.
    const options = { size: "A3", orientation: "portrait", margin: 15, fit: true, strokeWidth: 0.5, seam: 0 } as const;
    expect(file.text).toBe(toSVG(contour, { ...options, metadata: fileMetadata(generated, base) }));
    expect(file.text.replace(/<metadata[\s\S]*<\/metadata>\n/, "")).toBe(toSVG(contour, options));
    // Its plot time, written in the metadata, is said beside the export.
    await expect
      .poll(() => page.locator("#toast").innerText())
      .toMatch(
        /^Saved quintic-loop-working-loop-8-A3-portrait\.svg: pen down \d+\.\d\d m, pen up \d+\.\d\d m, about \d+ (min \d+ )?s at the AxiDraw's defaults$/,
      );
    const parsed = await page.evaluate((text) => {
      const doc = new DOMParser().parseFromString(text, "image/svg+xml");
      const svg = doc.documentElement;
      return {
        error: doc.querySelector("parsererror") !== null,
        size: [svg.getAttribute("width"), svg.getAttribute("height"), svg.getAttribute("viewBox")],
        paths: doc.querySelectorAll("path").length,
        fill: doc.querySelector("path")?.getAttribute("fill"),
      };
    }, file.text);
    expect(parsed).toEqual({ error: false, size: ["297mm", "420mm", "0 0 297 420"], paths: 1, fill: "none" });

    await type(page, "margin (mm)", "500");
    await expect
      .poll(() => page.locator("#toast").innerText())
      .toContain("margin (mm): 500 is out of range; using 200 (allowed: a number from 0 to 200)");
    expect(app.errors).toEqual([]);
  });
});

describe("speed, curvature and the figures", () => {
  it("colours the loop by speed or curvature, with a legend of the range", async () => {
    const { page } = app;
    const legend = page.locator("#colour-legend");
    expect(await legend.isVisible()).toBe(false);
    const plain = await canvasColours(page);
    await openFolder(page, "Display");
    await field(page, "colour by").locator("select").selectOption({ label: "speed |v|" });
    await expect.poll(() => legend.isVisible()).toBe(true);
    const stats = contourStats(contour);
    const text = await legend.innerText();
    expect(text).toContain("speed");
    expect(text).toContain(String(Number(stats.maxSpeed.value.toPrecision(3))));
    await expect.poll(() => canvasColours(page)).toBeGreaterThan(plain + 10);
    await field(page, "colour by").locator("select").selectOption({ label: "curvature κ" });
    await expect.poll(() => legend.innerText()).toContain("curvature");
    await field(page, "colour by").locator("select").selectOption({ label: "one colour" });
    await expect.poll(() => legend.isVisible()).toBe(false);
  });

  it("plots speed and curvature, against t or against s", async () => {
    const { page } = app;
    await page.locator("#analysis-details summary").click();
    await expect.poll(async () => (await canvasPicture(page, "analysis-canvas")).inked).toBeGreaterThan(1000);
    const byTime = await canvasPicture(page, "analysis-canvas");
    await page.locator("#against-length").check();
    await expect.poll(async () => (await canvasPicture(page, "analysis-canvas")).url).not.toBe(byTime.url);
  });

  it("lists contourStats' figures; clicking one moves the tracing point there", async () => {
    const { page } = app;
    await page.locator("#stats-details summary").click();
    const stats = contourStats(contour);
    const button = page
      .locator("#stats-body dd", { has: page.locator("button") })
      .nth(0)
      .locator("button");
    await expect.poll(() => button.count()).toBe(1);
    expect(await page.locator("#stats-body dd").nth(9).innerText()).toBe(String(stats.selfIntersections));
    expect(Number(await button.getAttribute("data-t"))).toBe(stats.maxSpeed.t);
    await button.click();
    await expect.poll(async () => (await snapshot(page)).t).toBe(stats.maxSpeed.t);
    expect((await snapshot(page)).playing).toBe(false);

    const radius = page.locator("#stats-body dd").nth(8).locator("button");
    expect(Number(await radius.getAttribute("data-t"))).toBe(stats.minRadius.t);
    await radius.click();
    await expect.poll(async () => (await snapshot(page)).t).toBe(stats.minRadius.t);
    expect(app.errors).toEqual([]);
  });
});
