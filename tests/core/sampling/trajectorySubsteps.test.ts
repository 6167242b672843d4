// The trajectory's s column by time when a row's step spans a good part of an arc-length piece
// (few rows a piece, as 10^6 rows on 10^4 segments): the step is integrated in substeps, each
// checked against its own halves, and must keep lengthAt's accuracy and rise row to row.

import { describe, expect, it } from "vitest";
import { generate, sampleTrajectory } from "../../../src/core/index.ts";
import { arcLengthPieceCount } from "../../../src/core/internal.ts";

describe("sampleTrajectory by time with few rows a piece", () => {
  for (const [n, rowsPerPiece, v] of [
    [2000, 5, 500],
    [500, 2, 500],
    [300, 0.5, 500],
    [400, 3, 0], // stalls at every via point
  ] as const) {
    it(`keeps s within 1e-10 of lengthAt and rising: n = ${n}, ${rowsPerPiece} rows a piece, v ≤ ${v}`, () => {
      const c = generate({ viaPointCount: n, velThresh: v }, `substeps-${n}`).contour;
      const m = Math.round(rowsPerPiece * arcLengthPieceCount(c));
      const table = sampleTrajectory(c, { count: m, by: "time" });
      for (let k = 0; k < m; k++) {
        if (k > 0) expect(table.s[k]).toBeGreaterThanOrEqual(table.s[k - 1]);
        if (k % 3 !== 0) continue;
        const exact = c.lengthAt(table.t[k]);
        expect(Math.abs(table.s[k] - exact)).toBeLessThanOrEqual(1e-10 * exact);
      }
    });
  }
});
