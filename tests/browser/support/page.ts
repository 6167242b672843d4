// Page helpers shared by the browser tests.

import type { Browser, BrowserContextOptions, Page } from "playwright-core";
import type { AppSnapshot } from "../../../src/app/probe.ts";

/** What the app's test hook reports (window.quinticLoops.snapshot()). */
export type Snapshot = AppSnapshot;

export interface OpenedPage {
  page: Page;
  errors: string[];
  close(): Promise<void>;
}

/** A page in its own context, collecting console errors and uncaught exceptions. */
export async function openApp(browser: Browser, url: string, options: BrowserContextOptions = {}): Promise<OpenedPage> {
  const context = await browser.newContext({
    viewport: { width: 1280, height: 800 },
    acceptDownloads: true,
    ...options,
  });
  const page = await context.newPage();
  const errors: string[] = [];
  page.on("console", (message) => {
    if (message.type() === "error") errors.push(message.text());
  });
  page.on("pageerror", (error) => errors.push(error.message));
  await page.goto(url);
  await page.waitForFunction(() => {
    const hooks = (window as unknown as { quinticLoops?: { snapshot(): { frames: number } } }).quinticLoops;
    return hooks !== undefined && hooks.snapshot().frames > 0;
  });
  return { page, errors, close: () => context.close() };
}

/**
 * Resolves after `count` animation frames of the page: whatever asked for a frame before the call
 * has drawn it by then. Where a test shows that nothing happens, these are the frames in which it
 * would have. The widget pages count rAF requests (support/widget.ts): these do not add to them.
 */
export function animationFrames(page: Page, count: number): Promise<void> {
  return page.evaluate(
    (count) =>
      new Promise<void>((done) => {
        const raf = (window as unknown as { __raf?: typeof requestAnimationFrame }).__raf ?? requestAnimationFrame;
        let left = count;
        const step = () => (--left <= 0 ? done() : void raf(step));
        raf(step);
      }),
    count,
  );
}

export function snapshot(page: Page): Promise<Snapshot> {
  return page.evaluate(() => (window as unknown as { quinticLoops: { snapshot(): Snapshot } }).quinticLoops.snapshot());
}

/** Distinct colours in a coarse sample of the stacked canvases: 1 means blank. */
export function canvasColours(page: Page): Promise<number> {
  return page.evaluate(() => {
    const copy = document.createElement("canvas");
    copy.width = 200;
    copy.height = 120;
    const ctx = copy.getContext("2d")!;
    for (const layer of document.querySelectorAll<HTMLCanvasElement>("canvas.layer"))
      ctx.drawImage(layer, 0, 0, copy.width, copy.height);
    const data = ctx.getImageData(0, 0, copy.width, copy.height).data;
    const seen = new Set<number>();
    for (let i = 0; i < data.length; i += 4) seen.add((data[i] << 16) | (data[i + 1] << 8) | data[i + 2]);
    return seen.size;
  });
}

/** The stacked canvases as one data URL, to compare pictures. */
export function canvasImage(page: Page): Promise<string> {
  return page.evaluate(() => {
    const layers = [...document.querySelectorAll<HTMLCanvasElement>("canvas.layer")];
    const copy = document.createElement("canvas");
    copy.width = layers[0].width;
    copy.height = layers[0].height;
    const ctx = copy.getContext("2d")!;
    for (const layer of layers) ctx.drawImage(layer, 0, 0);
    return copy.toDataURL();
  });
}

export async function download(page: Page, button: string): Promise<{ name: string; text: string; bytes: Buffer }> {
  const [file] = await Promise.all([
    page.waitForEvent("download"),
    page.getByRole("button", { name: button, exact: true }).click(),
  ]);
  const stream = await file.createReadStream();
  const chunks: Buffer[] = [];
  for await (const chunk of stream) chunks.push(chunk as Buffer);
  const bytes = Buffer.concat(chunks);
  return { name: file.suggestedFilename(), text: bytes.toString("utf8"), bytes };
}
