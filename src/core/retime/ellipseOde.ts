// The friction ellipse's passes as an ODE in a segment's normalised time w (ellipsePasses.ts
// walks them round the loop). With u = v², a_long = ½·du/ds and a_lat = u·κ, the ellipse
// (a_long/a)² + (u·κ/alat)² ≤ 1 bounds du/ds by 2a·√(1 − (u|κ|/alat)²), so a pass at full grip
// follows du/dw = ±2a·|P'|·√(1 − (u|κ|/alat)²), and its time dT/dw = |P'|/√u. Integrated by the
// Dormand–Prince 5(4) pair with step control (1e-11 of u and of each step's time), each
// accepted step a node (w, u, du/dw, T, dT/dw), read back between nodes by cubic Hermite
// interpolation (the nodes carry the derivatives), so values between them are as exact as
// the steps. Above the ceiling the square root's argument is taken as 0 (the pass is cut there).

import { horner } from "../math/polynomial.ts";
import type { SegmentShape } from "./geometry.ts";

/** Numbers a node: w, u, du/dw, T, dT/dw. */
export const NODE_STRIDE = 5;

const RTOL = 1e-11;

/** One pass's field: a > 0 the acceleration (forward) or braking (backward) limit. */
export class EllipseField {
  /** Set by eval(): du/dw (signed by the pass's direction) and dT/dw. */
  du = 0;
  dT = 0;

  constructor(
    public shape: SegmentShape,
    readonly a: number,
    readonly alat: number,
    /** +1: forward (u grows with w); −1: backward (u grows as w falls). */
    readonly direction: 1 | -1,
  ) {}

  eval(w: number, u: number): void {
    const shape = this.shape;
    const S = shape.speedSquared(w);
    if (shape.isStall(w)) {
      // At a stall |P'| ~ |P''|·δ and u ~ a·|P''|·δ²: dT/dw tends to √(|P''|/a).
      this.du = 0;
      this.dT = this.stallRate(w);
      return;
    }
    const speed = Math.sqrt(S);
    const k = Math.abs(shape.cross(w)) / (S * speed);
    const x = (u * k) / this.alat;
    const r = 1 - x * x;
    this.du = this.direction * 2 * this.a * speed * (r > 0 ? Math.sqrt(r) : 0);
    this.dT = u > 0 ? speed / Math.sqrt(u) : this.stallRate(w);
  }

  private stallRate(w: number): number {
    const ddx = horner(this.shape.x2, 0, 3, w);
    const ddy = horner(this.shape.y2, 0, 3, w);
    return Math.sqrt(Math.sqrt(ddx * ddx + ddy * ddy) / this.a);
  }
}

// Dormand–Prince 5(4): nodes, the stages' weights, the fifth-order weights and the error's.
const C = [0, 1 / 5, 3 / 10, 4 / 5, 8 / 9, 1, 1];
const A = [
  [],
  [1 / 5],
  [3 / 40, 9 / 40],
  [44 / 45, -56 / 15, 32 / 9],
  [19372 / 6561, -25360 / 2187, 64448 / 6561, -212 / 729],
  [9017 / 3168, -355 / 33, 46732 / 5247, 49 / 176, -5103 / 18656],
  [35 / 384, 0, 500 / 1113, 125 / 192, -2187 / 6784, 11 / 84],
];
const B = [35 / 384, 0, 500 / 1113, 125 / 192, -2187 / 6784, 11 / 84, 0];
const E = [71 / 57600, 0, -71 / 16695, 71 / 1920, -17253 / 339200, 22 / 525, -1 / 40];

const ku = new Float64Array(7);
const kt = new Float64Array(7);

/** One step's result, filled by step(). */
export interface StepResult {
  u: number;
  dT: number;
  errU: number;
  errT: number;
}

/** One Dormand–Prince step of signed size h from (w, u): the new u, the time taken, the errors. */
export function step(field: EllipseField, w: number, u: number, h: number, out: StepResult): void {
  for (let i = 0; i < 7; i++) {
    let ui = u;
    for (let j = 0; j < i; j++) ui += h * A[i][j] * ku[j];
    field.eval(w + C[i] * h, ui);
    ku[i] = field.du;
    kt[i] = field.dT;
  }
  let du = 0;
  let dT = 0;
  let eu = 0;
  let et = 0;
  for (let i = 0; i < 7; i++) {
    du += B[i] * ku[i];
    dT += B[i] * kt[i];
    eu += E[i] * ku[i];
    et += E[i] * kt[i];
  }
  out.u = u + h * du;
  out.dT = h * dT;
  out.errU = Math.abs(h * eu);
  out.errT = Math.abs(h * et);
}

/** How far a step's error is from what is allowed (≤ 1: accept). */
export function stepError(r: StepResult, u: number): number {
  const eu = r.errU / (RTOL * Math.max(Math.abs(u), Math.abs(r.u)) + 1e-300);
  const et = r.errT / (RTOL * Math.abs(r.dT) + 1e-300);
  return Math.max(eu, et);
}

/** Cubic Hermite on [w0, w1] through (f0, d0) and (f1, d1), at w. */
export function hermite(w0: number, w1: number, f0: number, d0: number, f1: number, d1: number, w: number): number {
  const h = w1 - w0;
  if (!(h !== 0)) return f0;
  const x = (w - w0) / h;
  const x2 = x * x;
  const x3 = x2 * x;
  return (2 * x3 - 3 * x2 + 1) * f0 + (x3 - 2 * x2 + x) * h * d0 + (-2 * x3 + 3 * x2) * f1 + (x3 - x2) * h * d1;
}

/** The node interval of w among count nodes at offset o (ascending w): the left node's offset. */
export function nodeAt(nodes: ArrayLike<number>, o: number, count: number, w: number): number {
  let lo = 0;
  let hi = count - 2;
  if (hi < 0) return o;
  while (lo < hi) {
    const mid = (lo + hi + 1) >> 1;
    if (nodes[o + mid * NODE_STRIDE] <= w) lo = mid;
    else hi = mid - 1;
  }
  return o + lo * NODE_STRIDE;
}

/** u (which = 1) or T (which = 3) at w between the node at offset p and the next. */
export function nodeValue(nodes: ArrayLike<number>, p: number, w: number, which: 1 | 3): number {
  const q = p + NODE_STRIDE;
  return hermite(nodes[p], nodes[q], nodes[p + which], nodes[p + which + 1], nodes[q + which], nodes[q + which + 1], w);
}
