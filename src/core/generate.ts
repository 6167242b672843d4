import { buildContour, type Contour, type ViaPoint } from "./contour.ts";
import { checkSeed, resolveParams, type ContourParams } from "./params.ts";
import { randomPoints, type ContourPoint } from "./sampling.ts";
import { drawViaPoints } from "./viaPoints.ts";

/** Generator format this release writes and reads (SPEC.md's `fv`). */
export const FORMAT_VERSION = 1;

export interface Generated {
  readonly formatVersion: number;
  readonly params: Readonly<ContourParams>;
  readonly seed: string;
  readonly viaPoints: readonly ViaPoint[];
  readonly contour: Contour;
  readonly randomPoints: readonly ContourPoint[];
}

/** Everything SPEC.md derives from parameters and a seed. */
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
