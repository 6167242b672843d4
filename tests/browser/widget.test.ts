// <quintic-loop> in a real browser, loaded from the built dist/widget/quintic-loop.js: it draws
// per seed, re-renders on attribute changes (batched, not for no-op changes), stops when removed
// or off-screen, warns once about bad attributes and still renders, and respects reduced motion.

import type { Browser } from "playwright-core";
import { afterAll, beforeAll, describe, expect, inject, it } from "vitest";
import { generate, parseQuery, toJSON } from "../../src/core/index.ts";
import { colourLegend, colourRange } from "../../src/render/index.ts";
import { launchChromium } from "./support/browser.ts";
import { animationFrames } from "./support/page.ts";
import { counters, frameCount, intersecting, openWidgetPage, widgetImage, type WidgetPage } from "./support/widget.ts";

const base = inject("baseURL");
let browser: Browser;
let three: WidgetPage;

interface Loop {
  frameCount: number;
  playing: boolean;
  query: string;
  n: number;
  T: number;
  play(): void;
}

beforeAll(async () => {
  browser = await launchChromium();
  three = await openWidgetPage(
    browser,
    base,
    `
    <quintic-loop id="a" seed="misty-heron-42" autoplay="off"></quintic-loop>
    <quintic-loop id="b" seed="amber-delta-17" autoplay="off"></quintic-loop>
    <quintic-loop id="c" seed="quiet-orbit-73" autoplay="off" controls></quintic-loop>
    <div style="height: 3000px"></div>
    <quintic-loop id="far" seed="lunar-fjord-58"></quintic-loop>`,
  );
});
afterAll(async () => {
  await three?.close();
  await browser?.close();
});

/** Frames of the page in which a widget that should be still would have drawn, had it not been. */
const QUIET_FRAMES = 10;

describe("<quintic-loop>", () => {
  it("three widgets with different seeds draw three different pictures, each with the core's contour", async () => {
    const { page } = three;
    await page.waitForFunction(() =>
      ["a", "b", "c"].every((id) => (document.getElementById(id) as unknown as { frameCount: number }).frameCount > 0),
    );
    const images = await Promise.all(["#a", "#b", "#c"].map((s) => widgetImage(page, s)));
    for (const image of images) expect(image.colours).toBeGreaterThan(3);
    expect(new Set(images.map((i) => i.url)).size).toBe(3);
    // Sized by its box: 300 × 200 CSS pixels at device pixel ratio 1.
    expect(images[0]).toMatchObject({ width: 300, height: 200 });

    const { changes } = await counters(page);
    const a = changes.find((c) => c.id === "a")!;
    expect(a.query).toBe("seed=misty-heron-42");
    expect(a.json).toBe(toJSON(generate({}, "misty-heron-42")));
    expect(changes.map((c) => c.id).sort()).toEqual(["a", "b", "c", "far"]);
    expect(three.errors).toEqual([]);
    expect(three.warnings).toEqual([]);
  });

  it("re-renders on an attribute change, batches changes, and ignores changes that keep the state", async () => {
    const { page } = three;
    const before = await widgetImage(page, "#a");
    const framesBefore = await frameCount(page, "#a");
    const changesBefore = (await counters(page)).changes.length;
    await page.$eval("#a", (el) => {
      el.setAttribute("n", "7");
      el.setAttribute("r", "5");
      (el as unknown as { T: number }).T = 12.5; // a property reflects to the attribute
    });
    await page.waitForFunction(
      (count) => (window as unknown as { __changes: unknown[] }).__changes.length > count,
      changesBefore,
    );
    await expect.poll(() => frameCount(page, "#a")).toBeGreaterThan(framesBefore);
    const { changes } = await counters(page);
    expect(changes.slice(changesBefore).map((c) => c.query)).toEqual(["seed=misty-heron-42&n=7&r=5&T=12.5"]);
    expect(changes.at(-1)!.json).toBe(
      toJSON(generate({ viaPointCount: 7, randPointCount: 5, stepSize: 12.5 }, "misty-heron-42")),
    );
    expect((await widgetImage(page, "#a")).url).not.toBe(before.url);
    expect(await page.$eval("#a", (el) => [el.getAttribute("t"), (el as unknown as { n: number }).n])).toEqual([
      "12.5",
      7,
    ]);

    // Same state spelt differently: no regeneration, no event. A real change made after it gives
    // the next event, so by then any event of the first would have come, and before it.
    await page.$eval("#a", (el) => el.setAttribute("n", "7.0"));
    await page.$eval("#a", (el) => el.setAttribute("n", "8"));
    await page.waitForFunction(
      (count) => (window as unknown as { __changes: unknown[] }).__changes.length > count,
      changesBefore + 1,
    );
    const later = (await counters(page)).changes;
    expect(later.length).toBe(changesBefore + 2);
    expect(later.slice(changesBefore).map((c) => c.query)).toEqual([
      "seed=misty-heron-42&n=7&r=5&T=12.5",
      "seed=misty-heron-42&n=8&r=5&T=12.5",
    ]);
  });

  it("draws nothing off-screen and starts when scrolled into view", async () => {
    const { page } = three;
    // The widget's observer has said where it is by the time a fresh one does; a frame asked for
    // then would be drawn within the next few.
    expect(await intersecting(page, "#far")).toBe(false);
    await animationFrames(page, QUIET_FRAMES);
    expect(await frameCount(page, "#far")).toBe(0);
    await page.$eval("#far", (el) => el.scrollIntoView());
    await expect.poll(() => frameCount(page, "#far")).toBeGreaterThan(3);
    await page.evaluate(() => window.scrollTo(0, 0));
    expect(await intersecting(page, "#far")).toBe(false); // and the widget's own observer has told it
    await animationFrames(page, 2);
    const parked = await frameCount(page, "#far");
    await animationFrames(page, QUIET_FRAMES);
    expect(await frameCount(page, "#far")).toBe(parked);
  });

  it("a removed widget stops drawing and releases its observers; a hidden tab pauses drawing", async () => {
    const { page } = three;
    await page.$eval("#a", (el) => (el as unknown as Loop).play());
    await expect.poll(() => frameCount(page, "#a")).toBeGreaterThan(3);
    const observersBefore = (await counters(page)).observers;
    await page.$eval("#a", (el) => {
      (window as unknown as { removed: Element }).removed = el;
      el.remove();
    });
    await animationFrames(page, 2);
    const stopped = await counters(page);
    const removedFrames = () =>
      page.evaluate(() => (window as unknown as { removed: { frameCount: number } }).removed.frameCount);
    const framesStopped = await removedFrames();
    expect(stopped.observers).toBe(observersBefore - 2); // its IntersectionObserver and ResizeObserver
    await animationFrames(page, QUIET_FRAMES); // not counted in raf
    expect(await removedFrames()).toBe(framesStopped);
    expect((await counters(page)).raf).toBe(stopped.raf); // nobody else is playing on screen

    // The tab going hidden stops a playing, visible widget too.
    await page.$eval("#b", (el) => (el as unknown as Loop).play());
    await expect.poll(() => frameCount(page, "#b")).toBeGreaterThan(3);
    await page.evaluate(() => {
      Object.defineProperty(document, "visibilityState", { configurable: true, get: () => "hidden" });
      document.dispatchEvent(new Event("visibilitychange"));
    });
    await animationFrames(page, 2);
    const hidden = await frameCount(page, "#b");
    await animationFrames(page, QUIET_FRAMES); // the page itself is still visible: its frames go on
    expect(await frameCount(page, "#b")).toBe(hidden);
    await page.evaluate(() => {
      Object.defineProperty(document, "visibilityState", { configurable: true, get: () => "visible" });
      document.dispatchEvent(new Event("visibilitychange"));
    });
    await expect.poll(() => frameCount(page, "#b")).toBeGreaterThan(hidden + 3);
    expect(three.errors).toEqual([]);
  });

  it("bad attributes give one warning each, naming the value used, and still render a valid contour", async () => {
    const page = await openWidgetPage(
      browser,
      base,
      `<quintic-loop id="bad" n="lots" T="-3" seed="&lt;b&gt;hi&lt;/b&gt;&lt;img src=x onerror=alert(1)&gt;" speed="fast" theme="neon"></quintic-loop>`,
    );
    try {
      await page.page.waitForFunction(
        () => (document.getElementById("bad") as unknown as { frameCount: number }).frameCount > 0,
      );
      const warnings = () => page.warnings.filter((w) => w.startsWith("<quintic-loop>"));
      await expect.poll(() => warnings().length).toBe(5);
      const all = warnings().join("\n");
      expect(all).toContain('n="lots" is not a number; using 5');
      expect(all).toContain('T="-3" is out of range; using 0.001');
      expect(all).toContain("contains markup; using it as plain text");
      expect(all).toContain('speed="fast" is not a number; using 1');
      expect(all).toContain('theme="neon" is not one of auto, light, dark; using auto');

      // Another change re-reads the attributes: the same bad values do not warn again.
      await page.page.$eval("#bad", (el) => el.setAttribute("r", "4"));
      await page.page.waitForFunction(() => (window as unknown as { __changes: unknown[] }).__changes.length === 2);
      expect(warnings()).toHaveLength(5);

      const state = await page.page.$eval("#bad", (el) => ({
        query: (el as unknown as { query: string }).query,
        markup: el.shadowRoot!.querySelectorAll("b, img, script").length,
        n: (el as unknown as { n: number }).n,
      }));
      expect(state.markup).toBe(0);
      expect(state.n).toBe(5);
      const parsed = parseQuery(state.query);
      expect(parsed.seed).toBe("<b>hi</b><img src=x onerror=alert(1)>");
      expect(parsed.params.stepSize).toBe(0.001);
      expect((await widgetImage(page.page, "#bad")).colours).toBeGreaterThan(3);
      expect(page.errors).toEqual([]);
    } finally {
      await page.close();
    }
  });

  it("autoplay and controls properties read text as the attributes do, not by truthiness", async () => {
    const page = await openWidgetPage(browser, base, `<quintic-loop id="p" seed="pale-comet-29"></quintic-loop>`);
    try {
      const set = (patch: { autoplay?: unknown; controls?: unknown }) =>
        page.page.$eval(
          "#p",
          (el, patch) => {
            const loop = Object.assign(el, patch) as Element & { autoplay: boolean; controls: boolean };
            return {
              autoplay: loop.autoplay,
              controls: loop.controls,
              a: el.getAttribute("autoplay"),
              c: el.getAttribute("controls"),
            };
          },
          patch,
        );
      expect(await set({ autoplay: "off", controls: "false" })).toEqual({
        autoplay: false,
        controls: false,
        a: "off",
        c: null,
      });
      expect(await set({ autoplay: "Yes", controls: "on" })).toEqual({
        autoplay: true,
        controls: true,
        a: "on",
        c: "",
      });
      expect(await set({ autoplay: false, controls: true })).toEqual({
        autoplay: false,
        controls: true,
        a: "off",
        c: "",
      });
      expect(await set({ autoplay: 0, controls: "0" })).toEqual({
        autoplay: false,
        controls: false,
        a: "off",
        c: null,
      });
      expect(await set({ controls: "controls" })).toMatchObject({ controls: true, c: "" });
      // Neither on nor off: kept as given, so the attribute reader warns and uses the default.
      expect(await set({ autoplay: "sometimes" })).toMatchObject({ autoplay: true, a: "sometimes" });
      await expect
        .poll(() => page.warnings.filter((w) => w.includes('autoplay="sometimes" is not on or off')).length)
        .toBe(1);
      await page.page.waitForFunction(
        () => document.getElementById("p")!.shadowRoot!.querySelector<HTMLElement>(".bar")!.hidden === false,
      );
      expect(page.errors).toEqual([]);
    } finally {
      await page.close();
    }
  });

  it("reads via as a share link does: Node's JSON, Open in app carries it, a bad tuple warns and falls back", async () => {
    const via = "10,-20,3,4,0.5,-0.25;-30,15,0,-2,1e-7,0;5,25,-0,0.1,2,999999.9999999999";
    const query = `seed=hand-made-1&r=4&T=2&via=${via}`;
    const expected = parseQuery(query);
    expect(expected.problems).toEqual([]);
    const page = await openWidgetPage(
      browser,
      base,
      `<quintic-loop id="v" seed="hand-made-1" r="4" T="2" autoplay="off" via="${via}"></quintic-loop>`,
    );
    try {
      const { page: p } = page;
      await p.waitForFunction(() => (window as unknown as { __changes: unknown[] }).__changes.length > 0);
      const first = (await counters(p)).changes.at(-1)!;
      expect(first.json).toBe(toJSON(generate(expected.params, "hand-made-1", expected.viaPoints!)));
      const state = await p.$eval("#v", (el) => ({
        via: (el as unknown as { via: string | null }).via,
        n: (el as unknown as { n: number }).n,
        link: el.shadowRoot!.querySelector("a")!.href,
      }));
      expect(state.n).toBe(3);
      expect(parseQuery(state.via === null ? "" : `via=${state.via}`).viaPoints).toEqual(expected.viaPoints);
      const linked = parseQuery(new URL(state.link).search);
      expect(linked.viaPoints).toEqual(expected.viaPoints);
      expect(linked.seed).toBe("hand-made-1");

      // A tuple of five numbers: the key is ignored, with a warning naming it; the seed's draw.
      await p.$eval("#v", (el) => el.setAttribute("via", "1,2,3,4,5,6;1,2,3,4,5"));
      await p.waitForFunction(() => (window as unknown as { __changes: unknown[] }).__changes.length > 1);
      const second = (await counters(p)).changes.at(-1)!;
      const seedDraw = parseQuery("seed=hand-made-1&r=4&T=2");
      expect(second.json).toBe(toJSON(generate(seedDraw.params, "hand-made-1")));
      expect(page.warnings.filter((w) => w.includes("via"))).toEqual([
        expect.stringContaining(
          `via tuple 1 ("1,2,3,4,5") has 5 values, not 6; ignoring via (using the seed's via points)`,
        ),
      ]);
      expect(await p.$eval("#v", (el) => (el as unknown as { via: string | null }).via)).toBeNull();
      expect(page.errors).toEqual([]);
    } finally {
      await page.close();
    }
  });

  it("playing and appUrl set before the element is defined still reach the element", async () => {
    // A classic script runs before the deferred module script that defines the element.
    const page = await openWidgetPage(
      browser,
      base,
      `<quintic-loop id="early" seed="early-bird-5"></quintic-loop>
      <script>const e = document.getElementById("early"); e.playing = false; e.appUrl = "https://example.com/loops/";</script>`,
    );
    try {
      await page.page.waitForFunction(
        () => (document.getElementById("early") as unknown as { frameCount: number }).frameCount > 0,
      );
      await animationFrames(page.page, QUIET_FRAMES); // playing, it would have drawn in each
      const state = await page.page.$eval("#early", (el) => ({
        own: Object.prototype.hasOwnProperty.call(el, "playing") || Object.prototype.hasOwnProperty.call(el, "appUrl"),
        playing: (el as unknown as Loop).playing,
        frames: (el as unknown as Loop).frameCount,
        attribute: el.getAttribute("app-url"),
        link: el.shadowRoot!.querySelector("a")!.href,
      }));
      expect(state).toMatchObject({
        own: false,
        playing: false,
        attribute: "https://example.com/loops/",
        link: "https://example.com/loops/?seed=early-bird-5",
      });
      expect(state.frames).toBeLessThanOrEqual(2);
      expect(page.errors).toEqual([]);
    } finally {
      await page.close();
    }
  });

  it("loaded from a blob: URL it still draws; the Open in app link is hidden, not broken", async () => {
    const page = await openWidgetPage(browser, base, "");
    try {
      // A second copy of the module, from a non-hierarchical URL, under another tag.
      await page.page.evaluate(async () => {
        const source = await (await fetch("./widget/quintic-loop.js")).text();
        const { define, get } = customElements;
        customElements.define = (name, constructor, options) =>
          define.call(customElements, `${name}-blob`, constructor, options);
        customElements.get = (name) => get.call(customElements, `${name}-blob`);
        try {
          const script = Object.assign(document.createElement("script"), {
            type: "module",
            src: URL.createObjectURL(new Blob([source], { type: "text/javascript" })),
          });
          await new Promise((done, fail) => {
            script.onload = done;
            script.onerror = fail;
            document.head.append(script);
          });
        } finally {
          Reflect.deleteProperty(customElements, "define");
          Reflect.deleteProperty(customElements, "get");
        }
        document.body.innerHTML = `<quintic-loop-blob id="blob" seed="blob-fish-3" style="display:block;width:300px;height:200px"></quintic-loop-blob>
          <quintic-loop-blob id="bad" seed="blob-fish-3" app-url="javascript:alert(1)" style="display:block;width:300px;height:200px"></quintic-loop-blob>`;
      });
      for (const id of ["blob", "bad"]) {
        await page.page.waitForFunction(
          (id) => (document.getElementById(id) as unknown as { frameCount: number }).frameCount > 0,
          id,
        );
        expect(
          await page.page.$eval(`#${id}`, (el) => [
            (el as unknown as { appLink: string | null }).appLink,
            el.shadowRoot!.querySelector("a")!.hidden,
          ]),
        ).toEqual([null, true]);
      }
      expect((await widgetImage(page.page, "#blob")).colours).toBeGreaterThan(3);
      expect(page.warnings.filter((w) => w.includes("app-url"))).toEqual([
        '<quintic-loop>: attribute app-url="javascript:alert(1)" is not a web address; hiding the Open in app link',
      ]);
      expect(page.errors).toEqual([]);
    } finally {
      await page.close();
    }
  });

  it("colour-by draws the loop in many more colours with a legend of the range; a bad value warns and falls back", async () => {
    const page = await openWidgetPage(
      browser,
      base,
      `<quintic-loop id="plain" seed="viridis-loop-7" autoplay="off" no-app-link></quintic-loop>
      <quintic-loop id="speed" seed="viridis-loop-7" autoplay="off" no-app-link colour-by="speed"></quintic-loop>
      <quintic-loop id="small" seed="viridis-loop-7" autoplay="off" colour-by="curvature" style="width: 160px; height: 120px"></quintic-loop>
      <quintic-loop id="wrong" seed="viridis-loop-7" autoplay="off" colour-by="rainbow"></quintic-loop>`,
    );
    try {
      const { page: p } = page;
      await p.waitForFunction(() =>
        ["plain", "speed", "small", "wrong"].every(
          (id) => (document.getElementById(id) as unknown as { frameCount: number }).frameCount > 0,
        ),
      );
      const [plain, speed] = await Promise.all([widgetImage(p, "#plain"), widgetImage(p, "#speed")]);
      expect(speed.colours).toBeGreaterThan(plain.colours + 10);
      const legend = (selector: string) =>
        p.$eval(selector, (el) => {
          const box = el.shadowRoot!.querySelector<HTMLElement>(".legend")!;
          const rect = box.getBoundingClientRect(),
            host = el.getBoundingClientRect();
          return {
            hidden: box.hidden || getComputedStyle(box).display === "none",
            text: [...box.children].map((c) => c.textContent),
            inside: rect.left >= host.left && rect.right <= host.right && rect.bottom <= host.bottom,
          };
        });
      const expected = colourLegend(colourRange(generate({}, "viridis-loop-7").contour, "speed"), "speed");
      expect(await legend("#speed")).toEqual({
        hidden: false,
        text: ["speed", expected.min, "", expected.max],
        inside: true,
      });
      expect((await legend("#plain")).hidden).toBe(true);
      expect((await legend("#small")).hidden).toBe(true); // under 200 × 150: the loop needs the room

      // At 200 × 150 it fits; by property, and back to none.
      await p.$eval("#speed", (el) => {
        (el as HTMLElement).style.width = "200px";
        (el as HTMLElement).style.height = "150px";
        (el as unknown as { colourBy: string }).colourBy = "curvature";
      });
      await expect.poll(async () => (await legend("#speed")).text[0]).toBe("curvature");
      expect(await legend("#speed")).toMatchObject({ hidden: false, inside: true });
      expect(await p.$eval("#speed", (el) => el.getAttribute("colour-by"))).toBe("curvature");
      await p.$eval("#speed", (el) => ((el as unknown as { colourBy: string }).colourBy = "none"));
      await expect.poll(async () => (await legend("#speed")).hidden).toBe(true);

      expect(page.warnings.filter((w) => w.includes("colour-by"))).toEqual([
        '<quintic-loop>: attribute colour-by="rainbow" is not one of none, speed, curvature; using none',
      ]);
      expect(await p.$eval("#wrong", (el) => (el as unknown as { colourBy: string }).colourBy)).toBe("none");
      expect((await legend("#wrong")).hidden).toBe(true);
      expect(page.errors).toEqual([]);
    } finally {
      await page.close();
    }
  });

  it("starts paused under prefers-reduced-motion, and is sharp on HiDPI screens", async () => {
    const page = await openWidgetPage(browser, base, `<quintic-loop id="calm" seed="calm-brook-11"></quintic-loop>`, {
      reducedMotion: "reduce",
      deviceScaleFactor: 2,
    });
    try {
      await page.page.waitForFunction(
        () => (document.getElementById("calm") as unknown as { frameCount: number }).frameCount > 0,
      );
      await animationFrames(page.page, QUIET_FRAMES); // playing, it would have drawn in each
      const still = await page.page.$eval("#calm", (el) => ({
        playing: (el as unknown as Loop).playing,
        frames: (el as unknown as Loop).frameCount,
      }));
      expect(still.playing).toBe(false);
      expect(still.frames).toBeLessThanOrEqual(2);
      expect(await widgetImage(page.page, "#calm")).toMatchObject({ width: 600, height: 400 });
      await page.page.$eval("#calm", (el) => (el as unknown as Loop).play());
      await expect.poll(() => frameCount(page.page, "#calm")).toBeGreaterThan(still.frames + 3);
      expect(page.errors).toEqual([]);
    } finally {
      await page.close();
    }
  });
});
