// Uniform sampling of a large batch on a large table goes through the samples in order of arc
// length (arcLength.ts's pointsInOrderOfLength, for the caches): the points must be those of the
// direct loop to the bit, whatever the order, spread and repetitions of the fractions.

import seedrandom from "seedrandom";
import { describe, expect, it } from "vitest";
import { pointsAtLengthFractionsDirect, visitsInOrderOfLength } from "../../../src/core/arcLength/batch.ts";
import { RECORD } from "../../../src/core/arcLength/table.ts";
import { checkContour } from "../../../src/core/contour/contourData.ts";
import { generate, samplePointsAtFractions } from "../../../src/core/index.ts";

const contour = generate({ viaPointCount: 10_000 }, "sorted-sampling").contour;
const data = checkContour(contour);

/** samplePointsAtFractions (sorting the batch) and the direct loop, compared as bytes (−0 ≠ 0). */
function expectSameAsDirect(u: Float64Array): void {
  expect(visitsInOrderOfLength(data.arcLength, u.length)).toBe(true);
  const out = new Float64Array(2 * u.length + 3).fill(7);
  const direct = new Float64Array(2 * u.length + 3).fill(7);
  samplePointsAtFractions(contour, u, out);
  pointsAtLengthFractionsDirect(data.arcLength, data.coef, u, direct);
  expect(Buffer.from(out.buffer).equals(Buffer.from(direct.buffer))).toBe(true);
}

describe("sampling a large batch in order of arc length", () => {
  it("is the path a large table takes for a large batch, and not for a small one", () => {
    expect(visitsInOrderOfLength(data.arcLength, 100_000)).toBe(true);
    expect(visitsInOrderOfLength(data.arcLength, 100)).toBe(false);
    const small = checkContour(generate({ viaPointCount: 5 }, "sorted-sampling").contour);
    expect(visitsInOrderOfLength(small.arcLength, 100_000)).toBe(false);
  });

  it("gives the direct loop's points to the bit for random fractions, and leaves out's tail alone", () => {
    const random = seedrandom("sorted-sampling");
    const u = Float64Array.from({ length: 100_000 }, () => random());
    u[0] = 0;
    u[1] = 1 - 2 ** -53;
    u[2] = 0.5;
    u[3] = 0.5;
    expectSameAsDirect(u);
  });

  it("does so for sorted, reversed, repeated and clustered fractions, batch after batch", () => {
    const random = seedrandom("sorted-sampling/2");
    const sorted = Float64Array.from({ length: 60_000 }, () => random()).sort();
    expectSameAsDirect(sorted);
    expectSameAsDirect(sorted.slice().reverse());
    expectSameAsDirect(new Float64Array(20_000).fill(0.123456789));
    // All in one bucket and its neighbours: a cluster narrower than a cell.
    expectSameAsDirect(Float64Array.from({ length: 30_000 }, () => 0.7 + 1e-7 * random()));
    // Fractions at the records' starts, where the scan steps to the next piece.
    const { records } = data.arcLength;
    const starts = Float64Array.from({ length: 20_000 }, (_, k) => records[RECORD * (k * 7)] / contour.length);
    expectSameAsDirect(starts.map((f) => (f < 1 ? f : 0)));
  });
});
