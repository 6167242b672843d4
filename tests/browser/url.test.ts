// Share URLs: the same link gives the same file anywhere, and a hostile link is corrected,
// explained and never executed.

import type { Browser } from "playwright-core";
import { afterAll, beforeAll, describe, expect, inject, it } from "vitest";
import { generate, toJSON } from "../../src/core/index.ts";
import { launchChromium } from "./support/browser.ts";
import { canvasColours, download, openApp, snapshot } from "./support/page.ts";

const base = inject("baseURL");
let browser: Browser;

beforeAll(async () => {
  browser = await launchChromium();
});
afterAll(async () => {
  await browser?.close();
});

describe("share URLs", () => {
  it("a URL opened in a fresh page gives the identical JSON export, equal to Node's", async () => {
    const query = "seed=amber-otter-17&n=12&r=40&T=3.5&x0=-200&v=250&a=80";
    const first = await openApp(browser, `${base}?${query}`);
    const second = await openApp(browser, `${base}?${query}`);
    try {
      const a = await download(first.page, "Export JSON");
      const b = await download(second.page, "Export JSON");
      expect(a.text).toBe(b.text);
      const node = toJSON(
        generate(
          { viaPointCount: 12, randPointCount: 40, stepSize: 3.5, minX: -200, velThresh: 250, accThresh: 80 },
          "amber-otter-17",
        ),
      );
      expect(a.text).toBe(node);
      // The URL keeps its state: same keys back, defaults omitted.
      expect(new URL(first.page.url()).search).toBe(`?${query}`);
      expect(first.errors).toEqual([]);
    } finally {
      await first.close();
      await second.close();
    }
  });

  it("a hostile URL shows the notice, gives a valid contour and runs no script", async () => {
    const seed = "<img src=x onerror=window.__pwned=1>";
    const query = `seed=${encodeURIComponent(seed)}&n=abc&T=-1&${encodeURIComponent("<script>window.__pwned=2</script>")}=1`;
    const dialogs: string[] = [];
    const opened = await openApp(browser, `${base}?${query}`);
    opened.page.on("dialog", (d) => {
      dialogs.push(d.message());
      void d.dismiss();
    });
    try {
      const notice = opened.page.locator("#notice");
      expect(await notice.isVisible()).toBe(true);
      const text = await notice.innerText();
      expect(text).toContain("n=");
      expect(text).toContain("T=");
      expect(text).toContain("unknown key");
      const s = await snapshot(opened.page);
      expect(s.seed).toBe(seed);
      expect(s.period).toBe(5 * 0.001); // n=abc falls back to 5, T=-1 to its smallest allowed value
      expect(await canvasColours(opened.page)).toBeGreaterThan(3);
      expect(await opened.page.evaluate(() => (window as unknown as { __pwned?: number }).__pwned)).toBeUndefined();
      expect(await opened.page.locator("img, script:not([src]), #notice script").count()).toBe(0);
      expect(await opened.page.locator("#readout").innerText()).toContain(seed);
      const json = await download(opened.page, "Export JSON");
      expect(json.text).toBe(toJSON(generate({ stepSize: 0.001 }, seed)));
      // Bad values corrected in the URL too.
      await opened.page.waitForFunction(() => !location.search.includes("abc"));
      expect(new URL(opened.page.url()).searchParams.get("seed")).toBe(seed);
      await opened.page.getByRole("button", { name: "Dismiss" }).click();
      expect(await notice.isVisible()).toBe(false);
      expect(dialogs).toEqual([]);
      expect(opened.errors).toEqual([]);
    } finally {
      await opened.close();
    }
  });

  it("the Embed button copies a script-tag and an iframe snippet that show the same loop", async () => {
    const query = "seed=embed-me&n=7&T=4";
    const opened = await openApp(browser, `${base}?${query}`, { permissions: ["clipboard-read", "clipboard-write"] });
    try {
      await opened.page.getByRole("button", { name: "Embed", exact: true }).click();
      await opened.page.waitForFunction(async () => (await navigator.clipboard.readText()).includes("<iframe"));
      const text = await opened.page.evaluate(() => navigator.clipboard.readText());
      expect(text).toContain('<script type="module" src="');
      expect(text).toContain('widget/quintic-loop.js"></script>');
      expect(text).toContain('<quintic-loop seed="embed-me" n="7" T="4"></quintic-loop>');
      const frame = text.match(/<iframe src="([^"]+)"/)![1].replaceAll("&amp;", "&");
      expect(new URL(frame).pathname.endsWith("/embed.html")).toBe(true);
      expect(new URL(frame).search).toBe(`?${query}`);
      // the snippet works when pasted into a page of the same site
      const page = await opened.page.context().newPage();
      await page.goto(frame);
      await page.waitForFunction(() => document.querySelector("quintic-loop") !== null);
      expect(opened.errors).toEqual([]);
    } finally {
      await opened.close();
    }
  });
});
