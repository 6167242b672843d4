// The periodic maximal speed profile with the friction ellipse (grip=ellipse): in u = v², a
// forward pass at full throttle du/ds = 2·along·√(1 − (u|κ|/alat)²) and a backward one at full
// braking (adec), each cut by the ceiling U = min(vmax², alat/|κ|), and the profile their
// minimum. On the lateral limit the whole grip is lateral (a_long = 0), so a pass leaves the
// ceiling only where U stops falling: at each apex (a local minimum of U), and rides it down
// from where it meets it. The loop is cut at the breakpoints of boxPasses.ts (|κ| turns, stalls,
// U meets vmax²), between which U is monotone: a pass that meets U on a falling or flat stretch
// follows it to that stretch's end; on a rising one it cannot meet it (its slope is 0 there),
// so it is only clamped to it against rounding. Each pass starts at U's global minimum, which
// no pass can lower, and goes once round. The passes' ODE is ellipseOde.ts's; the crossings
// (pass meets U, forward meets backward) are roots found to the last bits by bracketRoot.

import { lengthAt } from "../arcLength/table.ts";
import type { ContourData } from "../contour/contourData.ts";
import { breakpoints, ceilingAt } from "./boxPasses.ts";
import { EllipseField, NODE_STRIDE, nodeAt, nodeValue, step, stepError, type StepResult } from "./ellipseOde.ts";
import { bracketRoot, SegmentShape } from "./geometry.ts";
import { show } from "../params/show.ts";
import { buildLateralPanels } from "./lateralPanels.ts";
import type { CheckedLimits } from "./limits.ts";
import { BRAKING, LATERAL, PANEL_STRIDE, SpanList, THROTTLE, TOP_SPEED, type Spans } from "./spans.ts";

/** A stretch of one pass in one segment: on the ceiling, or integrated (nodes ascending in w). */
interface Piece {
  ode: boolean;
  w0: number;
  w1: number;
  nodes: number[];
}

interface Interval {
  segment: number;
  w0: number;
  w1: number;
  u0: number;
  u1: number;
}

function addCeiling(pieces: Piece[], w0: number, w1: number): void {
  if (!(w1 > w0)) return;
  const last = pieces[pieces.length - 1];
  if (last !== undefined && !last.ode && (last.w1 === w0 || last.w0 === w1)) {
    last.w0 = Math.min(last.w0, w0);
    last.w1 = Math.max(last.w1, w1);
  } else pieces.push({ ode: false, w0, w1, nodes: [] });
}

/** An integrated piece from nodes in the pass's order (reversed for the backward pass). */
function addOde(pieces: Piece[], nodes: number[], direction: 1 | -1): void {
  const count = nodes.length / NODE_STRIDE;
  if (count < 2) return;
  let ordered = nodes;
  if (direction === -1) {
    ordered = [];
    for (let j = count - 1; j >= 0; j--) {
      for (let k = 0; k < NODE_STRIDE; k++) ordered.push(nodes[j * NODE_STRIDE + k]);
    }
  }
  pieces.push({ ode: true, w0: ordered[0], w1: ordered[ordered.length - NODE_STRIDE], nodes: ordered });
}

const result: StepResult = { u: 0, dT: 0, errU: 0, errT: 0 };

/** One pass round the loop from the start of interval k0: its pieces, per segment, in order of w. */
function runPass(
  shapes: SegmentShape[],
  intervals: Interval[],
  k0: number,
  limits: CheckedLimits,
  direction: 1 | -1,
): Piece[][] {
  const pieces: Piece[][] = shapes.map(() => []);
  const field = new EllipseField(shapes[0], direction === 1 ? limits.along : limits.adec, limits.alat, direction);
  const K = intervals.length;
  const r = result;
  let ode = true;
  let u = NaN;
  let T = 0;
  let h = 0;
  for (let q = 0; q < K; q++) {
    const iv = intervals[direction === 1 ? (k0 + q) % K : (k0 - 1 - q + 2 * K) % K];
    const shape = shapes[iv.segment];
    field.shape = shape;
    const wStart = direction === 1 ? iv.w0 : iv.w1;
    const wEnd = direction === 1 ? iv.w1 : iv.w0;
    const uStart = direction === 1 ? iv.u0 : iv.u1;
    const uEnd = direction === 1 ? iv.u1 : iv.u0;
    if (q === 0) u = uStart;
    // Rising by more than rounding: an end on U = vmax² found as a root may sit a hair below it.
    const rising = uEnd - uStart > 1e-12 * uEnd;
    if (!ode && !rising) {
      addCeiling(pieces[iv.segment], iv.w0, iv.w1);
      continue;
    }
    if (!ode) {
      ode = true;
      u = uStart;
    }
    const span = wEnd - wStart;
    if (!(Math.abs(h) > 0) || Math.abs(h) > Math.abs(span)) h = 0.125 * span;
    h = direction * Math.abs(h);
    const nodes: number[] = [];
    field.eval(wStart, u);
    nodes.push(wStart, u, field.du, T, field.dT);
    let w = wStart;
    let crossed = NaN;
    for (let guard = 0; w !== wEnd && guard < 100_000; guard++) {
      const last = Math.abs(wEnd - w) <= Math.abs(h);
      const hh = last ? wEnd - w : h;
      step(field, w, u, hh, r);
      const err = stepError(r, u);
      if (err > 1 && Math.abs(hh) > 1e-12 * Math.abs(span)) {
        h = hh * Math.max(0.1, 0.9 / Math.sqrt(Math.sqrt(err)));
        continue;
      }
      let w1 = last ? wEnd : w + hh;
      let u1 = r.u;
      let dT = r.dT;
      const cap = ceilingAt(shape, limits, w1);
      if (u1 > cap) {
        if (rising) u1 = cap;
        else {
          const g = (x: number) => {
            step(field, w, u, x - w, r);
            return r.u - ceilingAt(shape, limits, x);
          };
          const g0 = u - ceilingAt(shape, limits, w);
          const g1 = u1 - cap;
          crossed = direction === 1 ? bracketRoot(g, w, w1, g0, g1) : bracketRoot(g, w1, w, g1, g0);
          step(field, w, u, crossed - w, r);
          w1 = crossed;
          u1 = Math.min(r.u, ceilingAt(shape, limits, crossed));
          dT = r.dT;
        }
      }
      if (w1 !== w) {
        w = w1;
        u = u1 > 0 ? u1 : 0;
        T += dT;
        field.eval(w, u);
        nodes.push(w, u, field.du, T, field.dT);
      }
      if (!last) h = hh * Math.min(4, err > 0 ? 0.9 / Math.sqrt(Math.sqrt(err)) : 4);
      if (crossed === crossed) break;
    }
    // The steps ran out short of the interval's end (where along far exceeds the ceiling's slope
    // the square root in the speed equation is not smooth at the ceiling, and the step size
    // collapses): refused, since the piece beyond would be extrapolated into a wrong lap.
    if (w !== wEnd && crossed !== crossed) {
      throw new RangeError(
        `grip=ellipse could not integrate this loop's lap (segment ${iv.segment}, w = ${show(w)}: the steps became too small where along far exceeds what the curve's ceiling allows): use grip=box, or a smaller along`,
      );
    }
    addOde(pieces[iv.segment], nodes, direction);
    if (crossed === crossed) {
      ode = false;
      if (direction === 1) addCeiling(pieces[iv.segment], crossed, iv.w1);
      else addCeiling(pieces[iv.segment], iv.w0, crossed);
    }
  }
  for (const list of pieces) list.sort((a, b) => a.w0 - b.w0);
  return pieces;
}

/** The piece of a sorted list holding w (the first whose end is at or past it). */
function pieceAt(pieces: Piece[], w: number): Piece {
  for (const p of pieces) if (w <= p.w1) return p;
  return pieces[pieces.length - 1];
}

function pieceValue(p: Piece, shape: SegmentShape, limits: CheckedLimits, w: number): number {
  if (!p.ode) return ceilingAt(shape, limits, w);
  const count = p.nodes.length / NODE_STRIDE;
  return nodeValue(p.nodes, nodeAt(p.nodes, 0, count, w), w, 1);
}

function sortedUnique(values: number[]): number[] {
  const sorted = values.filter((w) => w >= 0 && w <= 1).sort((a, b) => a - b);
  return sorted.filter((w, i) => i === 0 || w > sorted[i - 1]);
}

/** The ellipse profile of the contour as spans (ODE spans carry nodes, lateral ones panels). */
export function ellipseSpans(data: ContourData, limits: CheckedLimits): Spans {
  const n = data.count;
  const table = data.arcLength;
  const L = table.length;
  const shapes: SegmentShape[] = [];
  const intervals: Interval[] = [];
  const noCones = { ...limits, along: Infinity, adec: Infinity };
  let k0 = 0;
  for (let i = 0; i < n; i++) {
    const shape = new SegmentShape();
    shape.load(data, i);
    shapes.push(shape);
    const points = breakpoints(shape, noCones);
    for (let j = 0; j + 1 < points.length; j++) {
      const u0 = ceilingAt(shape, limits, points[j]);
      if (intervals.length === 0 || u0 < intervals[k0].u0) k0 = intervals.length;
      intervals.push({ segment: i, w0: points[j], w1: points[j + 1], u0, u1: ceilingAt(shape, limits, points[j + 1]) });
    }
  }
  const forward = runPass(shapes, intervals, k0, limits, 1);
  const backward = runPass(shapes, intervals, k0, limits, -1);

  const list = new SpanList();
  let lapTime = 0;
  let otherLength = 0;
  for (let i = 0; i < n; i++) {
    const shape = shapes[i];
    const F = forward[i];
    const B = backward[i];
    const fv = (w: number) => pieceValue(pieceAt(F, w), shape, limits, w);
    const bv = (w: number) => pieceValue(pieceAt(B, w), shape, limits, w);
    const marks = [0, 1];
    for (const p of [...F, ...B]) {
      marks.push(p.w0, p.w1);
      for (let o = 0; o < p.nodes.length; o += NODE_STRIDE) marks.push(p.nodes[o]);
    }
    const ws = sortedUnique(marks);
    const diff = (w: number) => fv(w) - bv(w);
    const cuts: number[] = [];
    let da = diff(ws[0]);
    for (let j = 0; j + 1 < ws.length; j++) {
      const db = diff(ws[j + 1]);
      if (da < 0 !== db < 0 && da !== 0 && db !== 0) cuts.push(bracketRoot(diff, ws[j], ws[j + 1], da, db));
      da = db;
    }
    const all = sortedUnique([...ws, ...cuts]);
    const sOf = (w: number) => (i === n - 1 && w === 1 ? L : lengthAt(table, data.coef, i, w));
    // Elementary intervals grouped into spans: same side (forward or backward) and same piece.
    let j = 0;
    while (j + 1 < all.length) {
      const pick = (a: number, b: number) => {
        const m = 0.5 * (a + b);
        const forwardLower = fv(m) <= bv(m);
        return { forwardLower, piece: pieceAt(forwardLower ? F : B, m) };
      };
      const first = pick(all[j], all[j + 1]);
      let e = j + 1;
      while (e + 1 < all.length) {
        const next = pick(all[e], all[e + 1]);
        if (next.forwardLower !== first.forwardLower || next.piece !== first.piece) break;
        e++;
      }
      const wa = all[j];
      const wb = all[e];
      j = e;
      const sa = sOf(wa);
      const sb = sOf(wb);
      const piece = first.piece;
      if (!piece.ode) {
        const u0 = ceilingAt(shape, limits, wa);
        const u1 = ceilingAt(shape, limits, wb);
        const lateral = shape.absCurvature(0.5 * (wa + wb)) * limits.vmax * limits.vmax > limits.alat;
        if (lateral) {
          const before = list.panels.length;
          const dt = buildLateralPanels(shape, limits.alat, wa, wb, 0, sa, list.panels);
          list.push(LATERAL, i, wa, wb, sa, sb, u0, u1, dt, (list.panels.length - before) / PANEL_STRIDE);
          lapTime += dt;
          otherLength += sb - sa;
        } else list.push(TOP_SPEED, i, wa, wb, sa, sb, u0, u1, (sb - sa) / limits.vmax);
        continue;
      }
      // The piece's nodes inside (wa, wb), with the ends interpolated; times from wa.
      const nodes = piece.nodes;
      const count = nodes.length / NODE_STRIDE;
      const end = (w: number) => {
        const p = nodeAt(nodes, 0, count, w);
        const q = p + NODE_STRIDE;
        const h = nodes[q] - nodes[p];
        const x = h !== 0 ? (w - nodes[p]) / h : 0;
        // The derivatives of the Hermite cubic at w (so the end's node continues it).
        const dHermite = (which: number) => {
          const f0 = nodes[p + which];
          const d0 = nodes[p + which + 1];
          const f1 = nodes[q + which];
          const d1 = nodes[q + which + 1];
          if (h === 0) return d0;
          return ((6 * x * x - 6 * x) * (f0 - f1)) / h + (3 * x * x - 4 * x + 1) * d0 + (3 * x * x - 2 * x) * d1;
        };
        return [w, nodeValue(nodes, p, w, 1), dHermite(1), nodeValue(nodes, p, w, 3), dHermite(3)];
      };
      const startNode = end(wa);
      const endNode = end(wb);
      const t0 = startNode[3];
      const out = list.panels;
      const before = out.length;
      const put = (node: number[]) => out.push(node[0], node[1], node[2], node[3] - t0, node[4]);
      put(startNode);
      for (let o = 0; o < nodes.length; o += NODE_STRIDE) {
        if (nodes[o] > wa && nodes[o] < wb) put(nodes.slice(o, o + NODE_STRIDE));
      }
      put(endNode);
      const dt = endNode[3] - t0;
      const kind = first.forwardLower ? THROTTLE : BRAKING;
      list.push(
        kind,
        i,
        wa,
        wb,
        sa,
        sb,
        startNode[1],
        endNode[1],
        dt,
        (out.length - before) / NODE_STRIDE,
        NODE_STRIDE,
      );
      lapTime += dt;
      otherLength += sb - sa;
    }
  }
  return list.finish(lapTime + Math.max(0, L - otherLength) / limits.vmax);
}
