// A drag in edit mode changes only the two segments next to the dragged via point (and where
// the random points fall). Repainting the whole curve at device resolution every pointer move is
// what a software rasterizer cannot afford, so for the length of a drag the cached layers hold
// what does not move (drawn once, when the drag starts) and the moving layer gets the rest:
// the two live segments, the dragged point with its handles, and the random points.

import type { DisplayOptions } from "../scene/options.ts";
import type { Scene, ScenePolyline } from "../scene/scene.ts";
import { drawHandles, type EditOverlay, type LiveEdit } from "./handles.ts";
import { drawViaPoints, ROUND_DOTS, strokeRange } from "./marks.ts";
import type { MarkStyle } from "./markStyle.ts";
import type { Surface } from "./layer.ts";
import type { Theme } from "../colour/theme.ts";
import { growBox, traceDots, type DirtyBox } from "./polylinePath.ts";

type Range = readonly [number, number];

/**
 * Polyline index ranges (inclusive) of the segments that move when via point `index` does
 * (segments index − 1 and index, around the lap), and of the ones that stay.
 */
export function liveRanges(line: ScenePolyline, n: number, index: number): { live: Range[]; still: Range[] } {
  const start = line.segmentStart;
  const end = line.count - 1;
  if (n <= 2) return { live: [[0, end]], still: [] };
  const keep = (ranges: Range[]) => ranges.filter(([from, to]) => to > from);
  if (index === 0) {
    return {
      live: keep([
        [start[n - 1], end],
        [0, start[1]],
      ]),
      still: keep([[start[1], start[n - 1]]]),
    };
  }
  return {
    live: keep([[start[index - 1], start[index + 1]]]),
    still: keep([
      [0, start[index - 1]],
      [start[index + 1], end],
    ]),
  };
}

/** The curve's still part, for the curve layer at the start of a drag. */
export function strokeStill(
  s: Surface,
  scene: Scene,
  line: ScenePolyline,
  live: LiveEdit,
  options: DisplayOptions,
  theme: Theme,
): void {
  for (const [from, to] of liveRanges(line, scene.contour.viaPointCount, live.index).still) {
    strokeRange(s, scene, line, from, to, options, theme, theme.curve);
  }
}

/** The still marks: the via points but the dragged one (the via box is the caller's). */
export function drawStillViaPoints(
  s: Surface,
  scene: Scene,
  live: LiveEdit,
  options: DisplayOptions,
  theme: Theme,
  style: MarkStyle,
): void {
  drawViaPoints(s, scene, options, theme, style, 0, live.index);
  drawViaPoints(s, scene, options, theme, style, live.index + 1, scene.contour.viaPointCount);
}

/** Grows `box` to cover every (x, y) pair of `xy`, in device pixels, padded. */
function coverPoints(box: DirtyBox, xy: Float64Array, s: Surface, pad: number): void {
  const [a, d, e, f] = s.toDevice;
  for (let k = 0; k < xy.length; k += 2) growBox(box, a * xy[k] + e, d * xy[k + 1] + f, pad);
}

/** What moves in a drag, on the moving layer; `box` grows to cover it (it is cleared next frame). */
export function drawLiveParts(
  s: Surface,
  scene: Scene,
  line: ScenePolyline,
  edit: EditOverlay,
  live: LiveEdit,
  options: DisplayOptions,
  theme: Theme,
  style: MarkStyle,
  box: DirtyBox,
): void {
  const { ctx, dpr } = s;
  for (const [from, to] of liveRanges(line, scene.contour.viaPointCount, live.index).live) {
    strokeRange(s, scene, line, from, to, options, theme, theme.curve, box);
  }
  const pad = (options.lineWidth + 4) * dpr;
  if (box[0] <= box[2]) {
    box[0] -= pad;
    box[1] -= pad;
    box[2] += pad;
    box[3] += pad;
  }
  if (options.viaPoints) drawViaPoints(s, scene, options, theme, style, live.index, live.index + 1);
  const via = scene.via.subarray(2 * live.index, 2 * live.index + 2);
  // The point, its number and its handles' labels reach this far from it.
  coverPoints(box, via, s, 60 * dpr);
  if (options.randomPoints) {
    const dots = scene.random;
    const round = dots.length / 2 <= ROUND_DOTS;
    const radius = (round ? style.dotRadius : 1.25) * dpr;
    ctx.save();
    ctx.globalAlpha = style.dotAlpha;
    ctx.beginPath();
    traceDots(ctx, dots, s.toDevice, s.width, s.height, radius, round);
    ctx.fillStyle = theme.randomPoint;
    ctx.fill();
    ctx.restore();
    coverPoints(box, dots, s, radius + 2 * dpr);
  }
  drawHandles(s, scene, edit, theme);
  const [a, d, e, f] = s.toDevice;
  const point = scene.contour.viaPoints[live.index];
  for (const [vx, vy, k] of [
    [point.vx, point.vy, edit.velocityScale],
    [point.ax, point.ay, edit.accelerationScale],
  ] as const) {
    growBox(box, a * (point.x + vx * k) + e, d * (point.y + vy * k) + f, 60 * dpr);
  }
}

/** Edit mode's painter step (painter.ts's PainterSteps): the handles and a drag's live and still parts. */
export const EDIT_STEPS = {
  handles: drawHandles,
  liveParts: drawLiveParts,
  stillViaPoints: drawStillViaPoints,
  strokeStill,
} as const;
