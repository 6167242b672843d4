import fc from "fast-check";
import type { ViaPoint } from "../../src/core/index.ts";

/** Doubles that trip decimal codecs: shortest forms, the smallest subnormal, −0, the limits. */
export const AWKWARD = [0.1, 1e-7, -0, 5e-324, -5e-324, 999999.9999999999, -999999.9999999999, -1e6, 1e6, 0, 1 / 3];

/** Any number a via point set by hand may hold: finite, within ±1e6, −0 and subnormals included. */
export const viaValue = fc.oneof(
  fc.constantFrom(...AWKWARD),
  fc.double({ min: -1e6, max: 1e6, noNaN: true }),
  fc.integer({ min: -1000, max: 1000 }),
);

export const viaPoint: fc.Arbitrary<ViaPoint> = fc.record({
  x: viaValue,
  y: viaValue,
  vx: viaValue,
  vy: viaValue,
  ax: viaValue,
  ay: viaValue,
});

/** Via points as a drag leaves them: near the seed's ranges, so that contours stay ordinary. */
export const modestViaPoint: fc.Arbitrary<ViaPoint> = fc.record({
  x: fc.double({ min: -1000, max: 1000, noNaN: true }),
  y: fc.double({ min: -1000, max: 1000, noNaN: true }),
  vx: fc.double({ min: -500, max: 500, noNaN: true }),
  vy: fc.double({ min: -500, max: 500, noNaN: true }),
  ax: fc.double({ min: -100, max: 100, noNaN: true }),
  ay: fc.double({ min: -100, max: 100, noNaN: true }),
});

/** Equal as doubles, bit for bit (−0 is not 0). */
export function sameBits(a: readonly ViaPoint[], b: readonly ViaPoint[]): boolean {
  const keys = ["x", "y", "vx", "vy", "ax", "ay"] as const;
  return a.length === b.length && a.every((p, i) => keys.every((k) => Object.is(p[k], b[i][k])));
}
