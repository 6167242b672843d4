import fc from "fast-check";
import { LIMITS, type ContourParams } from "../../src/core/index.ts";

/** Step sizes spread evenly in log scale over the whole allowed range. */
export const stepSize = fc
  .double({ min: Math.log(LIMITS.minStepSize), max: Math.log(LIMITS.maxStepSize), noNaN: true })
  .map((v) => Math.min(LIMITS.maxStepSize, Math.max(LIMITS.minStepSize, Math.exp(v))));

const coordinate = fc.integer({ min: -LIMITS.maxCoordinate, max: LIMITS.maxCoordinate });

export const params = (maxViaPoints = 8): fc.Arbitrary<ContourParams> =>
  fc
    .record({
      viaPointCount: fc.integer({ min: 1, max: maxViaPoints }),
      randPointCount: fc.integer({ min: 0, max: 20 }),
      stepSize,
      xs: fc.tuple(coordinate, coordinate),
      ys: fc.tuple(coordinate, coordinate),
      velThresh: fc.oneof(fc.integer({ min: 0, max: 1000 }), fc.integer({ min: 0, max: LIMITS.maxThreshold })),
      accThresh: fc.oneof(fc.integer({ min: 0, max: 200 }), fc.integer({ min: 0, max: LIMITS.maxThreshold })),
    })
    .map(({ xs, ys, ...rest }) => ({
      ...rest,
      minX: Math.min(...xs),
      maxX: Math.max(...xs),
      minY: Math.min(...ys),
      maxY: Math.max(...ys),
    }));

export const seed = fc.string({ minLength: 1, maxLength: 24 });
