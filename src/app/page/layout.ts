// Where the loop may go on screen: the canvas minus the panels that cover its edges, when the
// screen is wide enough to spare the room. Pure: it works on rectangles measured by the caller.

import type { Insets, Viewport } from "../../render/index.ts";

/** The panel's width in CSS pixels. */
export const PANEL_WIDTH = 300;

export interface EdgeRect {
  readonly left: number;
  readonly right: number;
  readonly width: number;
}

/** The status line's height across the top. */
const STATUS_HEIGHT = 48;
const GAP = 8;

/**
 * `panel`: the settings panel (docked right when it sits in the right half); `plots`: the plots
 * box (docked left), or null when hidden. Below 45% of the width left for the loop, neither is
 * kept clear: the loop would be a sliver.
 */
export function stageInsets(viewport: Viewport, panel: EdgeRect, plots: EdgeRect | null): Insets {
  const insets = { top: STATUS_HEIGHT, right: 0, bottom: 0, left: 0 };
  if (panel.width > 0 && panel.left > viewport.width / 2) insets.right = viewport.width - panel.left + GAP;
  if (plots !== null && plots.width > 0) insets.left = plots.right + GAP;
  if (viewport.width - insets.left - insets.right < 0.45 * viewport.width) insets.left = insets.right = 0;
  return insets;
}

/**
 * Phones, landscape phones and small tablets: below 720 CSS px wide or 560 high the loop gets the
 * screen; the panel and the plots are overlays that open on demand (drawer.ts). The same query
 * as the stylesheet's.
 */
export const COMPACT_QUERY = "(max-width: 719.98px), (max-height: 559.98px)";

export function isCompact(): boolean {
  return typeof matchMedia === "function" && matchMedia(COMPACT_QUERY).matches;
}

export interface EdgeBand {
  readonly top: number;
  readonly bottom: number;
}

/**
 * On a compact screen: the panel and the plots open over the loop, so they take no room (opening
 * them leaves the view where it is); only the status line across the top (`status`, one or two
 * lines) and the bar of buttons at the bottom (`bar`) are kept clear. Null: not shown.
 */
export function compactInsets(viewport: Viewport, status: EdgeBand | null, bar: EdgeBand | null): Insets {
  const top =
    status !== null && status.bottom > status.top ? Math.min(status.bottom + GAP / 2, viewport.height / 3) : 0;
  const bottom =
    bar !== null && bar.bottom > bar.top ? Math.min(viewport.height - bar.top + GAP / 2, viewport.height / 3) : 0;
  return { top: Math.max(0, top), right: 0, bottom: Math.max(0, bottom), left: 0 };
}

export interface InsetElements {
  plots: HTMLElement;
  status?: HTMLElement;
  compactBar?: HTMLElement;
}

/**
 * What the app's view keeps clear: at phone sizes the status line and the bar of buttons (the
 * drawer and the plots open over the loop, and the view stays when they do); else the panel,
 * where it is or, before it exists, where it is going to be (top right, PANEL_WIDTH wide), and
 * the plots when shown.
 */
export function appInsets(
  viewport: Viewport,
  el: InsetElements,
  panel: HTMLElement | null,
  showPlots: boolean,
): Insets {
  const rect = (e?: HTMLElement | null) => e?.getBoundingClientRect() ?? null;
  if (isCompact()) return compactInsets(viewport, rect(el.status), rect(el.compactBar));
  const box = rect(panel) ?? { width: PANEL_WIDTH, left: viewport.width - PANEL_WIDTH, right: viewport.width };
  return stageInsets(viewport, box, showPlots ? rect(el.plots) : null);
}
