// Where the loop may go: the largest rectangle of the window that nothing open covers (the
// panel, the plots, the status line, the toggles, a notice, the legend). Pure: it works on
// rectangles the caller measured, so the same rule serves every window size.

import type { Insets, Viewport } from "../../render/index.ts";

export interface Rect {
  readonly left: number;
  readonly top: number;
  readonly right: number;
  readonly bottom: number;
}

/** Kept between the loop's area and anything over the stage, in CSS px. */
export const CLEAR_GAP = 8;

/**
 * Rectangles of the viewport clear of `covers` (each grown by `gap`), among them every one that
 * cannot grow in any direction: each side of such a rectangle lies on the viewport's edge or on a
 * cover's, so every pair of left and right edges and, between them, every gap between the covers
 * that cross that band, finds them all. Some found are inside others, which is harmless to pick
 * from. A dozen covers: under two thousand rectangles, cheap enough for every refit.
 */
export function clearRects(viewport: Viewport, covers: readonly Rect[], gap = CLEAR_GAP): Rect[] {
  const { width, height } = viewport;
  const grown = covers
    .map((c) => ({
      left: Math.max(0, c.left - gap),
      top: Math.max(0, c.top - gap),
      right: Math.min(width, c.right + gap),
      bottom: Math.min(height, c.bottom + gap),
    }))
    .filter((c) => c.right > c.left && c.bottom > c.top);
  const lefts = [0, ...grown.map((c) => c.right)];
  const rights = [width, ...grown.map((c) => c.left)];
  const found: Rect[] = [];
  for (const left of lefts) {
    for (const right of rights) {
      if (right <= left) continue;
      const across = grown.filter((c) => c.left < right && c.right > left).sort((a, b) => a.top - b.top);
      let top = 0;
      for (const c of [...across, { top: height, bottom: height }]) {
        if (c.top > top) found.push({ left, top, right, bottom: c.top });
        top = Math.max(top, c.bottom);
      }
    }
  }
  return found;
}

/**
 * The clear rectangle that shows a box of this `aspect` (width / height) largest; of two that show
 * it alike, the larger. Null when the covers leave nothing.
 */
export function largestClearRect(rects: readonly Rect[], aspect: number): Rect | null {
  const a = Number.isFinite(aspect) && aspect > 0 ? aspect : 1;
  let best: Rect | null = null;
  let bestScale = 0;
  let bestArea = 0;
  for (const r of rects) {
    const w = r.right - r.left,
      h = r.bottom - r.top;
    const scale = Math.min(w / a, h);
    const area = w * h;
    if (scale > bestScale || (scale === bestScale && area > bestArea)) {
      best = r;
      bestScale = scale;
      bestArea = area;
    }
  }
  return best;
}

/**
 * Whether some clear rectangle is at least a third of the window each way: the room a layout
 * needs before the app folds the plots, then the panel, for the loop (at load and on a resize).
 */
export function roomy(rects: readonly Rect[], viewport: Viewport): boolean {
  return rects.some((r) => r.right - r.left >= viewport.width / 3 && r.bottom - r.top >= viewport.height / 3);
}

/** The insets that leave exactly `rect` of the viewport; none when there is no clear rectangle. */
export function insetsOf(viewport: Viewport, rect: Rect | null): Insets {
  if (rect === null) return { top: 0, right: 0, bottom: 0, left: 0 };
  return { top: rect.top, right: viewport.width - rect.right, bottom: viewport.height - rect.bottom, left: rect.left };
}

/** Width over height of a world box, with fitView's floor for a box that is a point or a line. */
export function boxAspect(width: number, height: number): number {
  const size = Math.max(width, height);
  if (!(size > 0)) return 1;
  return Math.max(width, size * 0.1) / Math.max(height, size * 0.1);
}
