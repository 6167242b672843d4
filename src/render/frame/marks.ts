// The still parts of the picture: the via-point box, the whole curve, via points with their
// numbers, and the random points. Each kind of mark is one path, filled or stroked once, in the
// style the view's density allows (markStyle.ts: thinned when crowded).

import type { Surface } from "./layer.ts";
import type { DisplayOptions } from "../scene/options.ts";
import { FULL_MARKS, type MarkStyle } from "./markStyle.ts";
import type { Scene, ScenePolyline } from "../scene/scene.ts";
import type { Theme } from "../colour/theme.ts";
import { PixelSet, traceDots, tracePolyline, type DirtyBox } from "./polylinePath.ts";

/**
 * Polylines beyond this many points are a dense scribble at any zoom that shows them whole:
 * they are drawn as one-device-pixel hairlines, which a software rasterizer fills many times
 * faster than wide strokes.
 */
const DENSE_POINTS = 150_000;
/** Points per stroke() call: rasterizing one huge self-crossing path costs far more than its pieces. */
const CHUNK = 4096;

function strokeChunks(s: Surface, xy: Float64Array, from: number, to: number, box?: DirtyBox): void {
  const { ctx } = s;
  for (let a = from; a < to; a += CHUNK) {
    ctx.beginPath();
    tracePolyline(ctx, xy, a, Math.min(to, a + CHUNK), s.toDevice, s.width, s.height, box);
    ctx.stroke();
  }
}

/**
 * Strokes polyline points from..to, one colour after the other (by quantity, by segment, or
 * `colour`); `box` grows to cover them.
 */
export function strokeRange(
  s: Surface,
  scene: Scene,
  line: ScenePolyline,
  from: number,
  to: number,
  options: DisplayOptions,
  theme: Theme,
  colour: string,
  box?: DirtyBox,
): void {
  const { ctx } = s;
  ctx.lineWidth = line.count > DENSE_POINTS ? 1 : options.lineWidth * s.dpr;
  ctx.lineJoin = "round";
  ctx.lineCap = "round";
  if (options.colourBy !== "none" && s.colour !== undefined) {
    s.colour.stroke(s, scene, line, from, to, options.colourBy, box);
    return;
  }
  if (!options.colourSegments) {
    ctx.strokeStyle = colour;
    strokeChunks(s, line.xy, from, to, box);
    return;
  }
  const n = scene.contour.viaPointCount;
  const T = scene.contour.stepSize;
  const first = Math.min(n - 1, Math.floor(line.t[from] / T));
  const last = Math.min(n - 1, Math.floor(line.t[Math.max(from, to - 1)] / T));
  const colours = theme.segmentColours;
  for (let c = 0; c < colours.length; c++) {
    ctx.strokeStyle = colours[c];
    ctx.beginPath();
    for (
      let i = first + ((c - (first % colours.length) + colours.length) % colours.length);
      i <= last;
      i += colours.length
    ) {
      tracePolyline(
        ctx,
        line.xy,
        Math.max(from, line.segmentStart[i]),
        Math.min(to, line.segmentStart[i + 1]),
        s.toDevice,
        s.width,
        s.height,
        box,
      );
    }
    ctx.stroke();
  }
}

export function drawViaBox(s: Surface, scene: Scene, theme: Theme): void {
  const p = scene.generated.params;
  const [a, d, e, f] = s.toDevice;
  const { ctx } = s;
  ctx.save();
  ctx.strokeStyle = theme.viaBox;
  ctx.lineWidth = s.dpr;
  ctx.setLineDash([4 * s.dpr, 4 * s.dpr]);
  const x0 = a * p.minX + e,
    x1 = a * p.maxX + e;
  const y0 = d * p.maxY + f,
    y1 = d * p.minY + f;
  ctx.strokeRect(x0, y0, Math.max(x1 - x0, 1), Math.max(y1 - y0, 1));
  ctx.restore();
}

/** Via points from..to − 1 (all by default) with their numbers, in `style`. */
export function drawViaPoints(
  s: Surface,
  scene: Scene,
  options: DisplayOptions,
  theme: Theme,
  style: MarkStyle = FULL_MARKS,
  from = 0,
  to = scene.contour.viaPointCount,
): void {
  const { ctx, dpr } = s;
  ctx.save();
  ctx.globalAlpha = style.viaAlpha;
  ctx.beginPath();
  const via = scene.via.subarray(2 * from, 2 * to);
  // Small marks as squares: 10 000 arcs cost far more to fill, and at 1–3 px look the same.
  traceDots(ctx, via, s.toDevice, s.width, s.height, style.viaRadius * dpr, style.viaRings);
  if (!style.viaRings) {
    ctx.fillStyle = theme.viaPoint;
    ctx.fill();
  } else {
    ctx.fillStyle = theme.background;
    ctx.fill();
    ctx.strokeStyle = theme.viaPoint;
    ctx.lineWidth = 1.5 * dpr;
    ctx.stroke();
  }
  ctx.restore();
  if (!options.viaNumbers || !style.labels) return;
  const [a, d, e, f] = s.toDevice;
  ctx.fillStyle = theme.viaLabel;
  ctx.font = `${11 * dpr}px system-ui, sans-serif`;
  ctx.textBaseline = "bottom";
  for (let i = from; i < to; i++) {
    const x = a * scene.via[2 * i] + e;
    const y = d * scene.via[2 * i + 1] + f;
    if (x < -20 || y < -20 || x > s.width + 20 || y > s.height + 20) continue;
    ctx.fillText(String(i), x + 5 * dpr, y - 4 * dpr);
  }
}

/** Up to this many random points are round; more are one-pixel squares, one per pixel. */
export const ROUND_DOTS = 5000;

/** Pixels taken by the squares of a large sample (drawing is synchronous: one set serves all). */
const taken = new PixelSet();

/** Random points as the seed's figure draws them (red dots); the naive sample beside them. */
export function drawSamples(
  s: Surface,
  scene: Scene,
  options: DisplayOptions,
  theme: Theme,
  style: MarkStyle = FULL_MARKS,
): void {
  const { ctx, dpr } = s;
  const dots = (xy: Float64Array, colour: string, scale: number) => {
    const count = xy.length / 2;
    const round = count <= ROUND_DOTS;
    ctx.save();
    ctx.globalAlpha = style.dotAlpha; // one fill: overlapping dots do not add up
    ctx.beginPath();
    traceDots(
      ctx,
      xy,
      s.toDevice,
      s.width,
      s.height,
      (round ? style.dotRadius * scale : 1.25) * dpr,
      round,
      round ? undefined : taken,
    );
    ctx.fillStyle = colour;
    ctx.fill();
    ctx.restore();
  };
  if (options.naivePoints) dots(scene.naive(), theme.naivePoint, 0.8);
  if (options.randomPoints) dots(scene.random, theme.randomPoint, 1);
}
