// Where the loop may go on screen, at every window size: the largest clear rectangle of the stage
// (clearArea.ts) among what is over it now, measured from the page. The panel is expected at its
// place, top right, before it is built, so that the first frame is already clear of it.

import type { Box } from "../../core/index.ts";
import type { Insets, Viewport } from "../../render/index.ts";
import { boxAspect, clearRects, insetsOf, largestClearRect, roomy, type Rect } from "./clearArea.ts";

/** The panel's width in CSS pixels. */
export const PANEL_WIDTH = 300;

/**
 * Phones, landscape phones and small tablets: below 720 CSS px wide or 560 high the panel is a
 * drawer and the plots a sheet, both over the loop and closed at first (drawer.ts). The same
 * query as the stylesheet's.
 */
export const COMPACT_QUERY = "(max-width: 719.98px), (max-height: 559.98px)";

export function isCompact(): boolean {
  return typeof matchMedia === "function" && matchMedia(COMPACT_QUERY).matches;
}

/** What may lie over the stage. Missing ones are not on this page. */
export interface CoverElements {
  plots: HTMLElement;
  /** The status line; the bar of toggles ("Plots", and "Controls" on a phone). */
  status?: HTMLElement;
  compactBar?: HTMLElement;
  /** The panel's host (the drawer on a phone), a notice, the colour legend. */
  guiHost?: HTMLElement;
  notice?: HTMLElement;
  colourLegend?: HTMLElement;
}

/** An element's box when it is rendered and not empty, else null. */
function shown(el: HTMLElement | undefined): Rect | null {
  if (el === undefined || el.getClientRects().length === 0) return null;
  const r = el.getBoundingClientRect();
  return r.width > 0 && r.height > 0 ? r : null;
}

/**
 * The boxes over the stage now. Before the panel is built (`panelBuilt` false) on a wide screen,
 * where it is going to be: the right PANEL_WIDTH, the full height (its most).
 */
export function coversOf(viewport: Viewport, el: CoverElements, panelBuilt: boolean): Rect[] {
  const boxes = [el.status, el.compactBar, el.plots, el.notice, el.colourLegend].map(shown);
  const panel =
    panelBuilt || isCompact()
      ? shown(el.guiHost)
      : { left: viewport.width - PANEL_WIDTH, top: 0, right: viewport.width, bottom: viewport.height };
  return [...boxes, panel].filter((r): r is Rect => r !== null);
}

/**
 * What the view keeps clear to frame `box`: all but the clear rectangle that shows it largest.
 * Nothing when the covers leave no rectangle at all.
 */
export function appInsets(viewport: Viewport, el: CoverElements, panelBuilt: boolean, box: Box): Insets {
  const rects = clearRects(viewport, coversOf(viewport, el, panelBuilt));
  return insetsOf(viewport, largestClearRect(rects, boxAspect(box.maxX - box.minX, box.maxY - box.minY)));
}

/** Whether the layout as it is leaves a clear rectangle of a third of the window each way. */
export function hasRoom(viewport: Viewport, el: CoverElements, panelBuilt: boolean): boolean {
  return roomy(clearRects(viewport, coversOf(viewport, el, panelBuilt)), viewport);
}

/**
 * Calls `changed` whenever one of the covers changes size, opens or closes (a fold, a drawer, a
 * notice, the legend, lil-gui's folders): an automatic view then refits into what is left.
 * Returns a function that stops.
 */
export function observeCovers(el: CoverElements, changed: () => void): () => void {
  const observer = new ResizeObserver(() => changed());
  for (const e of [el.status, el.compactBar, el.plots, el.guiHost, el.notice, el.colourLegend])
    if (e !== undefined) observer.observe(e);
  return () => observer.disconnect();
}
