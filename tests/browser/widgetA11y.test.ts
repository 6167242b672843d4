// <quintic-loop> for someone who cannot see the canvas, or sees it small or in high contrast: an
// image named after its seed with a hidden description that follows changes once they settle, a
// polite live region, zero axe violations, a focus ring on every control, nothing overflowing a
// 200 × 150 frame (the widget and embed.html), and prefers-contrast: more taken up.

import type { Browser, Page } from "playwright-core";
import { afterAll, beforeAll, describe, expect, inject, it } from "vitest";
import { axeViolations } from "./support/axe.ts";
import { launchChromium } from "./support/browser.ts";
import { moreFrames, openWidgetPage } from "./support/widget.ts";

const base = inject("baseURL");
let browser: Browser;

beforeAll(async () => {
  browser = await launchChromium();
});
afterAll(async () => {
  await browser?.close();
});

/** The widget's text alternative as the shadow root holds it. */
function a11yState(page: Page, selector: string) {
  return page.$eval(selector, (el) => {
    const root = el.shadowRoot!;
    const image = root.querySelector<HTMLElement>('[role="img"]');
    const describedBy = image?.getAttribute("aria-describedby") ?? "";
    const live = root.querySelector<HTMLElement>('[role="status"]');
    const description = root.getElementById(describedBy);
    return {
      images: root.querySelectorAll('[role="img"]').length,
      name: image?.getAttribute("aria-label") ?? null,
      description: description?.textContent ?? null,
      descriptionSize: description ? [description.offsetWidth, description.offsetHeight] : null,
      live: live?.textContent ?? null,
      politeness: live?.getAttribute("aria-live") ?? null,
    };
  });
}

/** Whether anything inside the element (or the page's body) reaches past its box. */
function overflow(page: Page, selector: string) {
  return page.$eval(selector, (el) => {
    const box = el.getBoundingClientRect();
    const root = el.shadowRoot!;
    const rect = (s: string) => {
      const node = root.querySelector<HTMLElement>(s);
      if (node === null || node.getClientRects().length === 0) return null; // not rendered
      const r = node.getBoundingClientRect();
      return { left: r.left - box.left, top: r.top - box.top, right: r.right - box.left, bottom: r.bottom - box.top };
    };
    const b = document.body;
    return {
      box: [box.width, box.height],
      host: { scroll: [el.scrollWidth, el.scrollHeight], client: [el.clientWidth, el.clientHeight] },
      body: { scroll: [b.scrollWidth, b.scrollHeight], client: [b.clientWidth, b.clientHeight] },
      bar: rect(".bar"),
      link: rect(".app-link"),
      slider: rect('input[type="range"]'),
      /** The bar's last control, Record: past the bar's edge if the bar's contents overflow it. */
      record: rect(".bar > button:last-child"),
    };
  });
}

type Overflow = Awaited<ReturnType<typeof overflow>>;
type Rect = NonNullable<Overflow["bar"]>;

function expectInside(state: Overflow): void {
  expect(state.host.scroll[0]).toBeLessThanOrEqual(state.host.client[0]);
  expect(state.host.scroll[1]).toBeLessThanOrEqual(state.host.client[1]);
  expect(state.body.scroll[0]).toBeLessThanOrEqual(state.body.client[0]);
  for (const r of [state.bar, state.link, state.record]) {
    if (r === null) continue;
    expect(r.left).toBeGreaterThanOrEqual(0);
    expect(r.top).toBeGreaterThanOrEqual(0);
    expect(r.right).toBeLessThanOrEqual(state.box[0]);
    expect(r.bottom).toBeLessThanOrEqual(state.box[1]);
  }
  if (state.bar !== null && state.record !== null) expect(state.record.right).toBeLessThanOrEqual(state.bar.right);
}

const apart = (a: Rect, b: Rect) => a.right <= b.left || b.right <= a.left || a.bottom <= b.top || b.bottom <= a.top;

describe("<quintic-loop> accessibility", () => {
  it("is an image named after its seed, described in text that follows a change once it settles, announced politely", async () => {
    const widget = await openWidgetPage(
      browser,
      base,
      `<quintic-loop id="w" seed="misty-heron-42" autoplay="off" controls></quintic-loop>`,
    );
    try {
      const { page } = widget;
      await expect.poll(async () => (await a11yState(page, "#w")).description).toMatch(/n = 5 via points/);
      const first = await a11yState(page, "#w");
      expect(first.images).toBe(1);
      expect(first.name).toContain("misty-heron-42");
      expect(first.description).toMatch(
        /seed “misty-heron-42”.*length L = [\d.]+.*bounding box x from .* to .*, y from .* random points?\./,
      );
      expect(first.descriptionSize).toEqual([1, 1]); // visually hidden, still in the accessibility tree
      expect(first.politeness).toBe("polite");
      expect(first.live).toBe(""); // the loop the page opened with is described, not announced
      // Playwright's own accessible-name computation finds it too, through the shadow root.
      expect(await page.getByRole("img", { name: /misty-heron-42/ }).count()).toBe(1);

      await page.$eval("#w", (el) => el.setAttribute("n", "7"));
      await expect.poll(async () => (await a11yState(page, "#w")).description).toMatch(/n = 7 via points/);
      const after = await a11yState(page, "#w");
      expect(after.live).toMatch(/^New loop\. .*seed “misty-heron-42”.*n = 7 via points/);

      // A new seed renames the image; a corrected attribute is announced once.
      await page.$eval("#w", (el) => el.setAttribute("seed", "amber-delta-17"));
      await expect.poll(async () => (await a11yState(page, "#w")).name).toContain("amber-delta-17");
      await expect.poll(async () => (await a11yState(page, "#w")).live).toMatch(/New loop\. .*amber-delta-17/);
      await page.$eval("#w", (el) => el.setAttribute("speed", "lots"));
      await expect
        .poll(async () => (await a11yState(page, "#w")).live)
        .toMatch(/^Corrected: speed="lots" is not a number/);
      // Frames do not rewrite it: the description stays put while the point moves.
      const settled = (await a11yState(page, "#w")).description;
      await page.$eval("#w", (el) => (el as unknown as { play(): void }).play());
      await moreFrames(page, "#w", 20); // twenty frames of the point moving
      expect((await a11yState(page, "#w")).description).toBe(settled);
      expect(widget.errors).toEqual([]);
    } finally {
      await widget.close();
    }
  });

  for (const colorScheme of ["light", "dark"] as const) {
    it(`axe finds no violations on a page of widgets (${colorScheme}), controls, legend and a 200 × 150 one included`, async () => {
      const widget = await openWidgetPage(
        browser,
        base,
        `<main><h1>Widgets</h1>
        <quintic-loop seed="axe-widget-1" autoplay="off" controls></quintic-loop>
        <quintic-loop seed="axe-widget-2" autoplay="off" theme="dark" colour-by="speed" controls></quintic-loop>
        <quintic-loop seed="axe-widget-3" autoplay="off" controls style="width: 200px; height: 150px"></quintic-loop>
        </main>`,
        { colorScheme, reducedMotion: "reduce" },
      );
      try {
        await expect
          .poll(() =>
            widget.page.$$eval("quintic-loop", (els) =>
              els.every(
                (el) =>
                  el.shadowRoot!.querySelector(".visually-hidden")!.textContent !== "" &&
                  (!el.hasAttribute("controls") || el.shadowRoot!.querySelector(".bar button") !== null),
              ),
            ),
          )
          .toBe(true);
        // The throwaway page's own shortcomings are not the widget's.
        await widget.page.evaluate(() => {
          document.documentElement.lang = "en";
          document.title = "Widgets";
        });
        expect(await axeViolations(widget.page)).toEqual([]);
        expect(widget.errors).toEqual([]);
      } finally {
        await widget.close();
      }
    });
  }

  it("at 200 × 150 the controls shrink and nothing overflows; in a tiny frame they hide", async () => {
    const widget = await openWidgetPage(
      browser,
      base,
      `<quintic-loop id="small" seed="small-frame-1" autoplay="off" controls style="width: 200px; height: 150px"></quintic-loop>
       <quintic-loop id="bare" seed="small-frame-2" autoplay="off" controls no-app-link style="width: 200px; height: 150px"></quintic-loop>
       <quintic-loop id="wide" seed="small-frame-3" autoplay="off" controls></quintic-loop>
       <quintic-loop id="tiny" seed="small-frame-4" autoplay="off" controls style="width: 120px; height: 90px"></quintic-loop>`,
    );
    try {
      const { page } = widget;
      // Drawn, and the bar's buttons in (they load with the first `controls`, src/widget/lazy.ts).
      await page.waitForFunction(() =>
        [...document.querySelectorAll("quintic-loop")].every(
          (el) =>
            (el as unknown as { frameCount: number }).frameCount > 0 &&
            el.shadowRoot!.querySelector(".bar button") !== null,
        ),
      );
      const small = await overflow(page, "#small");
      expect(small.box).toEqual([200, 150]);
      expectInside(small);
      expect(small.slider).toBeNull(); // the slider gives way first
      expect(small.bar).not.toBeNull();
      expect(small.record).not.toBeNull(); // Record stays, beside play and new seed
      expect(small.link).not.toBeNull();
      expect(apart(small.bar!, small.link!)).toBe(true);
      // Targets stay at least 24 CSS px high (WCAG 2.2 target size).
      expect(small.bar!.bottom - small.bar!.top).toBeGreaterThanOrEqual(24);
      expect(small.link!.bottom - small.link!.top).toBeGreaterThanOrEqual(24);

      const bare = await overflow(page, "#bare");
      expectInside(bare);
      expect(bare.link).toBeNull();

      const wide = await overflow(page, "#wide");
      expectInside(wide);
      expect(wide.slider).not.toBeNull(); // 300 × 200: everything is there, the link above the bar
      expect(apart(wide.bar!, wide.link!)).toBe(true);

      const tiny = await overflow(page, "#tiny");
      expectInside(tiny);
      expect([tiny.bar, tiny.link]).toEqual([null, null]); // only the loop, still described
      expect((await a11yState(page, "#tiny")).name).toContain("small-frame-4");
      expect(widget.errors).toEqual([]);
    } finally {
      await widget.close();
    }
  });

  it("embed.html at 200 × 150: nothing overflows and axe finds no violations", async () => {
    const context = await browser.newContext({ viewport: { width: 200, height: 150 }, reducedMotion: "reduce" });
    try {
      const tab = await context.newPage();
      const errors: string[] = [];
      tab.on("pageerror", (error) => errors.push(error.message));
      await tab.goto(`${base}embed.html?seed=small-embed-1&controls=on`);
      await tab.waitForFunction(
        () =>
          ((document.querySelector("quintic-loop") as unknown as { frameCount: number } | null)?.frameCount ?? 0) > 0 &&
          document.querySelector("quintic-loop")!.shadowRoot!.querySelector(".bar button") !== null,
      );
      await expect.poll(async () => (await a11yState(tab, "quintic-loop")).description).toMatch(/small-embed-1/);
      const state = await overflow(tab, "quintic-loop");
      expect(state.box).toEqual([200, 150]);
      expectInside(state);
      expect(state.body.scroll[1]).toBeLessThanOrEqual(state.body.client[1]);
      expect(state.bar).not.toBeNull();
      expect(apart(state.bar!, state.link!)).toBe(true);
      expect(await axeViolations(tab)).toEqual([]);
      expect(errors).toEqual([]);
    } finally {
      await context.close();
    }
  });

  it("every control shows a focus ring when reached by keyboard", async () => {
    const widget = await openWidgetPage(
      browser,
      base,
      `<quintic-loop id="f" seed="focus-ring-1" autoplay="off" controls></quintic-loop>`,
      { reducedMotion: "reduce" },
    );
    try {
      const { page } = widget;
      await page.waitForFunction(
        () =>
          (document.getElementById("f") as unknown as { frameCount: number }).frameCount > 0 &&
          document.getElementById("f")!.shadowRoot!.querySelector(".bar button") !== null,
      );
      const rings: { tag: string; outline: string; width: number }[] = [];
      for (let i = 0; i < 5; i++) {
        await page.keyboard.press("Tab");
        rings.push(
          await page.$eval("#f", (el) => {
            const focused = el.shadowRoot!.activeElement as HTMLElement;
            const style = getComputedStyle(focused);
            return { tag: focused.tagName, outline: style.outlineStyle, width: parseFloat(style.outlineWidth) };
          }),
        );
      }
      expect(rings.map((r) => r.tag)).toEqual(["BUTTON", "BUTTON", "INPUT", "BUTTON", "A"]);
      for (const ring of rings) {
        expect(ring.outline).toBe("solid");
        expect(ring.width).toBeGreaterThanOrEqual(2);
      }
    } finally {
      await widget.close();
    }
  });

  it("prefers-contrast: more gives solid panels and stronger borders; the colour scheme still applies", async () => {
    const look = async (options: { contrast?: "more" | "no-preference"; colorScheme?: "light" | "dark" }) => {
      const widget = await openWidgetPage(
        browser,
        base,
        `<quintic-loop id="c" seed="contrast-1" autoplay="off" controls></quintic-loop>`,
        { reducedMotion: "reduce", ...options },
      );
      try {
        // Drawn, and the bar's buttons in (they load with the first `controls`, src/widget/lazy.ts).
        await widget.page.waitForFunction(
          () =>
            (document.getElementById("c") as unknown as { frameCount: number }).frameCount > 0 &&
            document.getElementById("c")!.shadowRoot!.querySelector(".bar button") !== null,
        );
        return await widget.page.$eval("#c", (el) => {
          const root = el.shadowRoot!;
          const bar = getComputedStyle(root.querySelector(".bar")!);
          const button = getComputedStyle(root.querySelector("button")!);
          return {
            more: matchMedia("(prefers-contrast: more)").matches,
            dark: root.querySelector(".frame")!.classList.contains("dark"),
            panel: bar.backgroundColor,
            border: [bar.borderTopWidth, bar.borderTopColor],
            button: button.borderTopColor,
          };
        });
      } finally {
        await widget.close();
      }
    };
    const normal = await look({ contrast: "no-preference" });
    const more = await look({ contrast: "more" });
    expect([normal.more, more.more]).toEqual([false, true]);
    expect(normal.panel).toBe("rgba(255, 255, 255, 0.82)");
    expect(more.panel).toBe("rgb(255, 255, 255)");
    expect(more.border).toEqual(["2px", "rgb(0, 0, 0)"]);
    expect(more.button).toBe("rgb(0, 0, 0)");
    expect(more.button).not.toBe(normal.button);

    const dark = await look({ contrast: "more", colorScheme: "dark" });
    expect(dark.dark).toBe(true);
    expect(dark.panel).toBe("rgb(0, 0, 0)");
    expect(dark.border).toEqual(["2px", "rgb(255, 255, 255)"]);
  });

  it("the app's stylesheet takes up prefers-contrast: more too (opaque panels, full-strength borders)", async () => {
    const border = async (contrast: "more" | "no-preference", colorScheme: "light" | "dark") => {
      const context = await browser.newContext({ contrast, colorScheme, reducedMotion: "reduce" });
      try {
        const tab = await context.newPage();
        await tab.goto(`${base}?seed=contrast-app-1`);
        await tab.waitForFunction(() => document.documentElement.dataset.theme !== undefined);
        return await tab.evaluate(() => {
          // Resolved through a probe, so that the minifier's spelling of a colour does not matter.
          const probe = document.createElement("div");
          probe.style.color = "var(--border)";
          probe.style.backgroundColor = "var(--panel)";
          document.body.append(probe);
          const style = getComputedStyle(probe);
          const colours = [style.color, style.backgroundColor];
          probe.remove();
          return colours;
        });
      } finally {
        await context.close();
      }
    };
    expect(await border("more", "light")).toEqual(["rgb(0, 0, 0)", "rgb(255, 255, 255)"]);
    expect(await border("more", "dark")).toEqual(["rgb(255, 255, 255)", "rgb(0, 0, 0)"]);
    expect(await border("no-preference", "light")).not.toEqual(["rgb(0, 0, 0)", "rgb(255, 255, 255)"]);
  });
});
