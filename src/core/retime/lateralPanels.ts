// A lateral span's time and length as Chebyshev panels: on the lateral limit v = √(alat/|κ|),
// so dt/dw = |P'|/v = √(|C| / (alat·|P'|)) and ds/dw = |P'|, both smooth inside a span (|κ| is
// bounded below there, by alat/vmax²). Each panel is halved until both series' tails are below
// 1e-12 of their size (1e-9 once a panel is 2⁻¹⁰ of its span: rounding noise), so the integral from the span's start to any w in it is exact to about
// that; at a stall (|P'| = 0 at a span's end) dt/dw has a square-root cusp, and the halving
// there stops at 2⁻⁴⁰ of w, where what is left is far below 1e-13 of the lap.

import { CHEB_DEGREE, chebCoefficients, chebIntegral, chebNode, chebTail, chebValue } from "./chebyshev.ts";
import type { SegmentShape } from "./geometry.ts";
import { PANEL_STRIDE } from "./spans.ts";

const TAIL = 1e-12;
/** Below this depth a tail up to NOISY_TAIL is taken as rounding noise, not as unresolved. */
const NOISY_DEPTH = 10;
const NOISY_TAIL = 1e-9;
const MAX_DEPTH = 40;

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
  const stack: [number, number, number][] = [[w0, w1, 0]];
  while (stack.length > 0) {
    const [a, b, depth] = stack.pop()!;
    for (let k = 0; k <= CHEB_DEGREE; k++) {
      const w = chebNode(a, b, k);
      tValues[k] = lateralRate(shape, alat, w);
      const S = shape.speedSquared(w);
      sValues[k] = S > 0 ? Math.sqrt(S) : 0;
    }
    chebCoefficients(tValues, tSeries, 0);
    chebCoefficients(sValues, sSeries, 0);
    const m = 0.5 * (a + b);
    const tail = Math.max(chebTail(tSeries, 0), chebTail(sSeries, 0));
    // A panel 2⁻²⁴ of the span wide holds a cusp's last stretch: its error is ~(2⁻²⁴)^1.5 of it.
    const resolved = tail <= TAIL || (depth >= NOISY_DEPTH && tail <= NOISY_TAIL) || b - a <= 6e-8 * (w1 - w0);
    if (depth < MAX_DEPTH && m > a && m < b && !resolved) {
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
