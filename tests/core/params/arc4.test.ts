// The core's own ARC4 (src/core/params/arc4.ts) against the seedrandom 3.0.5 package it replaces:
// every number of format v1 comes from this stream, so it must be seedrandom's to the bit, for
// every kind of string a seed (or a derived stream's name, "seed/points", "seed/morph/k") can be.

import fc from "fast-check";
import seedrandom from "seedrandom";
import { describe, expect, it } from "vitest";
import { arc4 } from "../../../src/core/params/arc4.ts";

/** The first `count` numbers of both streams, and where they first differ (-1: nowhere). */
function compare(seed: string, count: number): { firstDifference: number; ours: number; theirs: number } {
  const theirs = seedrandom(seed);
  const ours = arc4(seed);
  for (let k = 0; k < count; k++) {
    const a = ours();
    const b = theirs();
    // Object.is: the same double, sign of zero included.
    if (!Object.is(a, b)) return { firstDifference: k, ours: a, theirs: b };
  }
  return { firstDifference: -1, ours: 0, theirs: 0 };
}

const SEEDS = [
  "",
  "a",
  "s",
  "misty-heron-42",
  "spec-order",
  "spec-order/points",
  "misty-heron-42/morph/3",
  "quintic/17",
  "0",
  "42",
  "-1",
  "3.14159",
  "1e21",
  "0000000000",
  "🐙 tracks",
  "日本語のシード",
  "é",
  "\u0000",
  "\uffff",
  " leading and trailing ",
  "<script>alert(1)</script>",
  "x".repeat(255),
  "x".repeat(256),
  "x".repeat(257),
  "long key ".repeat(120), // past 256 code units: the key's slots are mixed again (smear)
  "🐙".repeat(200), // 400 UTF-16 units
  Array.from({ length: 2000 }, (_, i) => String.fromCharCode(i % 65536)).join(""),
];

describe("arc4, the core's generator", () => {
  it.each(
    SEEDS.map((seed) => [
      seed.length > 30 ? `${JSON.stringify(seed.slice(0, 30))}… (${seed.length})` : JSON.stringify(seed),
      seed,
    ]),
  )("gives seedrandom's numbers to the bit for %s", (_, seed) => {
    expect(compare(seed, 5000)).toEqual({ firstDifference: -1, ours: 0, theirs: 0 });
  });

  it("gives seedrandom's numbers for random seeds: ASCII, full Unicode, numeric strings, long keys", () => {
    const seeds = fc.oneof(
      fc.string({ minLength: 0, maxLength: 70 }),
      fc.string({ unit: "binary", maxLength: 70 }),
      fc.string({ unit: "grapheme", maxLength: 40 }),
      fc.integer().map(String),
      fc.double({ noNaN: true }).map(String),
      fc.string({ minLength: 250, maxLength: 1200 }),
    );
    fc.assert(
      fc.property(seeds, (seed) => compare(seed, 300).firstDifference === -1),
      { numRuns: 600 },
    );
  });

  it("keeps each stream to its seed: two generators of one seed agree, and do not share state", () => {
    const a = arc4("twin");
    const first = Array.from({ length: 10 }, a);
    const b = arc4("twin");
    expect(Array.from({ length: 10 }, b)).toEqual(first);
    expect(Array.from({ length: 10 }, arc4("twin!"))).not.toEqual(first);
    for (const u of first) expect(u >= 0 && u < 1).toBe(true);
  });
});
