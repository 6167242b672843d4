// Issue 20: a recorded lap remembers its loop. WebM (Tags), MP4 (udta ©nam/©cmt) and GIF (a
// comment extension) carry the share link on the page's address: ffprobe (installed by
// scripts/ready-machine.sh) shows it as the file's title or comment, fromFile reads it back to
// the same JSON, and a WebM dropped on a fresh page gives that loop back.

import { execFileSync } from "node:child_process";
import { mkdtempSync, rmSync, writeFileSync } from "node:fs";
import { tmpdir } from "node:os";
import { join } from "node:path";
import type { Browser, Page } from "playwright-core";
import { afterAll, beforeAll, describe, expect, inject, it } from "vitest";
import { fromFile, generate, toJSON, toQuery } from "../../src/core/index.ts";
import { launchChromium } from "./support/browser.ts";
import { download, openApp, type OpenedPage } from "./support/page.ts";

const base = inject("baseURL");
const FFPROBE = process.env.FFPROBE_PATH ?? "/usr/bin/ffprobe";
const original = generate({ viaPointCount: 5, stepSize: 0.5 }, "recorded-heron");
const link = `${base}?${toQuery(original.params, original.seed)}`;
let browser: Browser;
let app: OpenedPage;
let scratch = "";

async function setField(page: Page, label: string, value: string): Promise<void> {
  const input = page.locator(".lil-gui .lil-controller", { hasText: label }).locator("input").first();
  await input.fill(value);
  await input.press("Enter");
}

/** ffprobe's format tags of the file, keys lower-cased. */
function probeTags(bytes: Buffer, name: string): Record<string, string> {
  const path = join(scratch, name);
  writeFileSync(path, bytes);
  const out = execFileSync(FFPROBE, ["-v", "error", "-show_format", "-of", "json", path]);
  const tags = (JSON.parse(out.toString("utf8")) as { format: { tags?: Record<string, string> } }).format.tags ?? {};
  return Object.fromEntries(Object.entries(tags).map(([k, v]) => [k.toLowerCase(), v]));
}

beforeAll(async () => {
  scratch = mkdtempSync(join(tmpdir(), "quintic-record-"));
  browser = await launchChromium();
  app = await openApp(browser, `${base}?seed=recorded-heron&T=0.5`, { viewport: { width: 900, height: 640 } });
  await app.page.waitForSelector(".lil-gui.lil-root");
  await setField(app.page, "speed", "8");
  const folder = app.page.locator(".lil-gui .lil-gui", {
    has: app.page.locator(".lil-title", { hasText: /^Record$/ }),
  });
  if ((await folder.getAttribute("class"))?.includes("lil-closed")) await folder.locator(".lil-title").first().click();
  await app.page.waitForSelector(".lil-gui [data-record-formats]", { state: "attached" });
});
afterAll(async () => {
  await app?.close();
  await browser?.close();
  if (scratch !== "") rmSync(scratch, { recursive: true, force: true });
});

describe("a recorded lap carries its loop's link", () => {
  it("WebM: ffprobe shows the link as title and comment; fromFile reads it; dropped on a fresh page it opens", async () => {
    const file = await download(app.page, "Record WebM");
    // Matroska's tags target the whole file (TargetType MOVIE), which ffprobe shows as a prefix.
    expect(probeTags(file.bytes, file.name)).toMatchObject({ "movie/title": link, "movie/comment": link });
    const read = fromFile(new Uint8Array(file.bytes));
    expect(read).toMatchObject({ kind: "WebM", from: "link", problems: [] });
    expect(toJSON(generate(read.params!, read.seed!, read.viaPoints))).toBe(toJSON(original));

    const fresh = await openApp(browser, `${base}?seed=fresh-page`, { reducedMotion: "reduce" });
    try {
      await fresh.page.locator(".lil-gui.lil-root").waitFor();
      await fresh.page.evaluate(
        (data) => {
          const transfer = new DataTransfer();
          transfer.items.add(new File([Uint8Array.from(data)], "lap.webm", { type: "video/webm" }));
          document.body.dispatchEvent(
            new DragEvent("drop", { dataTransfer: transfer, bubbles: true, cancelable: true }),
          );
        },
        [...file.bytes],
      );
      await expect
        .poll(() => fresh.page.evaluate(() => location.search))
        .toBe(`?${toQuery(original.params, original.seed)}`);
      expect((await download(fresh.page, "Export JSON")).text).toBe(toJSON(original));
      expect(fresh.errors).toEqual([]);
    } finally {
      await fresh.close();
    }
  });

  it("MP4 (where H.264 is encoded): ffprobe shows the link as title and comment; fromFile reads it", async () => {
    const formats = await app.page.locator(".lil-gui [data-record-formats]").getAttribute("data-record-formats");
    if (!formats?.split(" ").includes("mp4")) {
      expect(await app.page.getByRole("button", { name: "Record MP4", exact: true }).isVisible()).toBe(false);
      return;
    }
    const file = await download(app.page, "Record MP4");
    expect(probeTags(file.bytes, file.name)).toMatchObject({ title: link, comment: link });
    const read = fromFile(new Uint8Array(file.bytes));
    expect(read).toMatchObject({ kind: "MP4", from: "link", problems: [] });
    expect(toJSON(generate(read.params!, read.seed!, read.viaPoints))).toBe(toJSON(original));
  });

  it("GIF: ffprobe shows the link as its comment; fromFile reads it", async () => {
    const file = await download(app.page, "Record GIF");
    expect(probeTags(file.bytes, file.name)).toMatchObject({ comment: link });
    const read = fromFile(new Uint8Array(file.bytes));
    expect(read).toMatchObject({ kind: "GIF", from: "link", problems: [] });
    expect(toJSON(generate(read.params!, read.seed!, read.viaPoints))).toBe(toJSON(original));
    expect(app.errors).toEqual([]);
  });
});
