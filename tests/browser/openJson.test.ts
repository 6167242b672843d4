// Open JSON…: an exported file restores its state, by the file picker or dropped on the page;
// a bad file shows a notice built from text and changes nothing.

import type { Browser, Page } from "playwright-core";
import { afterAll, beforeAll, describe, expect, inject, it } from "vitest";
import { generate, toJSON } from "../../src/core/index.ts";
import { launchChromium } from "./support/browser.ts";
import { download, openApp, type OpenedPage } from "./support/page.ts";

const base = inject("baseURL");
let browser: Browser;
let app: OpenedPage;

beforeAll(async () => {
  browser = await launchChromium();
  app = await openApp(browser, `${base}?seed=open-start`, { reducedMotion: "reduce" });
});
afterAll(async () => {
  await app?.close();
  await browser?.close();
});

async function choose(page: Page, name: string, text: string): Promise<void> {
  const [chooser] = await Promise.all([
    page.waitForEvent("filechooser"),
    page.getByRole("button", { name: "Open file…", exact: true }).click(),
  ]);
  await chooser.setFiles({ name, mimeType: "application/json", buffer: Buffer.from(text) });
}

function drop(page: Page, name: string, text: string): Promise<void> {
  return page.evaluate(
    ([name, text]) => {
      const data = new DataTransfer();
      data.items.add(new File([text], name, { type: "application/json" }));
      document.body.dispatchEvent(new DragEvent("drop", { dataTransfer: data, bubbles: true, cancelable: true }));
    },
    [name, text],
  );
}

const search = (page: Page) => page.evaluate(() => location.search);

describe("Open JSON", () => {
  it("restores an export through the file picker: same URL, same JSON bytes", async () => {
    const wanted = toJSON(generate({ viaPointCount: 7, stepSize: 4 }, "from-a-file"));
    await choose(app.page, "loop.json", wanted);
    await expect.poll(() => search(app.page)).toBe("?seed=from-a-file&n=7&T=4");
    expect((await download(app.page, "Export JSON")).text).toBe(wanted);
  });

  it("restores an edited export dropped on the page, and undo goes back", async () => {
    const via = [
      { x: 0, y: 0, vx: 100, vy: 0, ax: 0, ay: 20 },
      { x: 300, y: 200.5, vx: -50, vy: 80, ax: 0, ay: 0 },
      { x: -120, y: 90, vx: 0, vy: -60, ax: 5, ay: 0 },
    ];
    const wanted = toJSON(generate({}, "dropped", via));
    await drop(app.page, "edited.json", wanted);
    await expect.poll(async () => new URLSearchParams(await search(app.page)).get("seed")).toBe("dropped");
    expect(new URLSearchParams(await search(app.page)).get("via")).toBe(
      "0,0,100,0,0,20;300,200.5,-50,80,0,0;-120,90,0,-60,5,0",
    );
    expect((await download(app.page, "Export JSON")).text).toBe(wanted);
    await app.page.keyboard.press("Control+z");
    await expect.poll(() => search(app.page)).toBe("?seed=from-a-file&n=7&T=4");
  });

  it("refuses a hostile file with a text-only notice and keeps the state", async () => {
    const before = (await download(app.page, "Export JSON")).text;
    const hostile =
      '{"format":"quintic-loops","formatVersion":1,"seed":"<img src=x onerror=alert(1)>","params":{"__proto__":{"x":1}},"viaPoints":"nope"}';
    await choose(app.page, "<b>bad</b>.json", hostile);
    const notice = app.page.locator("#notice");
    await expect.poll(() => notice.isVisible()).toBe(true);
    expect(await notice.innerText()).toContain("was not opened");
    expect(await app.page.locator("#notice img, #notice b, #notice script").count()).toBe(0);
    await drop(app.page, "junk.json", "not json at all {{{");
    await expect.poll(() => notice.innerText()).toContain("junk.json was not opened");
    expect((await download(app.page, "Export JSON")).text).toBe(before);
    expect(app.errors).toEqual([]);
  });
});
