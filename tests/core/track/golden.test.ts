// Tracks of format v1 are frozen: every case of tests/golden/tracks-v1.json is drawn again and
// must give the same attempt, the same via points and random points to the bit, and the same start.
import { readFileSync } from "node:fs";
import { describe, expect, it } from "vitest";
import { generateTrack, type ContourParams, type TrackOptions } from "../../../src/core/index.ts";
import { TRACK_CASES } from "../../golden/trackCases.ts";
import { trackRecord } from "../../golden/trackRecord.ts";

const golden = JSON.parse(readFileSync(new URL("../../golden/tracks-v1.json", import.meta.url), "utf8")) as {
  formatVersion: number;
  cases: { seed: string; params: Partial<ContourParams>; options: TrackOptions; track: unknown }[];
};

describe("tracks of format v1", () => {
  it("covers every case, at least 24 over widths, gaps, n and bounds", () => {
    expect(golden.formatVersion).toBe(1);
    expect(golden.cases.map(({ seed, params, options }) => ({ seed, params, options }))).toEqual(TRACK_CASES);
    expect(golden.cases.length).toBeGreaterThanOrEqual(24);
  });

  it.each(golden.cases.map((c, k) => [k, c] as const))("track %i is drawn again to the bit", (_, c) => {
    const record = trackRecord(generateTrack(c.params, c.seed, c.options));
    // Through JSON, as the file holds it: the shortest round-trip decimals name every double exactly.
    expect(JSON.parse(JSON.stringify(record))).toEqual(c.track);
  });
});
