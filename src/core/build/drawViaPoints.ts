// docs/format.md's draw of the via points from the seed, and one via point drawn the same way from any
// stream (an edit's "re-randomise"): the one place the ranges become via points.

import { resolveParams, checkSeed, type ContourParams } from "../params/params.ts";
import { randomInteger, viaPointStream, type Random } from "../params/random.ts";
import type { ViaPoint } from "../spline/segments.ts";

/**
 * The via points of docs/format.md: per point x, y, vx, vy, ax, ay, in that order, from one stream.
 * @param params - any subset of the parameters (viaPointCount and the ranges are used)
 * @param seed - 1 to 64 characters
 * @returns viaPointCount new via points
 */
export function drawViaPoints(params: Partial<ContourParams>, seed: string): ViaPoint[] {
  const p = resolveParams(params);
  const random = viaPointStream(checkSeed(seed));
  const points: ViaPoint[] = [];
  for (let i = 0; i < p.viaPointCount; i++) points.push(drawViaPoint(p, random));
  return points;
}

/** One via point from the parameters' ranges, its six numbers drawn from `random` in docs/format.md's order. */
export function drawViaPoint(p: ContourParams, random: Random): ViaPoint {
  const x = randomInteger(random, p.minX, p.maxX);
  const y = randomInteger(random, p.minY, p.maxY);
  const vx = randomInteger(random, -p.velThresh, p.velThresh);
  const vy = randomInteger(random, -p.velThresh, p.velThresh);
  const ax = randomInteger(random, -p.accThresh, p.accThresh);
  const ay = randomInteger(random, -p.accThresh, p.accThresh);
  return { x, y, vx, vy, ax, ay };
}
