// Camera math, pure: which world point sits at the canvas centre and how many CSS pixels one
// world unit spans. World y points up and the screen's y down, so every mapping flips y here
// and nowhere else.

import type { Box } from "../../core/index.ts";

export interface View {
  /** World point at the centre of the viewport. */
  readonly cx: number;
  readonly cy: number;
  /** CSS pixels per world unit. */
  readonly scale: number;
}

export interface Viewport {
  /** CSS pixels. */
  readonly width: number;
  readonly height: number;
  /** Device pixels per CSS pixel. */
  readonly dpr: number;
}

/** Space kept free at each edge (CSS px), e.g. under a panel. */
export interface Insets {
  top: number;
  right: number;
  bottom: number;
  left: number;
}

export const NO_INSETS: Readonly<Insets> = { top: 0, right: 0, bottom: 0, left: 0 };

const MIN_SCALE = 1e-12;
const MAX_SCALE = 1e12;

function clampScale(scale: number): number {
  return Math.min(MAX_SCALE, Math.max(MIN_SCALE, scale));
}

/**
 * The view that shows `box` whole inside the viewport minus `insets`, with `margin` (a fraction
 * of the box) around it. A degenerate box (one point, a line) still gets a finite scale.
 */
export function fitView(box: Box, viewport: Viewport, margin = 0.06, insets: Insets = NO_INSETS): View {
  const w = Math.max(1, viewport.width - insets.left - insets.right);
  const h = Math.max(1, viewport.height - insets.top - insets.bottom);
  const bw = box.maxX - box.minX;
  const bh = box.maxY - box.minY;
  // A zero-size box: frame a square of 1 unit, or 10% of the other side when only one is zero.
  const size = Math.max(bw, bh);
  const fw = Math.max(bw, size * 0.1, size === 0 ? 1 : 0);
  const fh = Math.max(bh, size * 0.1, size === 0 ? 1 : 0);
  const scale = clampScale(Math.min(w / (fw * (1 + 2 * margin)), h / (fh * (1 + 2 * margin))));
  // The free area's centre is off the viewport's centre by half the inset difference.
  const offX = (insets.left - insets.right) / 2;
  const offY = (insets.top - insets.bottom) / 2;
  return {
    cx: (box.minX + box.maxX) / 2 - offX / scale,
    cy: (box.minY + box.maxY) / 2 + offY / scale,
    scale,
  };
}

/** Zoom by `factor` keeping the world point under screen point (sx, sy) fixed. */
export function zoomAt(view: View, viewport: Viewport, factor: number, sx: number, sy: number): View {
  const scale = clampScale(view.scale * factor);
  const dx = sx - viewport.width / 2;
  const dy = sy - viewport.height / 2;
  // World point under the cursor before and after must agree.
  const wx = view.cx + dx / view.scale;
  const wy = view.cy - dy / view.scale;
  return { cx: wx - dx / scale, cy: wy + dy / scale, scale };
}

/** Move the picture by (dx, dy) CSS pixels, as a drag does. */
export function panBy(view: View, dx: number, dy: number): View {
  return { cx: view.cx - dx / view.scale, cy: view.cy + dy / view.scale, scale: view.scale };
}

/** Affine map world → device pixels, as [a, d, e, f]: sx = a·x + e, sy = d·y + f (d < 0). */
export function deviceTransform(view: View, viewport: Viewport): [number, number, number, number] {
  const k = view.scale * viewport.dpr;
  return [k, -k, (viewport.width * viewport.dpr) / 2 - view.cx * k, (viewport.height * viewport.dpr) / 2 + view.cy * k];
}

export function sameView(a: View, b: View): boolean {
  return a.cx === b.cx && a.cy === b.cy && a.scale === b.scale;
}

/** Where world point (x, y) shows, in CSS pixels from the viewport's top left. */
export function worldToScreen(view: View, viewport: Viewport, x: number, y: number): { x: number; y: number } {
  return { x: (x - view.cx) * view.scale + viewport.width / 2, y: viewport.height / 2 - (y - view.cy) * view.scale };
}

/** The world point under CSS pixel (sx, sy): worldToScreen's inverse. */
export function screenToWorld(view: View, viewport: Viewport, sx: number, sy: number): { x: number; y: number } {
  return { x: view.cx + (sx - viewport.width / 2) / view.scale, y: view.cy - (sy - viewport.height / 2) / view.scale };
}
