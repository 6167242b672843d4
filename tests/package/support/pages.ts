// Pages for the package's browser test: what a developer writes to use the tarball's files in
// Chromium with no bundler and no import map, and the readings the test takes from them.

import type { Page } from "playwright-core";

const BOX = 'style="display:block;width:320px;height:240px"';

/** The core from lib/index.js in a module script: a whole share link read, its loop's JSON. */
export const CORE_PAGE = `<!doctype html>
<html><head><link rel="icon" href="data:,"></head><body>
<script type="module">
import { FORMAT_VERSION, generate, parseQuery, toJSON } from "/node_modules/quintic-loops/lib/index.js";
const link = parseQuery("https://example.org/loops/?seed=misty-heron-42&n=7");
window.__core = { fv: FORMAT_VERSION, seed: link.seed, json: toJSON(generate(link.params, link.seed)) };
</script>
</body></html>
`;

/**
 * The widget from `src`: a paused pen (autoplay off), a paused pen under reduced motion when the
 * context emulates it, and one with app-url; contour-change events are kept for the test.
 */
export function widgetPage(src: string): string {
  return `<!doctype html>
<html><head><link rel="icon" href="data:,"></head><body>
<script>window.__changes = []; addEventListener("contour-change", (e) => __changes.push({ id: e.target.id, json: e.detail.json, query: e.detail.query }));</script>
<script type="module" src="${src}"></script>
<quintic-loop id="pen" seed="misty-heron-42" n="7" mode="pen" autoplay="off" ${BOX}></quintic-loop>
<quintic-loop id="still" seed="misty-heron-42" n="7" mode="pen" ${BOX}></quintic-loop>
<quintic-loop id="linked" seed="misty-heron-42" app-url="https://example.org/loops/" autoplay="off" ${BOX}></quintic-loop>
</body></html>
`;
}

export const IDS = ["pen", "still", "linked"] as const;

/** Waits until every element of `ids` has drawn a frame. */
export async function drawn(page: Page, ids: readonly string[]): Promise<void> {
  await page.waitForFunction(
    (list) =>
      list.every((id) => ((document.getElementById(id) as unknown as { frameCount?: number }).frameCount ?? 0) > 0),
    ids,
    { timeout: 30_000 },
  );
}

export interface WidgetReading {
  defined: boolean;
  playing: boolean;
  appLink: string | null;
  linkHidden: boolean;
  /** Pixels of the curve layer (the bottom canvas) that differ from its background. */
  curvePixels: number;
}

/** What the element `id` shows and says. */
export function readWidget(page: Page, id: string): Promise<WidgetReading> {
  return page.$eval(`#${id}`, (el) => {
    const loop = el as unknown as { playing: boolean; appLink: string | null };
    const shadow = el.shadowRoot!;
    const canvas = shadow.querySelector("canvas")!;
    const { data } = canvas.getContext("2d")!.getImageData(0, 0, canvas.width, canvas.height);
    let differing = 0;
    for (let k = 0; k < data.length; k += 4) {
      if (data[k] !== data[0] || data[k + 1] !== data[1] || data[k + 2] !== data[2]) differing++;
    }
    return {
      defined: customElements.get("quintic-loop") !== undefined,
      playing: loop.playing,
      appLink: loop.appLink,
      linkHidden: shadow.querySelector("a")!.hidden,
      curvePixels: differing,
    };
  });
}
