// The widget's Record button: with `controls` on, one lap of the loop as shown, drawn from t by
// the app's recorder (loaded on the first click, from a file of its own), saved from inside the
// shadow root as quintic-loop-<seed>.webm or .gif at the widget's size × devicePixelRatio (at
// most 1280 px wide). Cancel and Escape save nothing; the widget animates throughout; the panel
// passes axe and stays inside a 200 × 150 frame; under a sub-path and a strict CSP the recorder's
// files load from the site (the module's own, and embed.html's bundle).

import type { Browser, Locator, Page } from "playwright-core";
import { afterAll, beforeAll, describe, expect, inject, it } from "vitest";
import { axeViolations } from "./support/axe.ts";
import { launchChromium } from "./support/browser.ts";
import { readGIF, readWebM } from "./support/media.ts";
import { STRICT_CSP, serveUnder } from "./support/subpath.ts";
import { counters, frameCount, instrument, openWidgetPage, type WidgetPage } from "./support/widget.ts";

const base = inject("baseURL");
/** Speed 8: a lap of 12 / 8 = 1.5 s, 45 frames at 30 fps. */
const FAST = 'n="3" T="0.5" speed="8"';
const LAP_MS = 1500;
const FRAMES = 45;
let browser: Browser;

beforeAll(async () => {
  browser = await launchChromium();
});
afterAll(async () => {
  await browser?.close();
});

function open(body: string, deviceScaleFactor = 1): Promise<WidgetPage> {
  return openWidgetPage(browser, base, body, {
    acceptDownloads: true,
    deviceScaleFactor,
    reducedMotion: "no-preference",
  });
}

async function drawn(page: Page, selector: string): Promise<void> {
  await page.waitForFunction(
    (s) => (document.querySelector(s) as unknown as { frameCount: number }).frameCount > 0,
    selector,
  );
}

/** Record → the format's button in the panel → the file it saves. */
async function record(widget: Locator, format: "WebM" | "GIF"): Promise<{ name: string; bytes: Buffer }> {
  const page = widget.page();
  await widget.getByRole("button", { name: "Record", exact: true }).click();
  const [file] = await Promise.all([
    page.waitForEvent("download"),
    widget.getByRole("button", { name: format, exact: true }).click(),
  ]);
  const chunks: Buffer[] = [];
  for await (const chunk of await file.createReadStream()) chunks.push(chunk as Buffer);
  return { name: file.suggestedFilename(), bytes: Buffer.concat(chunks) };
}

/** The record panel's state, read through the shadow root. */
function panel(page: Page, selector: string) {
  return page.$eval(selector, (el) => {
    const root = el.shadowRoot!;
    const record = root.querySelector<HTMLElement>(".record")!;
    const progress = root.querySelector<HTMLProgressElement>(".record progress")!;
    const focused = root.activeElement as HTMLElement | null;
    return {
      open: !record.hidden,
      title: root.querySelector(".record-title")!.textContent,
      progress: progress.hidden ? null : progress.value,
      focused: focused?.textContent ?? null,
      ring: focused ? getComputedStyle(focused).outlineStyle : null,
      announced: root.querySelector(".record ~ [aria-live]")!.textContent,
      expanded: root.querySelector('.bar button[aria-controls="record-panel"]')!.getAttribute("aria-expanded"),
      barInert: (root.querySelector(".bar") as HTMLElement).inert,
    };
  });
}

describe("<quintic-loop controls>: Record", () => {
  it("records one lap as WebM: an EBML file whose Duration is the lap's, at the widget's size × devicePixelRatio", async () => {
    const widget = await open(
      `<quintic-loop id="r" seed="widget-record-1" ${FAST} controls style="width: 240px; height: 180px"></quintic-loop>`,
      2,
    );
    try {
      const { page } = widget;
      await drawn(page, "#r");
      const encodes = await page.evaluate(() => typeof VideoEncoder === "function");
      expect(encodes).toBe(true); // Chromium: the WebCodecs path
      const file = await record(page.locator("#r"), "WebM");
      expect(file.name).toBe("quintic-loop-widget-record-1.webm");
      expect([...file.bytes.subarray(0, 4)]).toEqual([0x1a, 0x45, 0xdf, 0xa3]);
      const webm = readWebM(file.bytes);
      expect(webm.scale).toBe(1e6);
      expect(webm.duration).toBeCloseTo(LAP_MS, 6);
      expect(webm.blocks).toBe(FRAMES);
      expect([webm.width, webm.height]).toEqual([480, 360]);
      const after = await panel(page, "#r");
      expect(after.open).toBe(false);
      expect(after.announced).toBe("Saved quintic-loop-widget-record-1.webm");
      expect(after.expanded).toBe("false");
      expect(after.barInert).toBe(false);
      expect(after.focused).toBe("Record"); // focus comes back to the button
      expect(widget.errors).toEqual([]);
    } finally {
      await widget.close();
    }
  });

  it("records one lap as GIF (GIF89a, one lap of frames), and a large widget on a dense screen at 1280 px wide", async () => {
    const widget = await open(
      `<quintic-loop id="g" seed="widget-record-2" ${FAST} controls></quintic-loop>
       <quintic-loop id="big" seed="widget-record-3" ${FAST} controls style="width: 700px; height: 525px"></quintic-loop>`,
      2,
    );
    try {
      const { page } = widget;
      await drawn(page, "#g");
      const gif = await record(page.locator("#g"), "GIF");
      expect(gif.name).toBe("quintic-loop-widget-record-2.gif");
      expect(gif.bytes.subarray(0, 6).toString("latin1")).toBe("GIF89a");
      const frames = readGIF(gif.bytes);
      expect(frames.delays.length).toBe(FRAMES);
      expect(frames.delays.reduce((a, b) => a + b, 0)).toBe(LAP_MS / 10);
      expect([frames.width, frames.height]).toEqual([600, 400]); // 300 × 200 at 2 device px

      await drawn(page, "#big");
      const webm = readWebM((await record(page.locator("#big"), "WebM")).bytes);
      expect([webm.width, webm.height]).toEqual([1280, 960]); // 1400 × 1050 capped at 1280 wide
      expect(webm.duration).toBeCloseTo(LAP_MS, 6);
      expect(widget.errors).toEqual([]);
    } finally {
      await widget.close();
    }
  });

  it("Cancel and Escape save nothing; the progress panel passes axe; the widget animates throughout", async () => {
    // Speed 1: a 12 s lap, 360 frames, time enough to look at the panel.
    const widget = await open(
      `<main><h1>Record</h1><quintic-loop id="c" seed="widget-record-4" n="3" T="0.5" controls style="width: 400px; height: 300px"></quintic-loop></main>`,
      2,
    );
    let downloads = 0;
    const count = () => downloads++;
    try {
      const { page } = widget;
      await page.evaluate(() => {
        document.documentElement.lang = "en";
        document.title = "Record";
      });
      page.on("download", count);
      await drawn(page, "#c");
      const loop = page.locator("#c");
      await loop.getByRole("button", { name: "Record", exact: true }).click();
      const choosing = await panel(page, "#c");
      expect(choosing).toMatchObject({ open: true, title: "Record one lap", progress: null, focused: "WebM" });
      expect(choosing.expanded).toBe("true");
      expect(await axeViolations(page)).toEqual([]);
      // Escape closes the choice without recording.
      await page.keyboard.press("Escape");
      expect(await panel(page, "#c")).toMatchObject({ open: false, focused: "Record" });

      await loop.getByRole("button", { name: "Record", exact: true }).click();
      await loop.getByRole("button", { name: "WebM", exact: true }).click();
      await page.waitForFunction(
        () =>
          (document.getElementById("c")!.shadowRoot!.querySelector(".record progress") as HTMLProgressElement).value >
          0,
      );
      const running = await panel(page, "#c");
      expect(running).toMatchObject({
        open: true,
        title: "Recording WebM (one lap)",
        focused: "Cancel",
        ring: "solid",
      });
      expect(running.barInert).toBe(true); // nothing focusable hides under the panel
      const status = await page.$eval("#c", (el) => el.shadowRoot!.querySelector(".record-status")!.textContent);
      expect(status).toMatch(/^Frame \d+ of 360$/);
      expect(await axeViolations(page)).toEqual([]); // text under 12 px included
      // The page is not frozen: the widget draws its own frames while the lap is recorded.
      const before = await frameCount(page, "#c");
      await page.waitForFunction(
        (n) => (document.getElementById("c") as unknown as { frameCount: number }).frameCount > n + 5,
        before,
      );
      expect((await panel(page, "#c")).open).toBe(true);
      await page.keyboard.press("Escape");
      await expect.poll(async () => (await panel(page, "#c")).announced).toBe("Recording cancelled");
      expect(await panel(page, "#c")).toMatchObject({ open: false, focused: "Record", barInert: false });

      // Cancel by the button, a GIF this time.
      await loop.getByRole("button", { name: "Record", exact: true }).click();
      await loop.getByRole("button", { name: "GIF", exact: true }).click();
      await page.waitForFunction(
        () =>
          (document.getElementById("c")!.shadowRoot!.querySelector(".record progress") as HTMLProgressElement).value >
          0,
      );
      await loop.getByRole("button", { name: "Cancel", exact: true }).click();
      await expect.poll(async () => (await panel(page, "#c")).open).toBe(false);
      const after = await frameCount(page, "#c");
      await page.waitForFunction(
        (n) => (document.getElementById("c") as unknown as { frameCount: number }).frameCount > n + 5,
        after,
      );
      expect(downloads).toBe(0);
      expect(widget.errors).toEqual([]);
    } finally {
      widget.page.off("download", count);
      await widget.close();
    }
  });

  it("at 200 × 150 the Record button and its panel stay inside the frame; without controls there is none", async () => {
    const widget = await open(
      `<quintic-loop id="s" seed="widget-record-5" n="3" T="0.5" controls style="width: 200px; height: 150px"></quintic-loop>
       <quintic-loop id="plain" seed="widget-record-6"></quintic-loop>`,
    );
    try {
      const { page } = widget;
      await drawn(page, "#s");
      const boxes = () =>
        page.$eval("#s", (el) => {
          const box = el.getBoundingClientRect();
          const root = el.shadowRoot!;
          const rects = [...root.querySelectorAll<HTMLElement>(".bar, .bar > *, .app-link, .record, .record *")]
            .filter((node) => node.getClientRects().length > 0)
            .map((node) => {
              const r = node.getBoundingClientRect();
              return [r.left - box.left, r.top - box.top, r.right - box.left, r.bottom - box.top];
            });
          return { rects, scroll: [el.scrollWidth, el.scrollHeight], client: [el.clientWidth, el.clientHeight] };
        });
      const expectInside = (state: Awaited<ReturnType<typeof boxes>>) => {
        expect(state.scroll).toEqual(state.client);
        for (const [left, top, right, bottom] of state.rects) {
          expect(left).toBeGreaterThanOrEqual(0);
          expect(top).toBeGreaterThanOrEqual(0);
          expect(right).toBeLessThanOrEqual(200);
          expect(bottom).toBeLessThanOrEqual(150);
        }
      };
      expectInside(await boxes());
      const loop = page.locator("#s");
      await loop.getByRole("button", { name: "Record", exact: true }).click();
      expectInside(await boxes());
      await loop.getByRole("button", { name: "GIF", exact: true }).click();
      await page.waitForFunction(
        () =>
          (document.getElementById("s")!.shadowRoot!.querySelector(".record progress") as HTMLProgressElement).value >
          0,
      );
      expectInside(await boxes());
      await loop.getByRole("button", { name: "Cancel", exact: true }).click();
      await expect.poll(async () => (await panel(page, "#s")).open).toBe(false);

      expect(await page.locator("#plain").getByRole("button", { name: "Record" }).count()).toBe(0);
      expect(widget.errors).toEqual([]);
    } finally {
      await widget.close();
    }
  });

  it("under a sub-path and a strict CSP, the module and embed.html load the recorder from the site and save a GIF", async () => {
    const prefix = "/some/sub/path/";
    const site = await serveUnder({
      prefix,
      headers: (file): Record<string, string> =>
        file === "embed-demo.html" || file === "embed.html" ? { "content-security-policy": STRICT_CSP } : {},
    });
    const context = await browser.newContext({ acceptDownloads: true });
    try {
      await context.addInitScript(instrument);
      const errors: string[] = [];
      const visit = async (path: string, selector: string) => {
        const page = await context.newPage();
        page.on("pageerror", (error) => errors.push(error.message));
        await page.goto(site.url + path);
        await drawn(page, selector);
        await page.$eval(selector, (el) => el.setAttribute("speed", "8"));
        const file = await record(page.locator(selector).first(), "GIF");
        expect((await counters(page)).violations).toEqual([]);
        await page.close();
        return file;
      };
      const demo = await visit("embed-demo.html", "quintic-loop[controls]");
      expect(demo.name).toBe("quintic-loop-misty-heron-42.gif");
      expect(demo.bytes.subarray(0, 6).toString("latin1")).toBe("GIF89a");
      expect(site.log.map((l) => l.path)).toContain(`${prefix}widget/quintic-loop-record.js`);
      const embed = await visit("embed.html?seed=embed-record-1&controls=on", "quintic-loop");
      expect(embed.name).toBe("quintic-loop-embed-record-1.gif");
      expect(readGIF(embed.bytes).delays.length).toBe(FRAMES);
      expect(site.log.filter((l) => l.status !== 200)).toEqual([]);
      expect(errors).toEqual([]);
    } finally {
      await context.close();
      await site.close();
    }
  });
});
