// A track on the canvas: the road between its two edges, the edges (in the error colour where a
// condition fails: trackScene.ts's failing samples, or all of both edges), and the start/finish
// line across the road at the start pose, chequered when it is large enough to see, with a
// small mark pointing the way the loop runs. World to device in doubles, as polylinePath.ts does.

import type { Theme } from "../colour/theme.ts";
import { trackColours } from "../colour/trackColours.ts";
import type { SceneTrack } from "../scene/trackScene.ts";
import type { Ctx2D, Surface } from "./layer.ts";

/** One edge's closed loop added to the path, only the pieces whose error flag is `bad`. */
function traceEdge(s: Surface, xy: Float64Array, track: SceneTrack, bad: boolean | null): void {
  const { ctx, toDevice } = s;
  const [a, d, e, f] = toDevice;
  const n = track.edges.count;
  const fail = track.failing;
  let down = false;
  for (let k = 0; k < n; k++) {
    const j = k + 1 === n ? 0 : k + 1;
    const isBad = track.whole || fail[k] === 1 || fail[j] === 1;
    if (bad !== null && isBad !== bad) {
      down = false;
      continue;
    }
    if (!down) ctx.moveTo(a * xy[2 * k] + e, d * xy[2 * k + 1] + f);
    ctx.lineTo(a * xy[2 * j] + e, d * xy[2 * j + 1] + f);
    down = true;
  }
}

/** The road and both edges, under the centre line. `lineWidth`: the curve's, in CSS pixels. */
export function drawTrackEdges(s: Surface, track: SceneTrack, theme: Theme, lineWidth: number): void {
  const { ctx, dpr } = s;
  const colours = trackColours(theme);
  const { left, right } = track.edges;
  ctx.save();
  ctx.beginPath();
  traceEdge(s, left, track, null);
  ctx.closePath();
  traceEdge(s, right, track, null);
  ctx.closePath();
  ctx.fillStyle = colours.road;
  ctx.fill("evenodd");
  ctx.lineJoin = "round";
  ctx.lineCap = "round";
  for (const bad of [false, true]) {
    ctx.beginPath();
    traceEdge(s, left, track, bad);
    traceEdge(s, right, track, bad);
    ctx.strokeStyle = bad ? colours.error : colours.edge;
    ctx.lineWidth = Math.max(1, (bad ? 2 : 1) * lineWidth) * dpr;
    ctx.stroke();
  }
  ctx.restore();
}

/** Chequers across the road: at most this many along the line (fewer on a narrow road), two rows deep. */
const CHEQUERS = 8;
/** The smallest chequer worth drawing, in device pixels per dpr. */
const MIN_CELL_PX = 3;

/** The start/finish line across the road at the start pose, over the centre line. */
export function drawStartLine(s: Surface, track: SceneTrack, theme: Theme): void {
  const start = track.start;
  if (start === null) return;
  const { ctx, toDevice, dpr } = s;
  const colours = trackColours(theme);
  const [a, d, e, f] = toDevice;
  // Device directions: along the heading (u) and across the road (v, the left normal).
  const half = 0.5 * track.width;
  const cx = a * start.x + e;
  const cy = d * start.y + f;
  const ux = a * start.dx;
  const uy = d * start.dy;
  const scale = Math.sqrt(ux * ux + uy * uy); // device pixels per world unit
  const tx = ux / scale;
  const ty = uy / scale;
  const nx = (a * -start.dy) / scale;
  const ny = (d * start.dx) / scale;
  const across = half * scale;
  const count = Math.max(2, Math.min(CHEQUERS, 2 * Math.floor(across / (MIN_CELL_PX * dpr))));
  const cell = (2 * across) / count;
  ctx.save();
  if (cell >= 2 * dpr) {
    for (let i = 0; i < count; i++) {
      for (let row = 0; row < 2; row++) {
        ctx.fillStyle = (i + row) % 2 === 0 ? colours.chequerDark : colours.chequerLight;
        quad(ctx, cx, cy, nx, ny, tx, ty, -across + i * cell, (row - 1) * cell, cell, cell);
      }
    }
    ctx.strokeStyle = colours.chequerDark;
    ctx.lineWidth = dpr;
    ctx.beginPath();
    outline(ctx, cx, cy, nx, ny, tx, ty, -across, -cell, 2 * across, 2 * cell);
    ctx.stroke();
  } else {
    ctx.strokeStyle = theme.text;
    ctx.lineWidth = 2 * dpr;
    ctx.beginPath();
    ctx.moveTo(cx - nx * across, cy - ny * across);
    ctx.lineTo(cx + nx * across, cy + ny * across);
    ctx.stroke();
  }
  // The way the loop runs: a small triangle just past the line, on the centre line.
  const size = Math.max(6 * dpr, Math.min(across * 0.5, 14 * dpr));
  const bx = cx + tx * (Math.max(cell, 2 * dpr) + 2 * dpr);
  const by = cy + ty * (Math.max(cell, 2 * dpr) + 2 * dpr);
  ctx.fillStyle = theme.text;
  ctx.beginPath();
  ctx.moveTo(bx + tx * size, by + ty * size);
  ctx.lineTo(bx + nx * size * 0.5, by + ny * size * 0.5);
  ctx.lineTo(bx - nx * size * 0.5, by - ny * size * 0.5);
  ctx.closePath();
  ctx.fill();
  ctx.restore();
}

/** The rectangle [p, p + w] across × [q, q + h] along, from (cx, cy), as a path. */
function outline(
  ctx: Ctx2D,
  cx: number,
  cy: number,
  nx: number,
  ny: number,
  tx: number,
  ty: number,
  p: number,
  q: number,
  w: number,
  h: number,
): void {
  const x0 = cx + nx * p + tx * q;
  const y0 = cy + ny * p + ty * q;
  ctx.moveTo(x0, y0);
  ctx.lineTo(x0 + nx * w, y0 + ny * w);
  ctx.lineTo(x0 + nx * w + tx * h, y0 + ny * w + ty * h);
  ctx.lineTo(x0 + tx * h, y0 + ty * h);
  ctx.closePath();
}

function quad(
  ctx: Ctx2D,
  cx: number,
  cy: number,
  nx: number,
  ny: number,
  tx: number,
  ty: number,
  p: number,
  q: number,
  w: number,
  h: number,
): void {
  ctx.beginPath();
  outline(ctx, cx, cy, nx, ny, tx, ty, p, q, w, h);
  ctx.fill();
}

/** A track's painter step (painter.ts's PainterSteps): its edges under the curve, its start line over it. */
export const TRACK_STEPS = { edges: drawTrackEdges, startLine: drawStartLine } as const;
