// The periodic maximal speed profile with box grip, exactly: in u = v² it is the pointwise
// minimum of the ceiling U(s) = min(vmax², alat/|κ(s)|) and of the cones rising from it, forward
// U(s') + 2·along·(s − s') and backward U(s') + 2·adec·(s' − s), over every s' of the loop (once
// round: a second lap only adds 2aL). Each segment is cut at its breakpoints: its ends, its
// stalls, where |κ| turns, where the ceiling switches between vmax² and alat/|κ|, and where the
// ceiling's slope equals +2·along or −2·adec (geometry.ts: polynomial roots). Between two
// breakpoints g = U − 2·along·s and h = U + 2·adec·s are monotone, so the best forward cone over
// all s' before s is decided at breakpoints alone: a running minimum of g (prefix and suffix,
// for the wrap), and the same for h backward. On each piece the profile is then the least of
// three monotone-apart functions (U, one rising line, one falling line): at most three cuts,
// each the root of a monotone function, found to the last bits by bracketRoot.

import type { ArcLengthTable } from "../arcLength/table.ts";
import { lengthAt } from "../arcLength/table.ts";
import type { ContourData } from "../contour/contourData.ts";
import { bracketRoot, SegmentShape } from "./geometry.ts";
import { buildLateralPanels } from "./lateralPanels.ts";
import type { CheckedLimits } from "./limits.ts";
import { BRAKING, LATERAL, PANEL_STRIDE, SpanList, THROTTLE, TOP_SPEED, type Spans } from "./spans.ts";

/** The ceiling u at w of the loaded shape: 0 at a stall, vmax² where alat/|κ| is above it. */
export function ceilingAt(shape: SegmentShape, limits: CheckedLimits, w: number): number {
  const vmax2 = limits.vmax * limits.vmax;
  if (shape.isStall(w)) return 0;
  if (!(limits.alat < Infinity)) return vmax2;
  const k = shape.absCurvature(w);
  const lateral = limits.alat / k;
  return lateral < vmax2 ? lateral : vmax2;
}

/** The ceiling just inside a piece from its end w at a stall, toward its other end: its limit there. */
function ceilingNear(shape: SegmentShape, limits: CheckedLimits, w: number, toward: number): number {
  for (const f of [1e-6, 1e-4, 1e-2]) {
    const x = w + f * (toward - w);
    if (!shape.isStall(x)) return ceilingAt(shape, limits, x);
  }
  return 0;
}

function sortedUnique(values: number[]): number[] {
  const sorted = values.filter((w) => w >= 0 && w <= 1).sort((a, b) => a - b);
  return sorted.filter((w, i) => i === 0 || w > sorted[i - 1]);
}

/** The breakpoints of the loaded segment, ascending, 0 and 1 included (the ellipse's passes share them). */
export function breakpoints(shape: SegmentShape, limits: CheckedLimits): number[] {
  const { alat, along, adec, vmax } = limits;
  const points = [0, 1, ...shape.stalls()];
  if (alat < Infinity) {
    const turns = sortedUnique([...points, ...shape.curvatureTurns()]);
    points.push(...turns);
    // |κ| = alat/vmax² on each stretch where |κ| is monotone: at most one crossing each.
    const k0 = alat / (vmax * vmax);
    const f = (w: number) => shape.absCurvature(w) - k0;
    const crossings: number[] = [];
    for (let j = 0; j + 1 < turns.length; j++) {
      const fa = f(turns[j]);
      const fb = f(turns[j + 1]);
      if (fa < 0 !== fb < 0 && fa !== 0 && fb !== 0) crossings.push(bracketRoot(f, turns[j], turns[j + 1], fa, fb));
    }
    points.push(...crossings);
    if (along < Infinity || adec < Infinity) {
      // The ceiling's slope matters only where the ceiling is alat/|κ| (|κ| > k0): where it is
      // vmax², it is flat. Between the turns and the crossings |κ| − k0 keeps its sign, so the
      // slope roots are searched only in the stretches whose middle is above k0 (a stall counts).
      const cuts = sortedUnique([...turns, ...crossings]);
      const lateral: number[] = [];
      for (let j = 0; j + 1 < cuts.length; j++) {
        if (!(f(0.5 * (cuts[j] + cuts[j + 1])) <= 0)) lateral.push(cuts[j], cuts[j + 1]);
      }
      if (lateral.length > 0) points.push(...shape.slopeRoots(alat, along, adec, lateral));
    }
  }
  return sortedUnique(points);
}

interface Node {
  segment: number;
  w: number;
  s: number;
  u: number;
}

/** The box profile of the contour as spans, with their lateral panels and times. */
export function boxSpans(data: ContourData, limits: CheckedLimits): Spans {
  const n = data.count;
  const table: ArcLengthTable = data.arcLength;
  const L = table.length;
  const shape = new SegmentShape();
  const nodes: Node[] = [];
  const cuts: number[][] = [];
  for (let i = 0; i < n; i++) {
    shape.load(data, i);
    const points = breakpoints(shape, limits);
    cuts.push(points);
    for (const w of points) {
      const s = i === n - 1 && w === 1 ? L : lengthAt(table, data.coef, i, w);
      nodes.push({ segment: i, w, s, u: ceilingAt(shape, limits, w) });
    }
  }
  const m = nodes.length;
  const a2 = 2 * limits.along;
  const b2 = 2 * limits.adec;
  // Forward: IF[j] = least g over nodes up to j this lap, or after j the lap before (+2aL).
  const IF = new Float64Array(m).fill(Infinity);
  const IB = new Float64Array(m).fill(Infinity);
  if (a2 < Infinity) {
    const g = nodes.map((p) => p.u - a2 * p.s);
    let suffix = Infinity;
    const after = new Float64Array(m);
    for (let j = m - 1; j >= 0; j--) {
      after[j] = suffix;
      suffix = Math.min(suffix, g[j]);
    }
    let prefix = Infinity;
    for (let j = 0; j < m; j++) {
      prefix = Math.min(prefix, g[j]);
      IF[j] = Math.min(prefix, after[j] + a2 * L);
    }
  }
  if (b2 < Infinity) {
    const h = nodes.map((p) => p.u + b2 * p.s);
    let prefix = Infinity;
    const before = new Float64Array(m);
    for (let j = 0; j < m; j++) {
      before[j] = prefix;
      prefix = Math.min(prefix, h[j]);
    }
    let suffix = Infinity;
    for (let j = m - 1; j >= 0; j--) {
      suffix = Math.min(suffix, h[j]);
      IB[j] = Math.min(suffix, before[j] + b2 * L);
    }
  }

  const list = new SpanList();
  let lapTime = 0;
  let otherLength = 0;
  let node = 0;
  for (let i = 0; i < n; i++) {
    shape.load(data, i);
    const points = cuts[i];
    const sOf = (w: number) => lengthAt(table, data.coef, i, w);
    for (let j = 0; j + 1 < points.length; j++, node++) {
      const p = nodes[node];
      const q = nodes[node + 1];
      if (!(q.w > p.w)) continue;
      const iF = IF[node];
      const iB = IB[node + 1];
      const A = (s: number) => (a2 < Infinity ? iF + a2 * s : Infinity);
      const B = (s: number) => (b2 < Infinity ? iB - b2 * s : Infinity);
      const U = (w: number) => ceilingAt(shape, limits, w);
      // At a stall the ceiling is 0 at one point only (its cones count, through IF and IB); inside
      // the piece it is its limit there, which on a straight stretch is not 0 (a jump).
      const pu = p.u > 0 ? p.u : ceilingNear(shape, limits, p.w, q.w);
      const qu = q.u > 0 ? q.u : ceilingNear(shape, limits, q.w, p.w);
      const inside: number[] = [];
      const cut = (f: (w: number) => number, fa: number, fb: number) => {
        if (Number.isFinite(fa) && Number.isFinite(fb) && fa < 0 !== fb < 0 && fa !== 0 && fb !== 0) {
          inside.push(bracketRoot(f, p.w, q.w, fa, fb));
        }
      };
      cut((w) => U(w) - A(sOf(w)), pu - A(p.s), qu - A(q.s));
      cut((w) => U(w) - B(sOf(w)), pu - B(p.s), qu - B(q.s));
      cut((w) => A(sOf(w)) - B(sOf(w)), A(p.s) - B(p.s), A(q.s) - B(q.s));
      const ws = sortedUnique([p.w, q.w, ...inside.filter((w) => w > p.w && w < q.w)]);
      const ss = ws.map((w, k) => (k === 0 ? p.s : k === ws.length - 1 ? q.s : sOf(w)));
      const ceilingKind =
        shape.absCurvature(0.5 * (p.w + q.w)) * limits.vmax * limits.vmax > limits.alat ? LATERAL : TOP_SPEED;
      const us = ws.map((w, k) => (k === 0 ? pu : k === ws.length - 1 ? qu : U(w)));
      for (let k = 0; k + 1 < ws.length; k++) {
        const w0 = ws[k];
        const w1 = ws[k + 1];
        const s0 = ss[k];
        const s1 = ss[k + 1];
        // No difference of U, A and B changes sign inside a piece (its ends are the cuts), so the
        // sum of a difference at both ends has the sign it has throughout.
        const aU = A(s0) - us[k] + (A(s1) - us[k + 1]);
        const bU = B(s0) - us[k] + (B(s1) - us[k + 1]);
        const aB = A(s0) - B(s0) + (A(s1) - B(s1));
        let kind = ceilingKind;
        let u0 = us[k];
        let u1 = us[k + 1];
        if (aU < 0 && !(aB > 0)) {
          kind = THROTTLE;
          u0 = Math.max(0, A(s0));
          u1 = Math.max(0, A(s1));
        } else if (bU < 0 && aB > 0) {
          kind = BRAKING;
          u0 = Math.max(0, B(s0));
          u1 = Math.max(0, B(s1));
        }
        if (kind === LATERAL) {
          const before = list.panels.length;
          const dt = buildLateralPanels(shape, limits.alat, w0, w1, 0, s0, list.panels);
          list.push(kind, i, w0, w1, s0, s1, u0, u1, dt, (list.panels.length - before) / PANEL_STRIDE);
          lapTime += dt;
          otherLength += s1 - s0;
        } else if (kind === TOP_SPEED) {
          list.push(kind, i, w0, w1, s0, s1, u0, u1, (s1 - s0) / limits.vmax);
        } else {
          // ∫ ds/√(u0 + 2a(s − s0)) = 2Δs/(v0 + v1): exact for a straight line in u.
          const v = Math.sqrt(u0) + Math.sqrt(u1);
          const dt = v > 0 ? (2 * (s1 - s0)) / v : 0;
          list.push(kind, i, w0, w1, s0, s1, u0, u1, dt);
          lapTime += dt;
          otherLength += s1 - s0;
        }
      }
    }
    node++;
  }
  // The top-speed stretches' time in one division of what the others leave of L: a lap with only
  // vmax takes L/vmax exactly.
  return list.finish(lapTime + Math.max(0, L - otherLength) / limits.vmax);
}
