// A lateral span's time and length as Chebyshev panels: on the lateral limit v = √(alat/|κ|),
// so dt/dw = |P'|/v = √(|C| / (alat·|P'|)) and ds/dw = |P'|, both smooth inside a span (|κ| is
// bounded below there, by alat/vmax²). Each panel is halved until both series' tails are below
// 1e-12 of their size (1e-9 once a panel is 2⁻¹⁰ of its span: rounding noise), so the integral from the span's start to any w in it is exact to about
// that; at a stall (|P'| = 0 at a span's end) dt/dw has a square-root cusp, and the halving
// there stops at 2⁻⁴⁰ of w, where what is left is far below 1e-13 of the lap.
// Near a stall C = x'y'' − y'x'' is a difference of products far larger than itself, so dt/dw
// carries rounding noise of up to ~1e-7 of its size (more, closer in): a panel whose tail is
// within a few times the rounding bound of its samples (rateNoise) is as resolved as it can
// be. Only a panel ending at a stall is halved down to the width floor (one chain of at most
// ~24 panels), and no span takes more than MAX_PANELS: the work is bounded for every loop.

import { horner } from "../math/polynomial.ts";
import { CHEB_DEGREE, chebCoefficients, chebIntegral, chebNode, chebTail, chebValue } from "./chebyshev.ts";
import type { SegmentShape } from "./geometry.ts";
import { PANEL_STRIDE } from "./spans.ts";

const TAIL = 1e-12;
/** Below this depth a tail up to NOISY_TAIL is taken as rounding noise, not as unresolved. */
const NOISY_DEPTH = 10;
const NOISY_TAIL = 1e-9;
const MAX_DEPTH = 40;
/** A span's panels at most (a smooth span takes tens; the bound only caps pathological input). */
const MAX_PANELS = 4096;
/** A tail within this many times the samples' rounding bound is noise, not unresolved. */
const NOISE_FACTOR = 4;
const EPS = Number.EPSILON;

const tValues = new Float64Array(CHEB_DEGREE + 1);
const sValues = new Float64Array(CHEB_DEGREE + 1);
const tSeries = new Float64Array(CHEB_DEGREE + 1);
const sSeries = new Float64Array(CHEB_DEGREE + 1);
const antiderivatives = new Float64Array(36);

/** dt/dw on the lateral limit at w (0 at a stall, where the cusp closes). */
export function lateralRate(shape: SegmentShape, alat: number, w: number): number {
  const S = shape.speedSquared(w);
  if (shape.isStall(w)) return 0;
  return Math.sqrt(Math.abs(shape.cross(w)) / (alat * Math.sqrt(S)));
}

/** |c_k| of each polynomial, for the rounding bounds of Horner's rule on w ∈ [0, 1]. */
interface AbsShape {
  x1: number[];
  y1: number[];
  x2: number[];
  y2: number[];
}

function absShape(shape: SegmentShape): AbsShape {
  const abs = (c: number[]) => c.map((v) => Math.abs(v));
  return { x1: abs(shape.x1), y1: abs(shape.y1), x2: abs(shape.x2), y2: abs(shape.y2) };
}

/**
 * A bound on the relative rounding error of lateralRate and of |P'| at w (not a stall): Horner's
 * error on P' and P'' is ≲ 2·degree·ε·Σ|c_k||w|^k, and C and S inherit it through their products.
 */
function rateNoise(shape: SegmentShape, abs: AbsShape, w: number): number {
  const ax1 = horner(abs.x1, 0, 4, w);
  const ay1 = horner(abs.y1, 0, 4, w);
  const ax2 = horner(abs.x2, 0, 3, w);
  const ay2 = horner(abs.y2, 0, 3, w);
  const S = shape.speedSquared(w);
  const C = Math.abs(shape.cross(w));
  const dS = 8 * EPS * 2 * (ax1 * ax1 + ay1 * ay1);
  const dC = 8 * EPS * 2 * (ax1 * ay2 + ay1 * ax2);
  const sNoise = dS / S;
  const cNoise = C > 0 ? dC / C : Infinity;
  return Math.max(0.5 * cNoise + 0.25 * sNoise, 0.5 * sNoise);
}

/**
 * Appends the panels of [w0, w1] to `panels`, times from t0 and lengths from s0.
 * @returns the time the span takes
 */
export function buildLateralPanels(
  shape: SegmentShape,
  alat: number,
  w0: number,
  w1: number,
  t0: number,
  s0: number,
  panels: number[],
): number {
  let t = t0;
  let s = s0;
  const abs = absShape(shape);
  const first = panels.length;
  const stack: [number, number, number][] = [[w0, w1, 0]];
  while (stack.length > 0) {
    const [a, b, depth] = stack.pop()!;
    let noise = 0;
    let stalled = true;
    for (let k = 0; k <= CHEB_DEGREE; k++) {
      const w = chebNode(a, b, k);
      tValues[k] = lateralRate(shape, alat, w);
      const S = shape.speedSquared(w);
      sValues[k] = S > 0 ? Math.sqrt(S) : 0;
      if (!shape.isStall(w)) {
        noise = Math.max(noise, rateNoise(shape, abs, w));
        stalled = false;
      }
    }
    chebCoefficients(tValues, tSeries, 0);
    chebCoefficients(sValues, sSeries, 0);
    const m = 0.5 * (a + b);
    const tail = Math.max(chebTail(tSeries, 0), chebTail(sSeries, 0));
    const atStall = shape.isStall(a) || shape.isStall(b);
    // A panel 2⁻²⁴ of the span wide holds a cusp's last stretch: its error is ~(2⁻²⁴)^1.5 of it.
    // Away from a stall, a tail at the samples' rounding noise is all that can be resolved; a
    // panel stalled throughout (|P'| below the stall's threshold) takes no time.
    const resolved =
      stalled ||
      tail <= TAIL ||
      (depth >= NOISY_DEPTH && tail <= NOISY_TAIL) ||
      (atStall ? b - a <= 6e-8 * (w1 - w0) : tail <= NOISE_FACTOR * noise);
    const room = (panels.length - first) / PANEL_STRIDE + stack.length + 2 <= MAX_PANELS;
    if (depth < MAX_DEPTH && m > a && m < b && !resolved && room) {
      // Right half first on the stack, so the left comes off first: panels stay in order of w.
      stack.push([m, b, depth + 1], [a, m, depth + 1]);
      continue;
    }
    const o = panels.length;
    for (let k = 0; k < PANEL_STRIDE; k++) panels.push(0);
    panels[o] = a;
    panels[o + 1] = b;
    panels[o + 2] = t;
    panels[o + 3] = s;
    const into = antiderivatives;
    const dt = chebIntegral(tSeries, 0, 0.5 * (b - a), into, 0);
    const ds = chebIntegral(sSeries, 0, 0.5 * (b - a), into, 18);
    for (let k = 0; k < 36; k++) panels[o + 4 + k] = into[k];
    t += dt;
    s += ds;
  }
  return t - t0;
}

/** The panel's time (which = 0) or length (which = 1) from its start to w ∈ [w0, w1]. */
export function panelIntegral(panels: Float64Array, o: number, w: number, which: 0 | 1): number {
  const a = panels[o];
  const b = panels[o + 1];
  const x = b > a ? (2 * w - a - b) / (b - a) : -1;
  return chebValue(panels, o + 4 + 18 * which, CHEB_DEGREE + 1, x < -1 ? -1 : x > 1 ? 1 : x);
}
