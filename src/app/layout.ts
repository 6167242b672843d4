// Where the loop may go on screen: the canvas minus the panels that cover its edges, when the
// screen is wide enough to spare the room. Pure: it works on rectangles measured by the caller.

import type { Insets, Viewport } from "../render/index.ts";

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
