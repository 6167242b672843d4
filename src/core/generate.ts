import { buildContour, type Contour, type ViaPoint } from "./contour.ts";
import { checkSeed, resolveParams, type ContourParams } from "./params.ts";
import { randomPoints, type ContourPoint } from "./sampling.ts";
import { drawViaPoints } from "./viaPoints.ts";

/** Generator format this release writes and reads (SPEC.md's `fv`). */
export const FORMAT_VERSION = 1;

/** Everything one seed and one set of parameters mean (frozen). */
export interface Generated {
  readonly formatVersion: number;
  readonly params: Readonly<ContourParams>;
  readonly seed: string;
  readonly viaPoints: readonly ViaPoint[];
  readonly contour: Contour;
  readonly randomPoints: readonly ContourPoint[];
}

/**
 * Everything SPEC.md derives from parameters and a seed: the via points, the contour and the
 * random points. The same arguments give the same result, to the bit, in every engine.
 *
 * @param params - any subset of the parameters (the rest take DEFAULT_PARAMS)
 * @param seed - 1 to 64 characters
 * @returns the result, frozen
 * @throws TypeError or RangeError naming the parameter, the value and the allowed range
 * @example
 * const { contour, randomPoints } = generate({ viaPointCount: 7, stepSize: 2.5 }, "misty-heron-42");
 * contour.length; // L
 * randomPoints[0]; // { x, y, t, s }
 */
export function generate(params: Partial<ContourParams>, seed: string): Generated {
  const p = Object.freeze(resolveParams(params));
  checkSeed(seed);
  const viaPoints = drawViaPoints(p, seed);
  const contour = buildContour(viaPoints, p.stepSize);
  return Object.freeze({
    formatVersion: FORMAT_VERSION,
    params: p,
    seed,
    viaPoints: contour.viaPoints,
    contour,
    randomPoints: Object.freeze(randomPoints(contour, p.randPointCount, seed)),
  });
}
