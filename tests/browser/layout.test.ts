// The whole loop in view at every window size (issue 22): phones, tablets, laptops and large
// screens, several seeds each. No point of the curve (2 000, evenly in t) may be under the panel,
// the plots, an open drawer, the toggles, the status line, a notice or the legend, or off the
// screen: after load, after F, after opening and closing the plots and the panel (or, on a phone,
// its drawers), and after the window turns to its other orientation.

import type { Browser, BrowserContextOptions, Page } from "playwright-core";
import { afterAll, beforeAll, describe, expect, inject, it } from "vitest";
import { COMPACT_QUERY } from "../../src/app/page/layout.ts";
import { launchChromium } from "./support/browser.ts";
import { openApp } from "./support/page.ts";
import { openWidgetPage } from "./support/widget.ts";

const base = inject("baseURL");
let browser: Browser;

beforeAll(async () => {
  browser = await launchChromium();
});
afterAll(async () => {
  await browser?.close();
});

type Kind = "phone" | "tablet" | "desktop";
const SIZES: readonly [number, number, Kind][] = [
  [390, 844, "phone"],
  [844, 390, "phone"],
  [720, 560, "desktop"],
  [768, 1024, "tablet"],
  [800, 1280, "tablet"],
  [1024, 768, "desktop"],
  [1180, 820, "tablet"],
  [1280, 800, "desktop"],
  [1366, 768, "desktop"],
  [1440, 900, "desktop"],
  [1920, 1080, "desktop"],
  [3840, 2160, "desktop"],
];
const SEEDS = ["layout-check-1", "layout-check-2", "misty-heron-42"];

function contextFor(width: number, height: number, kind: Kind): BrowserContextOptions {
  const touch = kind !== "desktop";
  return {
    viewport: { width, height },
    deviceScaleFactor: kind === "phone" ? 3 : kind === "tablet" ? 2 : 1,
    hasTouch: touch,
    isMobile: touch,
    reducedMotion: "reduce",
  };
}

interface Hidden {
  /** Share of the sampled points hidden or off screen. */
  share: number;
  /** How many points each cover hides (a point under two counts for both). */
  by: Record<string, number>;
}

/** What covers the curve: every element over the stage that is rendered now, by name. */
function hiddenShare(page: Page): Promise<Hidden> {
  return page.evaluate(() => {
    type Point = { x: number; y: number };
    const hooks = (
      window as unknown as { quinticLoops: { snapshot(): { period: number }; curvePointOnScreen(t: number): Point } }
    ).quinticLoops;
    const covers: { name: string; r: DOMRect }[] = [];
    const add = (name: string, el: Element | null) => {
      if (el === null || el.getClientRects().length === 0) return;
      const style = getComputedStyle(el);
      if (style.visibility === "hidden" || style.clipPath === "inset(50%)") return;
      const r = el.getBoundingClientRect();
      if (r.width > 0 && r.height > 0) covers.push({ name, r });
    };
    add("panel", document.getElementById("gui-host"));
    add("plots", document.getElementById("plots"));
    for (const b of document.querySelectorAll("#compact-bar button")) add("toggles", b);
    for (const el of document.querySelectorAll("#status > *")) add("status", el);
    add("notice", document.getElementById("notice"));
    add("legend", document.getElementById("colour-legend"));
    const { period } = hooks.snapshot();
    const count = 2000;
    const by: Record<string, number> = {};
    let hidden = 0;
    for (let k = 0; k < count; k++) {
      const p = hooks.curvePointOnScreen((k / count) * period);
      let under = false;
      if (!(p.x >= 0 && p.y >= 0 && p.x <= innerWidth && p.y <= innerHeight)) {
        by.offScreen = (by.offScreen ?? 0) + 1;
        under = true;
      }
      for (const { name, r } of covers) {
        if (p.x >= r.left && p.x <= r.right && p.y >= r.top && p.y <= r.bottom) {
          by[name] = (by[name] ?? 0) + 1;
          under = true;
        }
      }
      if (under) hidden++;
    }
    return { share: hidden / count, by };
  });
}

/**
 * The layout has come to rest: the panel built (at once on a wide screen, with the drawer on a
 * phone), lil-gui's folding transition over, and two animation frames, in which every resize
 * observer the change set off has reported and the view has been refitted.
 */
async function settled(page: Page): Promise<void> {
  await page.waitForFunction(
    (query) =>
      (matchMedia(query).matches || document.querySelector(".lil-gui.lil-root") !== null) &&
      document.querySelector(".lil-gui.lil-transition") === null,
    COMPACT_QUERY,
  );
  await page.evaluate(
    () =>
      new Promise<void>((done) => requestAnimationFrame(() => setTimeout(() => requestAnimationFrame(() => done())))),
  );
  // Folding may have started in that frame (lil-gui measures before it animates): wait it out too.
  await page.waitForFunction(() => document.querySelector(".lil-gui.lil-transition") === null);
  await page.evaluate(
    () => new Promise<void>((done) => requestAnimationFrame(() => requestAnimationFrame(() => done()))),
  );
}

const compact = (page: Page) => page.evaluate((query) => matchMedia(query).matches, COMPACT_QUERY);

/** The share of hidden points in each state so far, for the log. */
type Measured = { state: string; hidden: Hidden };

/** Once the layout has come to rest: nothing hidden, else which state, and what hides how much. */
async function measure(page: Page, state: string, out: Measured[]): Promise<void> {
  await settled(page);
  const hidden = await hiddenShare(page);
  out.push({ state, hidden });
  expect({ state, by: hidden.by }).toEqual({ state, by: {} });
}

/** Presses a toggle (by its accessible name) and checks that it says what it did. */
async function toggle(page: Page, name: string): Promise<void> {
  const button = page.getByRole("button", { name, exact: true });
  const before = await button.getAttribute("aria-expanded");
  await button.click();
  await expect.poll(() => button.getAttribute("aria-expanded")).not.toBe(before);
}

/** The wide layouts' panel folds to its title and unfolds again (lil-gui's title button). */
async function togglePanel(page: Page): Promise<void> {
  const title = page.locator(".lil-gui.lil-root > .lil-title");
  const before = await title.getAttribute("aria-expanded");
  await title.click();
  await expect.poll(() => title.getAttribute("aria-expanded")).not.toBe(before);
}

/** Every state the issue names, in one page: load, F, both toggles twice, then a turn. */
async function walk(page: Page, turned: { width: number; height: number }): Promise<Measured[]> {
  const out: Measured[] = [];
  await measure(page, "load", out);
  await page.keyboard.press("f");
  await measure(page, "F", out);
  if (await compact(page)) {
    for (const name of ["Controls", "Controls", "Plots", "Plots"]) {
      await toggle(page, name);
      await measure(
        page,
        `${name} ${await page.getByRole("button", { name, exact: true }).getAttribute("aria-expanded")}`,
        out,
      );
    }
  } else {
    for (let k = 0; k < 2; k++) {
      await toggle(page, "Plots");
      await measure(page, `plots ${(await page.locator("#plots").isVisible()) ? "open" : "folded"}`, out);
    }
    for (let k = 0; k < 2; k++) {
      await togglePanel(page);
      const open = await page.locator(".lil-gui.lil-root > .lil-title").getAttribute("aria-expanded");
      await measure(page, `panel ${open === "true" ? "open" : "folded"}`, out);
    }
  }
  await page.setViewportSize(turned);
  await measure(page, `turned to ${turned.width}×${turned.height}`, out);
  return out;
}

describe("the whole loop in view at every window size", () => {
  for (const [width, height, kind] of SIZES) {
    for (const seed of SEEDS) {
      it(`${width}×${height} (${kind}), seed ${seed}`, async () => {
        const app = await openApp(browser, `${base}?seed=${seed}`, contextFor(width, height, kind));
        try {
          const states = await walk(app.page, { width: height, height: width });
          const line = states.map(({ state, hidden }) => `${state} ${(hidden.share * 100).toFixed(1)}%`).join(", ");
          console.log(`${width}×${height} ${seed}: ${line}`);
          expect(app.errors).toEqual([]);
        } finally {
          await app.close();
        }
      });
    }
  }

  it("the plots fold for the room at load and on a resize, unless the user chose; focus stays with the toggle", async () => {
    const app = await openApp(browser, `${base}?seed=layout-check-1`, contextFor(1366, 768, "desktop"));
    try {
      const { page } = app;
      const plots = page.locator("#plots");
      const toggle = page.getByRole("button", { name: "Plots", exact: true });
      await settled(page);
      expect(await plots.isVisible()).toBe(true);
      // 720 × 560: above the plots and left of the panel, less than a third of the height is clear.
      await page.locator("#unshifted").focus();
      await page.setViewportSize({ width: 720, height: 560 });
      await settled(page);
      expect(await plots.isVisible()).toBe(false);
      expect(await toggle.getAttribute("aria-expanded")).toBe("false");
      expect(await page.evaluate(() => document.activeElement?.id)).toBe("plots-button");
      // Folded for the room, they come back with it.
      await page.setViewportSize({ width: 1366, height: 768 });
      await settled(page);
      expect(await plots.isVisible()).toBe(true);
      // Opened by the user, they stay open however small the window gets, and the loop fits what is left.
      await page.setViewportSize({ width: 720, height: 560 });
      await toggle.press("Enter");
      await settled(page);
      expect(await plots.isVisible()).toBe(true);
      await page.setViewportSize({ width: 760, height: 580 });
      await settled(page);
      expect(await plots.isVisible()).toBe(true);
      expect((await hiddenShare(page)).by).toEqual({});
      expect(app.errors).toEqual([]);
    } finally {
      await app.close();
    }
  });

  it("the panel folds to its title by keyboard, focus staying on it, and the loop takes the room", async () => {
    const app = await openApp(browser, `${base}?seed=layout-check-2`, contextFor(1024, 768, "desktop"));
    try {
      const { page } = app;
      await settled(page);
      const before = await page.evaluate(() =>
        (
          window as unknown as { quinticLoops: { viaPointOnScreen(i: number): { x: number } } }
        ).quinticLoops.viaPointOnScreen(0),
      );
      const title = page.locator(".lil-gui.lil-root > .lil-title");
      await title.focus();
      await page.keyboard.press("Enter");
      await settled(page);
      expect(await title.getAttribute("aria-expanded")).toBe("false");
      expect(await page.evaluate(() => document.activeElement?.classList.contains("lil-title"))).toBe(true);
      const panel = await page.locator("#gui-host").evaluate((el) => el.getBoundingClientRect().toJSON() as DOMRect);
      expect(panel.height).toBeLessThan(60);
      const after = await page.evaluate(() =>
        (
          window as unknown as { quinticLoops: { viaPointOnScreen(i: number): { x: number } } }
        ).quinticLoops.viaPointOnScreen(0),
      );
      expect(after).not.toEqual(before);
      expect((await hiddenShare(page)).by).toEqual({});
      expect(app.errors).toEqual([]);
    } finally {
      await app.close();
    }
  });

  it("a view the user has zoomed stays where it is when the plots or the panel open and close", async () => {
    const app = await openApp(browser, `${base}?seed=layout-check-3`, contextFor(1280, 800, "desktop"));
    try {
      const { page } = app;
      await settled(page);
      await page.keyboard.press("-");
      const marks = () =>
        page.evaluate(() => {
          const hooks = (window as unknown as { quinticLoops: { viaPointOnScreen(i: number): object } }).quinticLoops;
          return [hooks.viaPointOnScreen(0), hooks.viaPointOnScreen(1)];
        });
      const zoomed = await marks();
      await toggle(page, "Plots");
      await settled(page);
      await togglePanel(page);
      await settled(page);
      expect(await marks()).toEqual(zoomed);
      await toggle(page, "Plots");
      await togglePanel(page);
      await settled(page);
      expect(await marks()).toEqual(zoomed);
      // F hands the view back to the loop, fitted into what is clear.
      await page.keyboard.press("f");
      await settled(page);
      expect(await marks()).not.toEqual(zoomed);
      expect((await hiddenShare(page)).by).toEqual({});
      expect(app.errors).toEqual([]);
    } finally {
      await app.close();
    }
  });

  it("1024×768 with a notice shown (a link with corrected values) and the colour legend: neither covers the loop", async () => {
    const app = await openApp(browser, `${base}?seed=layout-check-1&n=abc`, contextFor(1024, 768, "desktop"));
    try {
      const { page } = app;
      await expect.poll(() => page.locator("#notice").isVisible()).toBe(true);
      await settled(page);
      expect((await hiddenShare(page)).by).toEqual({});
      await page.evaluate(() =>
        (window as unknown as { quinticLoops: { configure(p: object): void } }).quinticLoops.configure({
          colourBy: "speed",
        }),
      );
      await expect.poll(() => page.locator("#colour-legend").isVisible()).toBe(true);
      await settled(page);
      expect((await hiddenShare(page)).by).toEqual({});
      expect(app.errors).toEqual([]);
    } finally {
      await app.close();
    }
  });
});

describe("the widget fits its own box", () => {
  it("at 200×150, 400×300 and 1200×400 the curve touches no edge and is clear of the legend, and of the controls where there is room", async () => {
    const sizes = [
      [200, 150],
      [400, 300],
      [1200, 400],
    ] as const;
    const body = sizes
      .map(
        ([w, h], k) =>
          `<quintic-loop id="w${k}" seed="layout-widget-${k}" autoplay="off" controls colour-by="speed" style="width: ${w}px; height: ${h}px; display: block"></quintic-loop>`,
      )
      .join("");
    const widgets = await openWidgetPage(browser, base, body, { viewport: { width: 1280, height: 1000 } });
    try {
      const { page } = widgets;
      const ids = sizes.map((_, k) => `w${k}`);
      await page.waitForFunction(
        (ids) => ids.every((id) => (document.getElementById(id) as unknown as { frameCount: number }).frameCount > 0),
        ids,
      );
      const found = await page.evaluate((ids) => {
        return ids.map((id) => {
          const host = document.getElementById(id)!;
          const root = host.shadowRoot!;
          // The first canvas holds the background and the curve alone (marks and the point are above it).
          const curve = root.querySelector("canvas")!;
          const { width, height } = curve;
          const data = curve.getContext("2d")!.getImageData(0, 0, width, height).data;
          const at = (x: number, y: number) => {
            const i = 4 * (y * width + x);
            return (data[i] << 16) | (data[i + 1] << 8) | data[i + 2];
          };
          const counts = new Map<number, number>();
          for (let y = 0; y < height; y++)
            for (let x = 0; x < width; x++) counts.set(at(x, y), (counts.get(at(x, y)) ?? 0) + 1);
          const background = [...counts.entries()].sort((a, b) => b[1] - a[1])[0][0];
          const origin = host.getBoundingClientRect();
          const shownBoxes = [...root.querySelectorAll<HTMLElement>(".legend, .bar, .app-link")]
            .filter((el) => el.getClientRects().length > 0 && getComputedStyle(el).visibility !== "hidden")
            .map((el) => {
              const r = el.getBoundingClientRect();
              return {
                name: el.className,
                left: r.left - origin.left,
                top: r.top - origin.top,
                right: r.right - origin.left,
                bottom: r.bottom - origin.top,
              };
            });
          let edge = 0,
            drawn = 0;
          const under: Record<string, number> = {};
          for (let y = 0; y < height; y++)
            for (let x = 0; x < width; x++) {
              if (at(x, y) === background) continue;
              drawn++;
              if (x === 0 || y === 0 || x === width - 1 || y === height - 1) edge++;
              for (const b of shownBoxes)
                if (x + 1 > b.left && x < b.right && y + 1 > b.top && y < b.bottom)
                  under[b.name] = (under[b.name] ?? 0) + 1;
            }
          const dock = (under.bar ?? 0) + (under["app-link"] ?? 0);
          return {
            id,
            width,
            height,
            drawn: drawn > 0,
            edge,
            legend: under.legend ?? 0,
            dock,
            boxes: shownBoxes.map((b) => b.name).sort(),
          };
        });
      }, ids);
      expect(found).toEqual(
        sizes.map(([width, height], k) => ({
          id: `w${k}`,
          width,
          height,
          drawn: true,
          edge: 0,
          legend: 0,
          // Under 160 px high the bar and the link lie over the loop: no room to spare (widget/quinticLoop.ts).
          dock: height < 160 ? found[k].dock : 0,
          boxes: ["app-link", "bar", "legend"],
        })),
      );
      expect(widgets.errors).toEqual([]);
    } finally {
      await widgets.close();
    }
  });
});
