// Record a lap: each format downloads one lap of the animation, drawn from t (so two runs give
// the same frames), with a progress dialog that Cancel or Escape stops without a download.

import type { Browser, Page } from "playwright-core";
import { afterAll, beforeAll, describe, expect, inject, it } from "vitest";
import { axeViolations } from "./support/axe.ts";
import { readGIF, readWebM } from "./support/media.ts";
import { launchChromium } from "./support/browser.ts";
import { download, openApp, snapshot, type OpenedPage } from "./support/page.ts";
import { STRICT_CSP, serveUnder } from "./support/subpath.ts";

const base = inject("baseURL");
const seed = "record-heron-7";
/** Speed 8: a lap of 12 / 8 = 1.5 s, 45 frames at 30 fps. */
const FAST = 8;
const LAP_MS = 1500;
const FRAMES = 45;
let browser: Browser;
let app: OpenedPage;

async function setField(page: Page, label: string, value: string): Promise<void> {
  const input = page.locator(".lil-gui .lil-controller", { hasText: label }).locator("input").first();
  await input.fill(value);
  await input.press("Enter");
}

function choose(page: Page, label: string, option: string): Promise<string[]> {
  return page.locator(".lil-gui .lil-controller", { hasText: label }).locator("select").selectOption({ label: option });
}

async function openRecordFolder(page: Page): Promise<void> {
  const folder = page.locator(".lil-gui .lil-gui", { has: page.locator(".lil-title", { hasText: /^Record$/ }) });
  if ((await folder.getAttribute("class"))?.includes("lil-closed")) await folder.locator(".lil-title").first().click();
  await page.getByRole("button", { name: "Record WebM", exact: true }).waitFor();
}

/** Whether this page's VideoEncoder encodes each of these codec strings at 1280 × 720. */
function encodes(page: Page, codecs: string[]): Promise<boolean[]> {
  return page.evaluate(
    (list) =>
      Promise.all(
        list.map(async (codec) => {
          if (typeof VideoEncoder === "undefined") return false;
          try {
            const config = { codec, width: 1280, height: 720, framerate: 30, bitrate: 4e6 };
            return (await VideoEncoder.isConfigSupported(config)).supported === true;
          } catch {
            return false;
          }
        }),
      ),
    codecs,
  );
}

beforeAll(async () => {
  browser = await launchChromium();
  app = await openApp(browser, `${base}?seed=${seed}&n=6`, { viewport: { width: 900, height: 640 } });
  await app.page.waitForSelector(".lil-gui.lil-root");
  await setField(app.page, "speed", String(FAST));
  await openRecordFolder(app.page);
  await choose(app.page, "size", "the view");
});
afterAll(async () => {
  await app?.close();
  await browser?.close();
});

describe("record a lap", () => {
  it("Record WebM: an EBML file of one lap, its Segment Info Duration the lap's", async () => {
    const [vp9, vp8] = await encodes(app.page, ["vp09.00.40.08", "vp8"]);
    // Chromium encodes VP9 and VP8 in software: the WebCodecs path, not MediaRecorder's.
    expect(vp9 || vp8).toBe(true);
    const file = await download(app.page, "Record WebM");
    expect(file.name).toBe(`quintic-loop-${seed}.webm`);
    expect([...file.bytes.subarray(0, 4)]).toEqual([0x1a, 0x45, 0xdf, 0xa3]);
    const webm = readWebM(file.bytes);
    expect(webm.scale).toBe(1e6);
    expect(webm.duration).toBeCloseTo(LAP_MS, 6);
    expect(webm.blocks).toBe(FRAMES);
    expect([webm.width, webm.height]).toEqual([900, 640]);
    expect(app.errors).toEqual([]);
  });

  it("pen mode, paced by arc length, with the arrows: still one lap of frames", async () => {
    const { page } = app;
    const configure = (patch: Record<string, unknown>) =>
      page.evaluate(
        (p) => (window as unknown as { quinticLoops: { configure(p: object): void } }).quinticLoops.configure(p),
        patch,
      );
    await configure({ mode: "pen", velocity: true, acceleration: true });
    await choose(page, "pacing", "by arc length (constant speed)");
    try {
      const webm = readWebM((await download(page, "Record WebM")).bytes);
      expect(webm.duration).toBeCloseTo(LAP_MS, 6);
      expect(webm.blocks).toBe(FRAMES);
      expect(app.errors).toEqual([]);
    } finally {
      await configure({ mode: "trail", velocity: false, acceleration: false });
      await choose(page, "pacing", "by t (real, uneven speed)");
    }
  });

  it("Record GIF: GIF89a, one lap of frames whose delays add up to the lap, within 640 px", async () => {
    const file = await download(app.page, "Record GIF");
    expect(file.name).toBe(`quintic-loop-${seed}.gif`);
    expect(file.bytes.subarray(0, 6).toString("latin1")).toBe("GIF89a");
    const gif = readGIF(file.bytes);
    expect(gif.delays.length).toBe(FRAMES);
    expect(gif.delays.reduce((a, b) => a + b, 0)).toBe(LAP_MS / 10);
    expect(Math.max(gif.width, gif.height)).toBe(640);
    expect(app.errors).toEqual([]);
  });

  it("the frames are drawn from t alone: two GIF recordings are identical, byte for byte", async () => {
    const first = await download(app.page, "Record GIF");
    const second = await download(app.page, "Record GIF");
    expect(second.bytes.length).toBeGreaterThan(1000);
    expect(second.bytes.equals(first.bytes)).toBe(true);
  });

  it("Record MP4 is offered exactly where VideoEncoder encodes H.264, and then gives an ftyp file", async () => {
    const supported = (await encodes(app.page, ["avc1.640033", "avc1.640028", "avc1.42E028"])).some(Boolean);
    await openRecordFolder(app.page); // the encoder is asked when the folder first opens
    await app.page.waitForSelector(".lil-gui [data-record-formats]", { state: "attached" });
    const formats = await app.page.locator(".lil-gui [data-record-formats]").getAttribute("data-record-formats");
    expect(formats).toBe(supported ? "webm mp4 gif" : "webm gif");
    const button = app.page.getByRole("button", { name: "Record MP4", exact: true });
    expect(await button.isVisible()).toBe(supported);
    if (supported) {
      const file = await download(app.page, "Record MP4");
      expect(file.name).toBe(`quintic-loop-${seed}.mp4`);
      expect(file.bytes.subarray(4, 8).toString("latin1")).toBe("ftyp");
    }
  });

  it("a cancelled recording downloads nothing; its dialog passes axe and Escape cancels; the app runs on", async () => {
    const { page } = app;
    await setField(page, "speed", "1"); // a 12 s lap: 360 frames, time enough to look at the dialog
    await choose(page, "size", "1080p (1920 × 1080)");
    let downloads = 0;
    const count = () => downloads++;
    page.on("download", count);
    try {
      await page.getByRole("button", { name: "Record WebM", exact: true }).click();
      const dialog = page.getByRole("dialog", { name: "Recording WebM (one lap)" });
      await dialog.waitFor();
      await page.waitForFunction(
        () => (document.querySelector("progress.record-progress") as HTMLProgressElement)?.value > 0,
      );
      expect(await page.evaluate(() => document.activeElement?.textContent)).toBe("Cancel");
      expect(await axeViolations(page)).toEqual([]);
      const smallest = await dialog.evaluate((root) =>
        Math.min(...[root, ...root.querySelectorAll("*")].map((e) => parseFloat(getComputedStyle(e).fontSize))),
      );
      expect(smallest).toBeGreaterThanOrEqual(12);
      await page.keyboard.press("Escape");
      await dialog.waitFor({ state: "detached" });
      await page.waitForFunction(() => document.getElementById("toast")?.textContent?.startsWith("Recording"));
      expect(await page.locator("#toast").textContent()).toBe("Recording cancelled");
      // Cancel by the button, too.
      await page.getByRole("button", { name: "Record GIF", exact: true }).click();
      await dialog.or(page.getByRole("dialog", { name: "Recording GIF (one lap)" })).waitFor();
      await page.getByRole("button", { name: "Cancel", exact: true }).click();
      await page.getByRole("dialog").waitFor({ state: "detached" });
      const before = (await snapshot(page)).frames;
      await page.waitForFunction((n) => {
        const hooks = (window as unknown as { quinticLoops: { snapshot(): { frames: number } } }).quinticLoops;
        return hooks.snapshot().frames > n + 5;
      }, before);
      expect(downloads).toBe(0);
      expect(app.errors).toEqual([]);
    } finally {
      page.off("download", count);
      await setField(page, "speed", String(FAST));
      await choose(page, "size", "the view");
    }
  });

  it("under a sub-path and the app's strict CSP, the recorder's lazily loaded code and style load and record", async () => {
    const site = await serveUnder({
      prefix: "/some/sub/path/",
      headers: (file) =>
        file === "index.html" ? { "content-security-policy": `${STRICT_CSP}; font-src 'self' data:` } : {},
    });
    const strict = await openApp(browser, `${site.url}?seed=${seed}&n=6`, { viewport: { width: 900, height: 640 } });
    try {
      const { page } = strict;
      await page.waitForSelector(".lil-gui.lil-root");
      await setField(page, "speed", String(FAST));
      await openRecordFolder(page);
      // A fast lap may open and close its dialog between two of Playwright's visibility polls:
      // the page itself notes the dialog when it is added.
      await page.evaluate(() => {
        const seen = window as unknown as { sawRecordDialog: boolean };
        seen.sawRecordDialog = false;
        new MutationObserver(() => {
          if (document.querySelector("dialog[open]") !== null) seen.sawRecordDialog = true;
        }).observe(document.body, { childList: true, subtree: true, attributes: true, attributeFilter: ["open"] });
      });
      const file = await download(page, "Record GIF");
      expect(await page.evaluate(() => (window as unknown as { sawRecordDialog: boolean }).sawRecordDialog)).toBe(true);
      expect(file.bytes.subarray(0, 6).toString("latin1")).toBe("GIF89a");
      // The dialog's stylesheet came with the recorder's code.
      const styled = await page.evaluate(() =>
        [...document.styleSheets].some((sheet) =>
          [...sheet.cssRules].some((rule) => (rule as CSSStyleRule).selectorText === ".record-dialog"),
        ),
      );
      expect(styled).toBe(true);
      expect(strict.errors).toEqual([]);
    } finally {
      await strict.close();
      await site.close();
    }
  });
});
