// Issue 20: every file remembers its loop. A PNG and an SVG exported from the app carry the share
// link and the JSON; dropped back on a fresh page, each gives the same JSON as the original, edits
// included, as one undo step. A file without a loop, or a hostile one, says so in a sentence
// made of text and changes nothing.

import type { Browser, Page } from "playwright-core";
import { afterAll, beforeAll, describe, expect, inject, it } from "vitest";
import { fromFile, generate, toJSON, toPlotSheet, toQuery, type ViaPoint } from "../../src/core/index.ts";
import { launchChromium } from "./support/browser.ts";
import { download, openApp, type OpenedPage } from "./support/page.ts";

const base = inject("baseURL");
const via: ViaPoint[] = [
  { x: 0, y: 0, vx: 100, vy: 0, ax: 0, ay: 20 },
  { x: 300, y: 200.5, vx: -50, vy: 80, ax: 0, ay: 0 },
  { x: -120, y: 90, vx: 0, vy: -60, ax: 5, ay: 0 },
];
const VIA = "0,0,100,0,0,20;300,200.5,-50,80,0,0;-120,90,0,-60,5,0";
const original = generate({ stepSize: 4, randPointCount: 6 }, "remembered", via);
const query = toQuery(original.params, original.seed, via);
let browser: Browser;
let source: OpenedPage;

beforeAll(async () => {
  browser = await launchChromium();
  source = await openApp(browser, `${base}?seed=remembered&r=6&T=4&via=${VIA}`, { reducedMotion: "reduce" });
  await source.page.locator(".lil-gui.lil-root").waitFor();
});
afterAll(async () => {
  await source?.close();
  await browser?.close();
});

function drop(page: Page, name: string, type: string, bytes: Buffer): Promise<void> {
  return page.evaluate(
    ([name, type, data]) => {
      const transfer = new DataTransfer();
      transfer.items.add(new File([Uint8Array.from(data)], name, { type }));
      document.body.dispatchEvent(new DragEvent("drop", { dataTransfer: transfer, bubbles: true, cancelable: true }));
    },
    [name, type, [...bytes]] as const,
  );
}

async function choose(page: Page, name: string, mimeType: string, buffer: Buffer): Promise<void> {
  const [chooser] = await Promise.all([
    page.waitForEvent("filechooser"),
    page.getByRole("button", { name: "Open file…", exact: true }).click(),
  ]);
  await chooser.setFiles({ name, mimeType, buffer });
}

const search = (page: Page) => page.evaluate(() => location.search);

describe("Open file… and dropping a file", () => {
  it("the app's own JSON is what every file must give back", async () => {
    expect((await download(source.page, "Export JSON")).text).toBe(toJSON(original));
  });

  for (const [button, type] of [
    ["Export PNG", "image/png"],
    ["Export SVG", "image/svg+xml"],
  ] as const) {
    it(`${button}: carries the link on the page's address and the JSON; dropped on a fresh page it gives the loop back, one undo step`, async () => {
      const file = await download(source.page, button);
      const read = fromFile(new Uint8Array(file.bytes));
      expect(read).toMatchObject({ from: "json", problems: [] });
      expect(toJSON(generate(read.params!, read.seed!, read.viaPoints))).toBe(toJSON(original));
      const link = `${base}?${query}`;
      expect(file.bytes.toString("latin1")).toContain(type === "image/png" ? link : link.replaceAll("&", "&amp;"));

      const fresh = await openApp(browser, `${base}?seed=fresh-page`, { reducedMotion: "reduce" });
      try {
        await fresh.page.locator(".lil-gui.lil-root").waitFor();
        await drop(fresh.page, file.name, type, file.bytes);
        await expect.poll(() => search(fresh.page)).toBe(`?${query}`);
        expect((await download(fresh.page, "Export JSON")).text).toBe(toJSON(original));
        await fresh.page.keyboard.press("Control+z");
        await expect.poll(() => search(fresh.page)).toBe("?seed=fresh-page");
        expect(await fresh.page.locator("#notice").isVisible()).toBe(false);
        expect(fresh.errors).toEqual([]);
      } finally {
        await fresh.close();
      }
    });
  }

  it('"CSV with link" puts the link in a first # line, which reads back; off, the table is SPEC\'s', async () => {
    const { page } = source;
    const plain = await download(page, "Export CSV");
    expect(plain.text.startsWith("x,y,t,s\n")).toBe(true);
    const box = page.locator(".lil-gui .lil-controller", { hasText: "CSV with link" }).locator("input");
    await box.check();
    const linked = await download(page, "Export CSV");
    expect(linked.text).toBe(`# quintic-loops: ${base}?${query}\n${plain.text}`);
    const read = fromFile(linked.text);
    expect(read).toMatchObject({ kind: "CSV", from: "link", problems: [] });
    expect(toJSON(generate(read.params!, read.seed!, read.viaPoints))).toBe(toJSON(original));
    await box.uncheck();
  });

  it("a plot sheet of 12 loops opens in the browser as one page with 12 layers", async () => {
    const loops = Array.from({ length: 12 }, (_, i) => generate({}, `sheet-${i}`));
    const sheet = toPlotSheet(loops, { size: "A4", orientation: "landscape" });
    const parsed = await source.page.evaluate((text) => {
      const doc = new DOMParser().parseFromString(text, "image/svg+xml");
      const layers = [...doc.querySelectorAll("g")].filter(
        (g) => g.getAttributeNS("http://www.inkscape.org/namespaces/inkscape", "groupmode") === "layer",
      );
      return {
        error: doc.querySelector("parsererror") !== null,
        size: [doc.documentElement.getAttribute("width"), doc.documentElement.getAttribute("height")],
        labels: layers.map((g) => g.getAttributeNS("http://www.inkscape.org/namespaces/inkscape", "label")),
        paths: layers.map((g) => g.querySelectorAll("path").length),
      };
    }, sheet);
    expect(parsed).toEqual({
      error: false,
      size: ["297mm", "210mm"],
      labels: loops.map((g) => g.seed),
      paths: loops.map(() => 1),
    });
  });

  it("a PNG not made by Quintic Loops, and a hostile SVG, say so in text and change nothing", async () => {
    const { page } = source;
    const before = await search(page);
    // The PNG a canvas writes, without the app's chunks.
    const plain = await page.evaluate(async () => {
      const canvas = new OffscreenCanvas(4, 4);
      canvas.getContext("2d")!.fillRect(0, 0, 2, 2);
      return [...new Uint8Array(await (await canvas.convertToBlob({ type: "image/png" })).arrayBuffer())];
    });
    await choose(page, "photo.png", "image/png", Buffer.from(plain));
    const notice = page.locator("#notice");
    await expect.poll(() => notice.innerText()).toContain("photo.png was not opened:");
    expect(await notice.innerText()).toContain("this PNG was not made by Quintic Loops");

    const json = toJSON(generate({}, "x")).replace('"seed": "x"', '"seed": "&xxe;"');
    const hostile = `<?xml version="1.0"?><!DOCTYPE svg [<!ENTITY xxe "boom">]><svg xmlns="http://www.w3.org/2000/svg" onload="window.ran=1"><script>window.ran=1</script><metadata><ql:json>${json}</ql:json></metadata><image href="x" onerror="window.ran=1"/></svg>`;
    await drop(page, "<img src=x onerror=window.ran=1>.svg", "image/svg+xml", Buffer.from(hostile));
    await expect.poll(() => notice.innerText()).toContain("the entity");
    expect(await notice.innerText()).toContain("which no export writes");
    expect(await page.locator("#notice img, #notice script, #notice svg").count()).toBe(0);
    expect(await page.evaluate(() => (window as { ran?: number }).ran)).toBeUndefined();
    expect(await search(page)).toBe(before);
    expect(source.errors).toEqual([]);
  });
});
