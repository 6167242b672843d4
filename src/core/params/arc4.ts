// The generator of format v1 (docs/format.md, "Random draws"): seedrandom 3.0.5's default
// generator, ARC4, written out here so that the core is plain ESM with nothing to resolve (a
// browser loads lib/ as it is) and so that importing one constant pulls in no generator at all.
// It must give seedrandom(seed)()'s numbers to the bit for every string seed, so it follows
// seedrandom.js step by step: the key mixed from the seed's UTF-16 code units, RC4's 256-byte key
// schedule, 256 outputs dropped (RC4-drop[256]), and each double built from whole bytes as
// seedrandom's prng() builds it. tests/core/params/arc4.test.ts compares the two.
// (seedrandom is © 2019 David Bau, MIT licence, like this file.)

const WIDTH = 256;
const MASK = 255;
/** 256^6: the denominator of the first six bytes. */
const START_DENOMINATOR = 281474976710656;
/** 2^52: a double has 52 significant bits after its leading one. */
const SIGNIFICANCE = 4503599627370496;
/** 2^53. */
const OVERFLOW = 9007199254740992;

/**
 * seedrandom's mixkey: the key (at most 256 bytes) a string seed gives. Each code unit lands at
 * its index modulo 256; from the 257th on, it is mixed with what is there (the running `smear`,
 * which stays 0 while each slot is still empty: seedrandom's `undefined * 19` is NaN, and NaN
 * and undefined are 0 to `^`).
 */
function mixKey(seed: string): number[] {
  const key: number[] = [];
  let smear = 0;
  for (let j = 0; j < seed.length; j++) {
    const slot = j & MASK;
    if (j >= WIDTH) smear ^= key[slot] * 19;
    key[slot] = MASK & (smear + seed.charCodeAt(j));
  }
  return key;
}

/**
 * The generator seedrandom(seed) returns, for a string seed: uniform doubles in [0, 1) with
 * randomness in every bit of the mantissa.
 * @param seed - any string (docs/format.md's seeds are 1 to 64 characters)
 * @returns the stream; each call gives the next number
 */
export function arc4(seed: string): () => number {
  const key = mixKey(seed);
  // seedrandom treats the empty key as [0].
  if (key.length === 0) key.push(0);
  const keyLength = key.length;
  const s = new Uint8Array(WIDTH);
  for (let k = 0; k < WIDTH; k++) s[k] = k;
  for (let k = 0, j = 0; k < WIDTH; k++) {
    const t = s[k];
    j = MASK & (j + key[k % keyLength] + t);
    s[k] = s[j];
    s[j] = t;
  }
  // The output's own indices start again at 0 (seedrandom's me.i and me.j).
  let i = 0;
  let j = 0;

  /** The next `count` output bytes as one number, most significant first (count ≤ 6: exact). */
  const bytes = (count: number): number => {
    let r = 0;
    for (let c = 0; c < count; c++) {
      i = MASK & (i + 1);
      const t = s[i];
      j = MASK & (j + t);
      s[i] = s[j];
      s[j] = t;
      r = r * WIDTH + s[MASK & (s[i] + t)];
    }
    return r;
  };
  // RC4-drop[256]: seedrandom discards the first 256 outputs.
  for (let k = 0; k < WIDTH; k++) bytes(1);

  return () => {
    let n = bytes(6); // a numerator below 2^48
    let d = START_DENOMINATOR;
    let x = 0; // the extra last byte
    while (n < SIGNIFICANCE) {
      // Shift in bytes until every significant bit is filled.
      n = (n + x) * WIDTH;
      d *= WIDTH;
      x = bytes(1);
    }
    while (n >= OVERFLOW) {
      // Shift right by exact halvings, so that adding the last byte never rounds up.
      n /= 2;
      d /= 2;
      x >>>= 1;
    }
    return (n + x) / d;
  };
}
