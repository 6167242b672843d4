// Issue 18 in the app: the Drive folder. The limits are fields whose finished typing goes out as
// one command (the link carries them, Undo takes them back); a bad value is refused with the
// sentence naming it and the range, and nothing changes; the lap time is core's; the tracing
// point can follow the retimed pace; v(s) is plotted; the retimed files are core's and
// src/formats' own, byte for byte or read back by an independent parser.

import type { Browser, Page } from "playwright-core";
import { afterAll, beforeAll, describe, expect, inject, it } from "vitest";
import { parse as parseYAML } from "yaml";
import {
  fromFile,
  fromJSON,
  generate,
  retime,
  toJSON,
  toRetimedCSV,
  toRetimedJSON,
  type RetimeLimits,
} from "../../src/core/index.ts";
import { toCrazyflieCSV, toRetimedCrazyflieCSV, toRosPathYAML, toTumRaceline } from "../../src/formats/index.ts";
import { formatValue } from "../../src/render/index.ts";
import { launchChromium } from "./support/browser.ts";
import { canvasImage, download, openApp, type OpenedPage } from "./support/page.ts";

const base = inject("baseURL");
const seed = "drive-lap-7";
const generated = generate({ viaPointCount: 5 }, seed);
const { contour } = generated;
let browser: Browser;
let app: OpenedPage;

type DriveState = { limits: RetimeLimits | null; lapTime: number | null; pacing: string; length: number };
const drive = (page: Page) =>
  page.evaluate(() => (window as unknown as { quinticLoops: { drive(): DriveState } }).quinticLoops.drive());
const toast = (page: Page) => page.locator("#toast").innerText();
const search = (page: Page) => page.evaluate(() => location.search);
const field = (page: Page, key: string) => page.locator(`.drive-${key} input`);

async function type(page: Page, key: string, text: string): Promise<void> {
  const input = field(page, key);
  await input.fill(text);
  await input.press("Enter");
}

beforeAll(async () => {
  browser = await launchChromium();
  // The laptop size, where the status line wraps (the colour legend once sat over it).
  app = await openApp(browser, `${base}?seed=${seed}&n=5&vmax=30&alat=9.81`, {
    reducedMotion: "reduce",
    viewport: { width: 1366, height: 768 },
  });
  await app.page.locator(".drive-folder").waitFor();
  await app.page.locator(".drive-folder > .lil-title").click();
});
afterAll(async () => {
  await app?.close();
  await browser?.close();
});

describe("the Drive folder", () => {
  it("opens a link's limits: the fields, the lap time (core's), the readout", async () => {
    const { page } = app;
    expect(await field(page, "vmax").inputValue()).toBe("30");
    expect(await field(page, "alat").inputValue()).toBe("9.81");
    expect(await field(page, "along").inputValue()).toBe("");
    const state = await drive(page);
    expect(state.limits).toEqual({ vmax: 30, alat: 9.81 });
    expect(state.length).toBe(contour.length);
    const lap = retime(contour, { vmax: 30, alat: 9.81 }).lapTime;
    expect(state.lapTime).toBe(lap);
    await expect
      .poll(() => page.locator(".drive-lap").innerText())
      .toContain(`Retimed lap ${Number(lap.toPrecision(4))} s`);
    await expect.poll(() => page.locator("#readout").innerText()).toContain(`driven lap ${lap.toFixed(2)} s`);
  });

  it("plots v(s) in the folder", async () => {
    const { page } = app;
    const colours = () =>
      page.evaluate(() => {
        const canvas = document.querySelector<HTMLCanvasElement>("canvas.drive-plot")!;
        if (canvas.width < 10) return 0;
        const data = canvas.getContext("2d")!.getImageData(0, 0, canvas.width, canvas.height).data;
        const seen = new Set<number>();
        for (let i = 0; i < data.length; i += 4)
          if (data[i + 3] > 0) seen.add((data[i] << 16) | (data[i + 1] << 8) | data[i + 2]);
        return seen.size;
      });
    await expect.poll(colours).toBeGreaterThan(4);
    expect(await page.locator("canvas.drive-plot").getAttribute("aria-label")).toContain("Speed profile v(s)");
  });

  it("a typed limit goes into the document and the link; Undo takes it back", async () => {
    const { page } = app;
    await type(page, "along", "3");
    await expect.poll(async () => (await drive(page)).limits).toEqual({ vmax: 30, alat: 9.81, along: 3 });
    await expect.poll(() => search(page)).toContain("vmax=30&alat=9.81&along=3");
    expect((await drive(page)).lapTime).toBe(retime(contour, { vmax: 30, alat: 9.81, along: 3 }).lapTime);
    await page.evaluate(() => (document.activeElement as HTMLElement | null)?.blur());
    await page.keyboard.press("Control+z");
    await expect.poll(async () => (await drive(page)).limits).toEqual({ vmax: 30, alat: 9.81 });
    await expect.poll(() => field(page, "along").inputValue()).toBe("");
    await expect.poll(() => search(page)).not.toContain("along");
  });

  for (const [key, text, words] of [
    ["vmax", "0", "vmax (top speed) must be a number from 1e-9 to 1000000000, got 0; keeping 30"],
    ["vmax", "-4", "vmax (top speed) must be a number from 1e-9 to 1000000000, got -4; keeping 30"],
    [
      "alat",
      "fast",
      'alat (lateral acceleration limit) must be a number from 1e-9 to 1000000000, got "fast"; keeping 9.81',
    ],
    ["adec", "1e10", "adec (braking limit) must be a number from 1e-9 to 1000000000, got 10000000000; keeping none"],
  ] as const) {
    it(`${key} = ${text} is refused with the sentence; nothing changes`, async () => {
      const { page } = app;
      const before = await search(page);
      await type(page, key, text);
      await expect.poll(() => toast(page)).toContain(words);
      expect((await drive(page)).limits).toEqual({ vmax: 30, alat: 9.81 });
      await expect.poll(() => field(page, key).inputValue()).toBe(key === "vmax" ? "30" : key === "alat" ? "9.81" : "");
      expect(await search(page)).toBe(before);
    });
  }

  it("grip = ellipse without along is refused whole; with along it applies", async () => {
    const { page } = app;
    await page.locator(".drive-grip select").selectOption({ label: "friction ellipse" });
    await expect.poll(() => toast(page)).toContain("grip=ellipse needs both alat and along");
    expect((await drive(page)).limits).toEqual({ vmax: 30, alat: 9.81 });
    await expect.poll(() => page.locator(".drive-grip select").inputValue()).toBe("box (each limit alone)");
    await type(page, "along", "4");
    await expect.poll(async () => (await drive(page)).limits).toEqual({ vmax: 30, alat: 9.81, along: 4 });
    await page.locator(".drive-grip select").selectOption({ label: "friction ellipse" });
    const limits = { vmax: 30, alat: 9.81, along: 4, grip: "ellipse" } as const;
    await expect.poll(async () => (await drive(page)).limits).toEqual(limits);
    await expect.poll(() => search(page)).toContain("along=4&grip=ellipse");
    expect((await drive(page)).lapTime).toBe(retime(contour, limits).lapTime);
    // Clearing alat would leave an ellipse without its axis: refused whole too.
    await type(page, "alat", "");
    await expect.poll(() => toast(page)).toContain("grip=ellipse needs both alat and along");
    expect((await drive(page)).limits).toEqual(limits);
    await page.locator(".drive-grip select").selectOption({ label: "box (each limit alone)" });
    await expect.poll(async () => (await drive(page)).limits).toEqual({ vmax: 30, alat: 9.81, along: 4 });
  });

  it("pacing “retimed” moves the tracing point at the retimed pace", async () => {
    const { page } = app;
    const pacing = page
      .locator(".lil-gui .lil-controller")
      .filter({ has: page.locator(".lil-name", { hasText: /^pacing$/ }) })
      .locator("select");
    await pacing.selectOption({ label: "retimed (the Drive limits)" });
    await expect.poll(async () => (await drive(page)).pacing).toBe("retimed");
    const t0 = await page.evaluate(
      () => (window as unknown as { quinticLoops: { snapshot(): { t: number } } }).quinticLoops.snapshot().t,
    );
    await page.getByRole("button", { name: /^Play \(space\)$/ }).click();
    await expect
      .poll(() =>
        page.evaluate(
          () => (window as unknown as { quinticLoops: { snapshot(): { t: number } } }).quinticLoops.snapshot().t,
        ),
      )
      .not.toBe(t0);
    await page.getByRole("button", { name: /^Pause \(space\)$/ }).click();
  });

  describe("the retimed files", () => {
    const limits = { vmax: 30, alat: 9.81, along: 4 };
    const rows = { count: 1000, by: "time" } as const;
    beforeAll(async () => {
      const files = app.page.locator(".drive-folder .lil-title", { hasText: "Retimed files" });
      if ((await files.getAttribute("aria-expanded")) === "false") await files.click();
    });

    it("Export retimed CSV: core's table, byte for byte", async () => {
      const file = await download(app.page, "Export retimed CSV");
      expect(file.name).toBe(`quintic-loop-${seed}-retimed-1000-by-time.csv`);
      expect(file.text).toBe(toRetimedCSV(contour, limits, rows));
    });

    it("Export retimed JSON: core's document, with the limits and the lap time", async () => {
      const file = await download(app.page, "Export retimed JSON");
      expect(file.text).toBe(toRetimedJSON(generated, limits, rows));
      expect(JSON.parse(file.text).retime.lapTime).toBe(retime(contour, limits).lapTime);
    });

    it("Export TUM raceline: the formats' rows, read back as semicolon CSV", async () => {
      const file = await download(app.page, "Export TUM raceline");
      const expected = toTumRaceline(contour, limits, { count: 1000 });
      const read = (text: string) =>
        text
          .trim()
          .split("\n")
          .filter((line) => !line.startsWith("#"))
          .map((line) => line.split(";").map((cell) => Number(cell.trim())));
      const got = read(file.text),
        want = read(expected);
      expect(got.length).toBe(want.length);
      for (let r = 0; r < want.length; r++)
        for (let c = 0; c < want[r].length; c++)
          expect(Math.abs(got[r][c] - want[r][c])).toBeLessThanOrEqual(1e-12 * (1 + Math.abs(want[r][c])));
    });

    it("Export ROS 2 Path YAML: parsed as YAML, the retimed lap's poses", async () => {
      const file = await download(app.page, "Export ROS 2 Path YAML");
      expect(file.name).toBe(`quintic-loop-${seed}-ros-path-retimed.yaml`);
      const got = parseYAML(file.text);
      const want = parseYAML(toRosPathYAML(contour, { ...rows, limits }));
      expect(got.poses.length).toBe(1000);
      expect(got.poses.map((p: { pose: { position: unknown } }) => p.pose.position)).toEqual(
        want.poses.map((p: { pose: { position: unknown } }) => p.pose.position),
      );
    });

    it("Export Crazyflie CSV: the retimed lap's fitted pieces, the formats' file, with the fit's errors said", async () => {
      const file = await download(app.page, "Export Crazyflie CSV");
      const fit = toRetimedCrazyflieCSV(contour, limits);
      expect(file.name).toBe(`quintic-loop-${seed}-crazyflie-retimed.csv`);
      // The formats' numbers are correct to rounding, not bit-identical across engines (src/formats):
      // the same pieces, and the same positions along each to far below the fit's own error.
      const read = (csv: string) =>
        csv
          .trim()
          .split("\n")
          .slice(1)
          .map((line) => line.split(",").map(Number));
      const got = read(file.text),
        want = read(fit.csv);
      expect(got.length).toBe(want.length);
      const at = (c: number[], tau: number) => c.reduceRight((v, a) => v * tau + a, 0);
      for (let k = 0; k < want.length; k++) {
        expect(got[k][0]).toBe(want[k][0]);
        for (let j = 0; j <= 8; j++) {
          const tau = (j / 8) * want[k][0];
          for (const o of [1, 9]) {
            const g = at(got[k].slice(o, o + 8), tau),
              w = at(want[k].slice(o, o + 8), tau);
            expect(Math.abs(g - w)).toBeLessThan(1e-9 * 2000);
          }
        }
      }
      await expect.poll(() => toast(app.page)).toContain(`${fit.pieceCount} fitted pieces, position within`);
    });
  });

  it("colour by retimed speed: the legend spans the retimed lap's speeds and follows the limits", async () => {
    const { page } = app;
    const legend = page.locator("#colour-legend");
    const display = page.locator(".lil-gui .lil-title", { hasText: /^Display$/ });
    if ((await display.getAttribute("aria-expanded")) === "false") await display.click();
    const colourBy = page
      .locator(".lil-gui .lil-controller")
      .filter({ has: page.locator(".lil-name", { hasText: /^colour by$/ }) })
      .locator("select");
    const plain = await canvasImage(page);
    await colourBy.selectOption({ label: "retimed speed (Drive)" });
    await expect.poll(() => legend.isVisible()).toBe(true);
    // Below the status line, overlapping none of it (it once sat over the wrapped line).
    const overlaps = await page.evaluate(() => {
      const l = document.getElementById("colour-legend")!.getBoundingClientRect();
      return [...document.querySelectorAll("#status > *:not(#colour-legend)")]
        .map((e) => e.getBoundingClientRect())
        .filter((r) => r.width > 0 && r.left < l.right && l.left < r.right && r.top < l.bottom && l.top < r.bottom)
        .length;
    });
    expect(overlaps).toBe(0);
    const ends = (limits: RetimeLimits) => {
      const profile = retime(contour, limits);
      let lo = Infinity,
        hi = -Infinity;
      for (let k = 0; k < 4096; k++) {
        const v = profile.speedAt((k / 4096) * profile.length);
        lo = Math.min(lo, v);
        hi = Math.max(hi, v);
      }
      return [formatValue(lo), formatValue(hi)];
    };
    await expect.poll(() => legend.innerText()).toContain("retimed (units per second)");
    const [lo, hi] = ends({ vmax: 30, alat: 9.81, along: 4 });
    expect(await legend.innerText()).toContain(lo);
    expect(await legend.innerText()).toContain(hi);
    // The curve is drawn in the map's colours (mostly the top end: this lap is mostly at vmax).
    await expect.poll(() => canvasImage(page)).not.toBe(plain);
    // A new top speed: the legend's top end follows.
    await type(page, "vmax", "20");
    await expect.poll(() => legend.innerText()).toContain(ends({ vmax: 20, alat: 9.81, along: 4 })[1]);
    await colourBy.selectOption({ label: "one colour" });
    await expect.poll(() => legend.isVisible()).toBe(false);
    await type(page, "vmax", "30");
    await expect.poll(async () => (await drive(page)).limits).toEqual({ vmax: 30, alat: 9.81, along: 4 });
  });

  it("the loop's files carry the retimed lap: Export JSON adds core's retime object, the SVG's link its limits", async () => {
    const { page } = app;
    const limits = (await drive(page)).limits!;
    expect(limits).toEqual({ vmax: 30, alat: 9.81, along: 4 });
    const json = await download(page, "Export JSON");
    expect(json.text).toBe(toJSON(generated, { retime: retime(contour, limits) }));
    expect(fromJSON(json.text).retime).toEqual(limits);
    const svg = await download(page, "Export SVG");
    const read = fromFile(svg.text);
    expect(read.retime).toEqual(limits);
    const link = /<ql:link>([^<]*)<\/ql:link>/.exec(svg.text)?.[1].replaceAll("&amp;", "&");
    expect(link).toMatch(/\?seed=drive-lap-7&vmax=30&alat=9.81&along=4$/);
  });

  it("a blank vmax ends retiming: no lap, the plot hidden, the link without the keys", async () => {
    const { page } = app;
    await type(page, "vmax", "");
    await expect.poll(async () => (await drive(page)).limits).toBeNull();
    expect((await drive(page)).lapTime).toBeNull();
    await expect.poll(() => search(page)).not.toContain("vmax");
    await expect.poll(() => page.locator("canvas.drive-plot").isHidden()).toBe(true);
    expect(await page.locator("#readout").innerText()).not.toContain("driven lap");
    // Without limits the Crazyflie file is the loop's own quintics in its lap duration.
    const files = page.locator(".drive-folder .lil-title", { hasText: "Retimed files" });
    if ((await files.getAttribute("aria-expanded")) === "false") await files.click();
    const own = await download(page, "Export Crazyflie CSV");
    expect(own.text).toBe(toCrazyflieCSV(contour, { duration: contour.period }).csv);
    // A limit without a top speed waits for one, and says so.
    await type(page, "alat", "2");
    await expect.poll(() => toast(page)).toContain("alat waits for a top speed");
    expect((await drive(page)).limits).toBeNull();
    expect(app.errors).toEqual([]);
  });
});
