import { buildContour, contourOf, type Contour, type ViaPoint } from "../contour/contour.ts";
import { buildContourData } from "../contour/contourData.ts";
import { checkHandViaPoints, packHandViaPoints } from "./handViaPoints.ts";
import { checkSeed, resolveParams, type ContourParams } from "../params/params.ts";
import { randomPoints, type ContourPoint } from "../sampling/points.ts";
import { drawViaPoints } from "./drawViaPoints.ts";

/** Generator format this release writes and reads (docs/format.md's `fv`). */
export const FORMAT_VERSION = 1;

/** Everything one seed and one set of parameters mean (frozen). */
export interface Generated {
  readonly formatVersion: number;
  readonly params: Readonly<ContourParams>;
  readonly seed: string;
  readonly viaPoints: readonly ViaPoint[];
  /**
   * True when the via points were set by hand (docs/format.md's `via`) instead of drawn from the seed:
   * then toQuery and toJSON carry them.
   */
  readonly edited: boolean;
  readonly contour: Contour;
  readonly randomPoints: readonly ContourPoint[];
}

/**
 * Everything docs/format.md derives from parameters and a seed: the via points, the contour and the
 * random points. The same arguments give the same result, to the bit, in every engine.
 *
 * Via points set by hand (docs/format.md's edited contours) replace the seed's draw: then
 * params.viaPointCount is their count, whatever params says, the seed still draws the random
 * points (`seed + "/points"`), and −0 is taken as 0 (the same contour).
 *
 * @param params - any subset of the parameters (the rest take DEFAULT_PARAMS)
 * @param seed - 1 to 64 characters
 * @param viaPoints - optional: 1 to 10 000 via points { x, y, vx, vy, ax, ay }, every value finite
 *   and within ±1e6; null or absent: the seed's draw
 * @returns the result, frozen
 * @throws TypeError or RangeError naming the parameter, the value and the allowed range
 * @example
 * const { contour, randomPoints } = generate({ viaPointCount: 7, stepSize: 2.5 }, "misty-heron-42");
 * contour.length; // L
 * randomPoints[0]; // { x, y, t, s }
 * const edited = generate({}, "misty-heron-42", [
 *   { x: 0, y: 0, vx: 100, vy: 0, ax: 0, ay: 20 },
 *   { x: 300, y: 200, vx: -50, vy: 80, ax: 0, ay: 0 },
 * ]);
 * edited.params.viaPointCount; // 2
 */
export function generate(
  params: Partial<ContourParams>,
  seed: string,
  viaPoints?: readonly ViaPoint[] | null,
): Generated {
  if (viaPoints === undefined || viaPoints === null) {
    const p = Object.freeze(resolveParams(params));
    checkSeed(seed);
    return generatedOf(p, seed, buildContour(drawViaPoints(p, seed), p.stepSize), false);
  }
  const resolved = resolveParams(params);
  checkSeed(seed);
  checkHandViaPoints(viaPoints);
  const p = Object.freeze({ ...resolved, viaPointCount: viaPoints.length });
  return generatedOf(p, seed, contourOf(buildContourData(packHandViaPoints(viaPoints), p.stepSize)), true);
}

/**
 * The frozen result around a contour already built from these parameters and seed. Frozen all
 * through (the random points too): toJSON and toSVG write what it holds, so a change to it would
 * make a file disagree with its own loop.
 */
export function generatedOf(
  params: Readonly<ContourParams>,
  seed: string,
  contour: Contour,
  edited: boolean,
): Generated {
  const points = randomPoints(contour, params.randPointCount, seed);
  for (const p of points) Object.freeze(p);
  return Object.freeze({
    formatVersion: FORMAT_VERSION,
    params,
    seed,
    viaPoints: contour.viaPoints,
    edited,
    contour,
    randomPoints: Object.freeze(points),
  });
}
