// Helpers for pages that host <quintic-loop> elements: a throwaway page on the test server's
// origin, a count of animation-frame requests and live observers, and the widget's pixels.

import type { Browser, BrowserContextOptions, Page } from "playwright-core";

export interface WidgetPage {
  page: Page;
  /** console.warn lines. */
  warnings: string[];
  /** console.error lines and uncaught exceptions. */
  errors: string[];
  close(): Promise<void>;
}

interface Instrumented {
  __rafCalls: number;
  /** The page's own requestAnimationFrame, uncounted: for the tests' waits (animationFrames). */
  __raf: typeof requestAnimationFrame;
  __liveObservers: number;
  __changes: { id: string; query: string; json: string }[];
  __violations: string[];
}

/** Counts rAF requests and live Intersection/Resize observers; records contour-change events and CSP violations. */
export function instrument(): void {
  const w = window as unknown as Instrumented;
  w.__rafCalls = 0;
  w.__liveObservers = 0;
  w.__changes = [];
  w.__violations = [];
  const raf = window.requestAnimationFrame.bind(window);
  w.__raf = raf;
  window.requestAnimationFrame = (callback) => {
    w.__rafCalls++;
    return raf(callback);
  };
  for (const Observer of [IntersectionObserver, ResizeObserver] as const) {
    const live = new WeakSet<object>();
    const { observe, disconnect } = Observer.prototype as unknown as {
      observe: (...a: unknown[]) => void;
      disconnect: () => void;
    };
    (Observer.prototype as unknown as { observe: unknown }).observe = function (this: object, ...args: unknown[]) {
      if (!live.has(this)) {
        live.add(this);
        w.__liveObservers++;
      }
      return observe.apply(this, args);
    };
    (Observer.prototype as unknown as { disconnect: unknown }).disconnect = function (this: object) {
      if (live.has(this)) {
        live.delete(this);
        w.__liveObservers--;
      }
      return disconnect.apply(this);
    };
  }
  document.addEventListener("contour-change", (event) => {
    const detail = (event as CustomEvent<{ query: string; json: string }>).detail;
    w.__changes.push({ id: (event.target as Element).id, query: detail.query, json: detail.json });
  });
  document.addEventListener("securitypolicyviolation", (event) => {
    w.__violations.push(`${event.violatedDirective} ${event.blockedURI}`);
  });
}

export async function watchConsole(page: Page): Promise<{ warnings: string[]; errors: string[] }> {
  const warnings: string[] = [];
  const errors: string[] = [];
  page.on("console", (message) => {
    if (message.type() === "warning") warnings.push(message.text());
    if (message.type() === "error") errors.push(message.text());
  });
  page.on("pageerror", (error) => errors.push(error.message));
  return { warnings, errors };
}

/** A page at `${base}__widget-test.html` whose body is `body`, with the built widget module loaded. */
export async function openWidgetPage(
  browser: Browser,
  base: string,
  body: string,
  options: BrowserContextOptions = {},
): Promise<WidgetPage> {
  const context = await browser.newContext({ viewport: { width: 1000, height: 700 }, ...options });
  const page = await context.newPage();
  const { warnings, errors } = await watchConsole(page);
  await page.addInitScript(instrument);
  const url = `${base}__widget-test.html`;
  await page.route(url, (route) =>
    route.fulfill({
      contentType: "text/html; charset=utf-8",
      body: `<!doctype html><html><head><meta charset="utf-8"><script type="module" src="./widget/quintic-loop.js"></script>
<style>body { margin: 0 } quintic-loop { width: 300px; height: 200px; display: inline-block }</style></head><body>${body}</body></html>`,
    }),
  );
  await page.goto(url);
  await page.waitForFunction(() => customElements.get("quintic-loop") !== undefined);
  return { page, warnings, errors, close: () => context.close() };
}

export function frameCount(page: Page, selector: string): Promise<number> {
  return page.$eval(selector, (el) => (el as unknown as { frameCount: number }).frameCount);
}

/** Waits until the widget at `selector` has drawn `count` more frames than it has now. */
export async function moreFrames(page: Page, selector: string, count: number): Promise<void> {
  const target = (await frameCount(page, selector)) + count;
  await page.waitForFunction(
    ([selector, target]) =>
      (document.querySelector(selector) as unknown as { frameCount: number }).frameCount >= target,
    [selector, target] as const,
  );
}

/**
 * Whether the element is on screen, as the first report of a fresh IntersectionObserver says. The
 * widget's own observer, older, has had its report of the same layout by then (observers hear in
 * the order they began to observe), so a frame it asked for in answer is at most a frame away.
 */
export function intersecting(page: Page, selector: string): Promise<boolean> {
  return page.$eval(
    selector,
    (el) =>
      new Promise<boolean>((done) => {
        const observer = new IntersectionObserver((entries) => {
          observer.disconnect();
          done(entries[entries.length - 1].isIntersecting);
        });
        observer.observe(el);
      }),
  );
}

export function counters(
  page: Page,
): Promise<{ raf: number; observers: number; changes: Instrumented["__changes"]; violations: string[] }> {
  return page.evaluate(() => {
    const w = window as unknown as Instrumented;
    return { raf: w.__rafCalls, observers: w.__liveObservers, changes: w.__changes, violations: w.__violations };
  });
}

/** The widget's stacked canvases as one data URL, and how many colours a coarse sample holds. */
export function widgetImage(
  page: Page,
  selector: string,
): Promise<{ url: string; colours: number; width: number; height: number }> {
  return page.$eval(selector, (el) => {
    const layers = [...el.shadowRoot!.querySelectorAll("canvas")];
    const copy = document.createElement("canvas");
    copy.width = layers[0].width;
    copy.height = layers[0].height;
    const ctx = copy.getContext("2d")!;
    for (const layer of layers) ctx.drawImage(layer, 0, 0);
    const data = ctx.getImageData(0, 0, copy.width, copy.height).data;
    const seen = new Set<number>();
    for (let i = 0; i < data.length; i += 16) seen.add((data[i] << 16) | (data[i + 1] << 8) | data[i + 2]);
    return { url: copy.toDataURL(), colours: seen.size, width: copy.width, height: copy.height };
  });
}
