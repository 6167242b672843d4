// Rewrites tests/golden/tracks-v1.json. Run only for a deliberate new format: the track rule of
// v1 must never change once released, and tracksGolden.test.ts fails when it does.
import { writeFileSync } from "node:fs";
import { generateTrack } from "../../src/core/index.ts";
import { TRACK_CASES } from "./trackCases.ts";
import { trackRecord } from "./trackRecord.ts";

const cases = TRACK_CASES.map((c) => ({ ...c, track: trackRecord(generateTrack(c.params, c.seed, c.options)) }));
writeFileSync(
  new URL("./tracks-v1.json", import.meta.url),
  `${JSON.stringify({ formatVersion: 1, cases }, null, 1)}\n`,
);
console.log(`wrote ${cases.length} golden tracks`);
