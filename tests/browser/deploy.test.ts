// The static build as a host serves it: dist/ under a sub-path, embedding pages under a strict
// Content-Security-Policy. Everything loads from the site itself (no 404s, nothing from
// elsewhere, no CSP violations), and embed.html, the widget and the app agree on the JSON of a
// query.

import type { Browser, BrowserContext, Page } from "playwright-core";
import { afterAll, beforeAll, describe, expect, it } from "vitest";
import { generate, parseQuery, toJSON } from "../../src/core/index.ts";
import { launchChromium } from "./support/browser.ts";
import { download, openApp } from "./support/page.ts";
import { STRICT_CSP, serveUnder, type SubpathServer } from "./support/subpath.ts";
import { counters, instrument, watchConsole } from "./support/widget.ts";

const PREFIX = "/some/sub/path/";
const QUERY = "seed=tidal-comet-31&n=7&r=9&T=12.5&x0=-100";
// Every page under the same strict policy: the app's lil-gui stylesheet is bundled, not
// injected, and its icon font is a file of the site (vite.config.ts).
const PAGES = new Set(["index.html", "embed.html", "embed-demo.html"]);

let browser: Browser;
let site: SubpathServer;
let context: BrowserContext;
const foreign: string[] = [];
const failed: string[] = [];

beforeAll(async () => {
  browser = await launchChromium();
  site = await serveUnder({
    prefix: PREFIX,
    headers: (file): Record<string, string> => (PAGES.has(file) ? { "content-security-policy": STRICT_CSP } : {}),
  });
  context = await browser.newContext({ viewport: { width: 1200, height: 1000 } });
  await context.addInitScript(instrument);
  context.on("request", (request) => {
    const url = request.url();
    if (!url.startsWith(site.url) && !url.startsWith("data:")) foreign.push(url);
  });
  context.on("requestfailed", (request) => failed.push(`${request.url()} ${request.failure()?.errorText}`));
});
afterAll(async () => {
  await context?.close();
  await browser?.close();
  await site?.close();
});

async function open(path: string): Promise<{ page: Page; warnings: string[]; errors: string[] }> {
  const page = await context.newPage();
  const { warnings, errors } = await watchConsole(page);
  await page.goto(site.url + path);
  return { page, warnings, errors };
}

const loopsDrawn = (page: Page, count: number) =>
  page.waitForFunction((n) => {
    const loops = [...document.querySelectorAll("quintic-loop")] as unknown as { frameCount: number }[];
    return loops.length === n && loops.every((l) => l.frameCount > 0);
  }, count);

describe("static deployment under a sub-path", () => {
  it("the app, embed.html and the demo page load every file from the sub-path, with no CSP violation", async () => {
    const app = await open("");
    await app.page.waitForFunction(
      () =>
        (window as unknown as { quinticLoops?: { snapshot(): { frames: number } } }).quinticLoops?.snapshot().frames,
    );

    // lil-gui's icons (folder arrows, check marks) come from the site's own font file.
    const icons = await app.page.evaluate(async () => {
      const faces = await document.fonts.load('12px "lil-gui"', "▾");
      return faces.map((f) => f.status);
    });
    expect(icons).toEqual(["loaded"]);

    const embed = await open(`embed.html?${QUERY}`);
    await loopsDrawn(embed.page, 1);

    const demo = await open("embed-demo.html");
    await loopsDrawn(demo.page, 3);
    const frame = demo.page.frames().find((f) => f.url().includes("embed.html"));
    expect(frame).toBeDefined();
    await loopsDrawn(frame as unknown as Page, 1);

    for (const { page } of [app, embed, demo]) expect((await counters(page)).violations).toEqual([]);
    expect(await frame!.evaluate(() => (window as unknown as { __violations: string[] }).__violations)).toEqual([]);
    for (const { errors, warnings } of [app, embed, demo]) {
      expect(errors).toEqual([]);
      expect(warnings).toEqual([]);
    }
    const paths = new Set(site.log.map((l) => l.path));
    for (const path of [
      PREFIX,
      `${PREFIX}embed.html`,
      `${PREFIX}embed-demo.html`,
      `${PREFIX}embed-demo.css`,
      `${PREFIX}widget/quintic-loop.js`,
    ])
      expect(paths).toContain(path);
    expect([...paths].some((path) => path.startsWith(`${PREFIX}assets/`) && path.endsWith(".woff2"))).toBe(true);
    expect(site.log.filter((l) => l.status !== 200)).toEqual([]);
    expect(foreign).toEqual([]);
    expect(failed).toEqual([]);
    await Promise.all([app, embed, demo].map(({ page }) => page.close()));
  });

  it("embed.html fills its frame without a panel, and its JSON is the core's and the app's for the same query", async () => {
    const parsed = parseQuery(QUERY);
    const expected = toJSON(generate(parsed.params, parsed.seed!));

    const embed = await open(`embed.html?${QUERY}`);
    await loopsDrawn(embed.page, 1);
    const state = await embed.page.$eval("quintic-loop", (el) => {
      const box = el.getBoundingClientRect();
      const shadow = el.shadowRoot!;
      return {
        box: [box.width, box.height],
        viewport: [innerWidth, innerHeight],
        panel: (shadow.querySelector(".bar") as HTMLElement).hidden,
        link: (shadow.querySelector("a") as HTMLAnchorElement).href,
      };
    });
    expect(state.box).toEqual(state.viewport);
    expect(state.panel).toBe(true);
    expect(state.link).toBe(`${site.url}index.html?${QUERY}`);
    const { changes } = await counters(embed.page);
    expect(changes.map((c) => c.query)).toEqual([QUERY]);
    expect(changes[0].json).toBe(expected);
    await embed.page.close();

    const app = await openApp(browser, `${site.url}index.html?${QUERY}`);
    try {
      expect((await download(app.page, "Export JSON")).text).toBe(expected);
    } finally {
      await app.close();
    }
  });

  it("embed.html with a bad query warns in the console and still draws", async () => {
    const embed = await open("embed.html?seed=x&n=lots&zz=1");
    await loopsDrawn(embed.page, 1);
    expect(embed.warnings.join("\n")).toMatch(/n="lots" is not a number; using 5[\s\S]*unknown key "zz" ignored/);
    expect(embed.errors).toEqual([]);
    expect((await counters(embed.page)).changes.map((c) => c.query)).toEqual(["seed=x"]);
    await embed.page.close();
  });
});
