// The two random streams of docs/format.md, both seedrandom's default generator (ARC4), which
// arc4.ts reproduces to the bit; and the readable seed words.

import { arc4 } from "./arc4.ts";

/** A source of uniform numbers in [0, 1), such as Math.random or a seeded generator. */
export type Random = () => number;

export function viaPointStream(seed: string): Random {
  return arc4(seed);
}

export function randomPointStream(seed: string): Random {
  return arc4(`${seed}/points`);
}

/** An integer in [lo, hi], exactly as docs/format.md draws it. */
export function randomInteger(random: Random, lo: number, hi: number): number {
  return lo + Math.floor(random() * (hi - lo + 1));
}

const ADJECTIVES = [
  "amber",
  "brisk",
  "calm",
  "coral",
  "dusky",
  "eager",
  "fern",
  "gentle",
  "golden",
  "hazy",
  "indigo",
  "jolly",
  "keen",
  "lilac",
  "lunar",
  "mellow",
  "misty",
  "noble",
  "ochre",
  "olive",
  "pale",
  "quiet",
  "rapid",
  "rosy",
  "rustic",
  "sable",
  "silver",
  "sly",
  "solar",
  "swift",
  "tawny",
  "tidal",
  "umber",
  "velvet",
  "vivid",
  "wild",
  "windy",
  "witty",
  "young",
  "zesty",
];
const NOUNS = [
  "anchor",
  "badger",
  "bloom",
  "brook",
  "canyon",
  "cedar",
  "comet",
  "crane",
  "delta",
  "dune",
  "ember",
  "falcon",
  "fjord",
  "glade",
  "harbor",
  "heron",
  "island",
  "lagoon",
  "lark",
  "maple",
  "meadow",
  "nebula",
  "orbit",
  "otter",
  "pebble",
  "pine",
  "quartz",
  "raven",
  "reef",
  "ridge",
  "river",
  "saffron",
  "spiral",
  "spruce",
  "thistle",
  "tundra",
  "valley",
  "willow",
  "wren",
  "zephyr",
];

/**
 * A readable seed such as "misty-heron-42".
 * @param random - any source of uniform numbers in [0, 1); default Math.random (a new word each
 *   call); a seeded generator gives the same word every time
 * @returns adjective-noun-number, 1 of 40 · 40 · 90
 * @example
 * randomSeedWord(); // e.g. "misty-heron-42"
 */
export function randomSeedWord(random: Random = Math.random): string {
  if (typeof random !== "function")
    throw new TypeError(
      `random must be a function returning numbers in [0, 1), such as Math.random, got ${typeof random}`,
    );
  const draw: Random = () => {
    const u = random();
    if (!(u >= 0 && u < 1)) throw new RangeError(`random() must return a number in [0, 1), got ${u}`);
    return u;
  };
  const pick = (words: readonly string[]) => words[randomInteger(draw, 0, words.length - 1)];
  return `${pick(ADJECTIVES)}-${pick(NOUNS)}-${randomInteger(draw, 10, 99)}`;
}
