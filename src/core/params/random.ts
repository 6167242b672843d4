// The two random streams of SPEC.md, both seedrandom's default (ARC4) generator.

import seedrandom from "seedrandom";

/** A source of uniform numbers in [0, 1), such as Math.random or a seeded generator. */
export type Random = () => number;

export function viaPointStream(seed: string): Random {
  return seedrandom(seed);
}

export function randomPointStream(seed: string): Random {
  return seedrandom(`${seed}/points`);
}

/** An integer in [lo, hi], exactly as SPEC.md draws it. */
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
 * @param random - any source of uniform numbers in [0, 1), e.g. Math.random
 * @returns adjective-noun-number, 1 of 40 · 40 · 90
 */
export function randomSeedWord(random: Random): string {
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
