// What a retimed row needs of the curve at (segment, w), by Horner's rule in w as segments.ts
// and derivatives.ts evaluate it: the point, the unit tangent, the signed curvature, and the
// lateral limit's speed and its slope along s (the a_long of a lateral stretch).

import { quinticThirdDerivative } from "../contour/derivatives.ts";
import { quintic, quinticSecondDerivative, quinticSlope, SEGMENT_STRIDE } from "../spline/segments.ts";

/** Filled by at(): the row's geometry. */
export class RowGeometry {
  x = 0;
  y = 0;
  /** The unit tangent (at a stall, the direction the curve leaves it: P''/|P''|). */
  tx = 1;
  ty = 0;
  /** Signed curvature; NaN at a stall. */
  curvature = NaN;
  /** ½·d(alat/|κ|)/ds per unit of alat: the lateral limit's a_long is alat times this. */
  lateralSlope = 0;
  stall = false;

  at(coef: Float64Array, segment: number, w: number): void {
    const o = segment * SEGMENT_STRIDE;
    this.x = quintic(coef, o, w);
    this.y = quintic(coef, o + 6, w);
    const dx = quinticSlope(coef, o, w);
    const dy = quinticSlope(coef, o + 6, w);
    const ddx = quinticSecondDerivative(coef, o, w);
    const ddy = quinticSecondDerivative(coef, o + 6, w);
    const S = dx * dx + dy * dy;
    const scale = Math.abs(ddx) + Math.abs(ddy) + Math.abs(coef[o + 1]) + Math.abs(coef[o + 7]);
    if (!(S > 1e-24 * scale * scale)) {
      const m = Math.sqrt(ddx * ddx + ddy * ddy);
      this.tx = m > 0 ? ddx / m : 1;
      this.ty = m > 0 ? ddy / m : 0;
      this.curvature = NaN;
      this.lateralSlope = 0;
      this.stall = true;
      return;
    }
    const speed = Math.sqrt(S);
    this.stall = false;
    this.tx = dx / speed;
    this.ty = dy / speed;
    const C = dx * ddy - dy * ddx;
    this.curvature = C / (S * speed);
    // ½·dU/ds = ½·alat·sgn(C)·Q/C² with Q = 1.5·S'·C − S·C' (geometry.ts), per unit of alat.
    const dS = 2 * (dx * ddx + dy * ddy);
    const dC = dx * quinticThirdDerivative(coef, o + 6, w) - dy * quinticThirdDerivative(coef, o, w);
    this.lateralSlope = C !== 0 ? (1.5 * dS * C - S * dC) / (2 * C * Math.abs(C)) : 0;
  }
}

/** dt/dw on the lateral limit alat at (segment, w): √(|C| / (alat·|P'|)); 0 at a stall. */
export function lateralRateAt(coef: Float64Array, segment: number, w: number, alat: number): number {
  const o = segment * SEGMENT_STRIDE;
  const dx = quinticSlope(coef, o, w);
  const dy = quinticSlope(coef, o + 6, w);
  const C = dx * quinticSecondDerivative(coef, o + 6, w) - dy * quinticSecondDerivative(coef, o, w);
  const S = dx * dx + dy * dy;
  return S > 0 ? Math.sqrt(Math.abs(C) / (alat * Math.sqrt(S))) : 0;
}
