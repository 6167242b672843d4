// The app's trajectory table read back: the seed's own loop when its rows are that loop's, and
// a sentence saying to open the JSON export when they are an edited loop's.

import { describe, expect, it } from "vitest";
import { drawViaPoints, fromJSON, generate, toTrajectoryJSON } from "../../../src/core/index.ts";
import { EDITED_TABLE } from "../../../src/core/codec/trajectoryFile.ts";

const params = { viaPointCount: 7, stepSize: 4 };
const seed = "table-source";

describe("fromJSON with a trajectory table", () => {
  it("reads an unedited loop's table, by time or by length, at any lap duration, as its seed and parameters", () => {
    const loop = generate(params, seed);
    for (const options of [
      { count: 500, by: "time" as const },
      { count: 37, by: "length" as const, duration: 60 },
      { count: 1, by: "time" as const },
    ]) {
      const read = fromJSON(toTrajectoryJSON(loop, options));
      expect(read.problems).toEqual([]);
      expect(read.seed).toBe(seed);
      expect(read.params).toEqual(loop.params);
      expect(read.viaPoints).toBeNull();
    }
  });

  it("refuses an edited loop's table with the sentence that says what to open", () => {
    const via = drawViaPoints(params, seed).map((p, i) => (i === 6 ? { ...p, y: p.y + 1 } : p));
    for (const by of ["time", "length"] as const) {
      const read = fromJSON(toTrajectoryJSON(generate(params, seed, via), { count: 300, by }));
      expect(read.params).toBeNull();
      expect(read.problems).toEqual([EDITED_TABLE]);
    }
  });

  it("refuses a table whose shape is not the app's, naming what is wrong", () => {
    const table = JSON.parse(toTrajectoryJSON(generate(params, seed), { count: 5, by: "time" }));
    expect(fromJSON(JSON.stringify({ ...table, columns: ["t", "x"] })).problems[0]).toContain("columns must be");
    expect(fromJSON(JSON.stringify({ ...table, rows: [] })).problems[0]).toContain("no rows");
    expect(fromJSON(JSON.stringify({ ...table, rows: [["a"]] })).problems[0]).toContain("row 0");
    expect(fromJSON(JSON.stringify({ ...table, formatVersion: 2 })).problems[0]).toContain("formatVersion");
  });
});
