// Shortest round-trip decimals written straight into ASCII bytes: the same text as String(v)
// (ECMAScript fixes it: fewest digits that read back to v, the nearest such if several, ties to
// even), about twice as fast for the 15–17-digit doubles a trajectory table is made of. String()
// costs a few hundred ns a number in V8, and a 10^6-row table holds 1.2·10^7 of them.
//
// How: scale |v| by an exact power of ten so that w = |v|·10^k lies in [1e14, 1e15), exactly, as
// a double-double (twoProduct is exact). The doubles that read back to v are those within half an
// ulp, which after scaling is δ = 2^(e−1)·10^k, exact too (5^k fits in 53 bits). As δ < 0.12 and
// the interval holds a multiple of 0.01, the answer is floor(w) or its successor (15 digits or
// fewer), else one or two digits more. Comparisons are made in plain doubles when their margin
// is far above the rounding, and exactly (expansions) when it is not; values outside the fast
// path's range, and powers of two (whose interval is lopsided), take String(). The 16- and
// 17-digit forms (nine numbers in ten) are written four digits a store, through a DataView.
// The tests compare it with String() on millions of doubles of every kind.

import { sumExpansion, twoProduct } from "../math/exact.ts";

const view = new DataView(new ArrayBuffer(8));
/** 2^(e − 1076), half the ulp of a double with biased exponent e (e ≥ 54), from e. */
const HALF_ULP = Float64Array.from({ length: 2047 }, (_, e) => {
  if (e < 54) return 0;
  view.setUint32(0, (e - 53) << 20);
  view.setUint32(4, 0);
  return view.getFloat64(0);
});
const pair = [0, 0];
/** 10^0 … 10^22, each exact. */
const POW10 = Float64Array.from({ length: 23 }, (_, k) => Number(`1e${k}`));
/** Veltkamp's halves of each 10^k, as exact.ts's twoProduct splits them: made once here. */
const SPLITTER = 134217729;
const POW10_HIGH = POW10.map((b) => SPLITTER * b - (SPLITTER * b - b));
const POW10_LOW = POW10.map((b, k) => b - POW10_HIGH[k]);
/** A double's two 32-bit words, read through typed arrays (the platform's byte order). */
const bits = new Float64Array(1);
const words = new Uint32Array(bits.buffer);
const HIGH_WORD = new Uint8Array(new Float64Array([1]).buffer)[7] === 0x3f ? 1 : 0;
const LOW_WORD = 1 - HIGH_WORD;
/** Two ASCII digits for each of 0 … 99. */
const PAIRS = Uint8Array.from({ length: 200 }, (_, j) => 48 + (j & 1 ? (j >> 1) % 10 : ((j >> 1) / 10) | 0));
/** Four ASCII digits for each of 0 … 9999, packed for a little-endian 32-bit store (leading digit first). */
const QUADS = Uint32Array.from(
  { length: 10000 },
  (_, j) =>
    (48 + Math.floor(j / 1000)) |
    ((48 + (Math.floor(j / 100) % 10)) << 8) |
    ((48 + (Math.floor(j / 10) % 10)) << 16) |
    ((48 + (j % 10)) << 24),
);
/** Two ASCII digits for each of 0 … 99, packed for a little-endian 16-bit store. */
const DUOS = Uint16Array.from({ length: 100 }, (_, j) => (48 + Math.floor(j / 10)) | ((48 + (j % 10)) << 8));
/** A DataView on the last output buffer, for the stores of several digits at once. */
let viewOf: Uint8Array | null = null;
let outView: DataView = new DataView(new ArrayBuffer(0));
/** Rounding in the plain-double comparisons stays far below this (values are at most 100). */
const MARGIN = 1e-12;
const ZERO = 48;

/** Space one number can take (sign, 21 digits, point, exponent): callers keep this much free. */
export const MAX_NUMBER_BYTES = 32;

/** The sign of the exact sum of the terms (each a double). */
function exactSign(terms: number[]): number {
  const e = sumExpansion(terms);
  return e.length === 0 ? 0 : e[e.length - 1] > 0 ? 1 : -1;
}

/** The sign of x·f − c − r, f = fh + fl, exactly. */
function signOf(x: number, fh: number, fl: number, c: number, r: number): number {
  twoProduct(x, fh, pair);
  const a0 = pair[0],
    a1 = pair[1];
  twoProduct(x, fl, pair);
  return exactSign([a0, a1, pair[0], pair[1], -c, -r]);
}

/** Decimal digits of x (1 ≤ x < 10^8). */
function digitCount(x: number): number {
  return x < 1e4 ? (x < 100 ? (x < 10 ? 1 : 2) : x < 1000 ? 3 : 4) : x < 1e6 ? (x < 1e5 ? 5 : 6) : x < 1e7 ? 7 : 8;
}

/**
 * Writes the digits of m (1 ≤ m < 2^53) then `extra` (0–2) digits of tail, as ECMAScript's
 * Number::toString lays out digits whose point falls after the n-th; returns the end. The digits
 * go right to left, two at a time, into one run; a point inside them is made room for after.
 */
function emit(out: Uint8Array, pos: number, m: number, tail: number, extra: number, n: number): number {
  const P = PAIRS; // a local: a module binding is re-checked on every access
  const high = m < 1e8 ? 0 : Math.floor(m / 1e8);
  let low = (m - high * 1e8) | 0; // int32 from here on, so that divisions are integer ones
  const h = high | 0;
  const count = (h > 0 ? digitCount(h) + 8 : digitCount(low)) + extra;
  // The run of digits starts at base; a point inside it is put in by moving the first n left.
  let base: number;
  let end: number;
  if (n <= 0) {
    out[pos] = ZERO;
    out[pos + 1] = 46;
    for (let j = 0; j < -n; j++) out[pos + 2 + j] = ZERO;
    base = pos + 2 - n;
    end = base + count;
  } else if (n >= count) {
    base = pos;
    end = pos + n;
    for (let j = pos + count; j < end; j++) out[j] = ZERO;
  } else {
    base = pos + 1;
    end = pos + count + 1;
  }
  let p = base + count;
  if (extra === 2) {
    const r = tail << 1;
    out[--p] = P[r + 1];
    out[--p] = P[r];
  } else if (extra === 1) out[--p] = ZERO + tail;
  if (h > 0) {
    for (let j = 0; j < 4; j++) {
      const q = (low / 100) | 0;
      const r = (low - 100 * q) << 1;
      low = q;
      out[--p] = P[r + 1];
      out[--p] = P[r];
    }
    low = h;
  }
  while (low >= 100) {
    const q = (low / 100) | 0;
    const r = (low - 100 * q) << 1;
    low = q;
    out[--p] = P[r + 1];
    out[--p] = P[r];
  }
  if (low >= 10) {
    out[--p] = P[(low << 1) + 1];
    out[--p] = P[low << 1];
  } else out[--p] = ZERO + low;
  if (base === pos + 1) {
    for (let j = 0; j < n; j++) out[pos + j] = out[pos + 1 + j];
    out[pos + n] = 46;
  }
  return end;
}

/** stripZeros's m without its trailing zeros. */
let stripped = 0;

/** Strips m's trailing zeros (m a whole number below 2^53) into `stripped`; returns how many there were. */
function stripZeros(m: number): number {
  let zeros = 0;
  // m / 10 is exact when 10 divides m, and otherwise at least 0.1 from a whole number: exact test.
  for (let q = Math.floor(m / 10); 10 * q === m; q = Math.floor(m / 10)) {
    m = q;
    zeros++;
  }
  stripped = m;
  return zeros;
}

/**
 * emit for the common case: m of exactly 15 digits, 1 or 2 more in tail, the point after the
 * n-th digit, 0 < n < 15 + extra or n ≤ 0 (v < 10^15 has at most 15 digits before its point).
 * The digits go four at a time (QUADS, DUOS), little-endian, through a DataView.
 */
function emitLong(out: Uint8Array, pos: number, m: number, tail: number, extra: number, n: number): number {
  if (out !== viewOf) {
    viewOf = out;
    outView = new DataView(out.buffer, out.byteOffset, out.byteLength);
  }
  const view = outView;
  const Q = QUADS;
  const high = Math.floor(m / 1e8); // 7 digits
  const low = (m - high * 1e8) | 0; // 8
  const h = high | 0;
  const h0 = (h / 10000) | 0;
  const l0 = (low / 10000) | 0;
  const count = 15 + extra;
  // The run of digits at base (into out's buffer at at); a point inside it is made room for after.
  const base = n <= 0 ? pos + 2 - n : pos + 1;
  const at = base;
  // h0 has 3 digits: its 4-digit form starts with a 0, at base − 1, which the point's move or
  // the "0.000" prefix below overwrites.
  view.setUint32(at - 1, Q[h0], true);
  view.setUint32(at + 3, Q[h - 10000 * h0], true);
  view.setUint32(at + 7, Q[l0], true);
  view.setUint32(at + 11, Q[low - 10000 * l0], true);
  if (extra === 2) view.setUint16(at + 15, DUOS[tail], true);
  else out[base + 15] = ZERO + tail;
  if (n <= 0) {
    out[pos] = ZERO;
    out[pos + 1] = 46;
    for (let j = 0; j < -n; j++) out[pos + 2 + j] = ZERO;
    return base + count;
  }
  for (let j = 0; j < n; j++) out[pos + j] = out[pos + 1 + j];
  out[pos + n] = 46;
  return pos + count + 1;
}

function fallback(a: number, out: Uint8Array, pos: number): number {
  const text = String(a);
  for (let j = 0; j < text.length; j++) out[pos++] = text.charCodeAt(j);
  return pos;
}

/** writeShortest's decisions with every comparison exact: for the rare values near a boundary. */
function exactly(
  a: number,
  out: Uint8Array,
  pos: number,
  I: number,
  fh: number,
  fl: number,
  delta: number,
  k: number,
  closed: boolean,
): number {
  // 15 digits or fewer: floor(w) or floor(w) + 1, whichever is within δ (never both: δ < 1/2).
  const below = signOf(1, fh, fl, 0, delta);
  let m = -1;
  if (below < 0 || (below === 0 && closed)) m = I;
  else if (fh > 0.5) {
    const above = -signOf(1, fh, fl, 1, -delta); // 1 − f − δ
    if (above < 0 || (above === 0 && closed)) m = I + 1;
  }
  if (m > 0) {
    const zeros = stripZeros(m);
    m = stripped;
    const count = m < 1e8 ? digitCount(m) : digitCount(Math.floor(m / 1e8)) + 8;
    return emit(out, pos, m, 0, 0, count + zeros - k);
  }
  if (I <= 0) return fallback(a, out, pos);
  // One more digit, then two: the multiples of 1/10 (1/100) within δ of w.
  for (let extra = 1; extra <= 2; extra++) {
    if (k + extra > 22) break; // δ·10^extra would not be exact
    const scale = extra === 1 ? 10 : 100;
    const radius = delta * scale;
    const F = Math.floor(scale * fh + scale * fl);
    const lowIn = signOf(scale, fh, fl, F, radius); // y − F − r
    const highIn = -signOf(scale, fh, fl, F + 1, -radius); // F + 1 − y − r
    const okLow = lowIn < 0 || (lowIn === 0 && closed);
    const okHigh = highIn < 0 || (highIn === 0 && closed);
    if (!okLow && !okHigh) continue;
    let d = okLow ? F : F + 1;
    if (okLow && okHigh) {
      const side = signOf(2 * scale, fh, fl, 2 * F + 1, 0); // 2y − 2F − 1: which is nearer
      d = side < 0 ? F : side > 0 ? F + 1 : F % 2 === 0 ? F : F + 1;
    }
    if (d <= 0 || d >= scale || d % 10 === 0) break; // a shorter form exists: not reachable here
    const count = digitCount(Math.floor(I / 1e8)) + 8;
    return emit(out, pos, I, d, extra, count - k);
  }
  return fallback(a, out, pos);
}

/**
 * Writes String(v) for a finite v (−0 as "0") as ASCII at out[pos…]; returns the position after
 * it. out must have MAX_NUMBER_BYTES free from pos.
 */
export function writeShortest(v: number, out: Uint8Array, pos: number): number {
  if (v === 0) {
    out[pos] = ZERO;
    return pos + 1;
  }
  let a = v;
  if (v < 0) {
    out[pos++] = 45;
    a = -v;
  }
  if (!(a >= 1e-6 && a < 1e15)) return fallback(a, out, pos);
  bits[0] = a;
  const hw = words[HIGH_WORD];
  const lw = words[LOW_WORD];
  if ((hw & 0xfffff) === 0 && lw === 0) return fallback(a, out, pos);
  const closed = (lw & 1) === 0; // an even significand also owns its interval's ends (ties to even)
  const e = hw >>> 20;

  // 10^E ≤ 2^(e − 1023) ≤ a, E = floor((e − 1023)·log10 2) (Ryu's integer form, exact here).
  const powers = POW10;
  let k = 14 - (((e - 1023) * 78913) >> 18);
  if (a * powers[k] >= 1e15) k--;
  // w = wh + wl = a·10^k exactly: exact.ts's twoProduct, with 10^k's halves made once.
  const wh = a * powers[k];
  const c = SPLITTER * a;
  const ahi = c - (c - a);
  const alo = a - ahi;
  const bhi = POW10_HIGH[k];
  const blo = POW10_LOW[k];
  const wl = alo * blo - (wh - ahi * bhi - alo * bhi - ahi * blo);
  const delta = HALF_ULP[e] * powers[k]; // half an ulp, scaled: exact

  // The fraction f = fh + fl of w, exactly (twoSum of its two parts).
  let I = Math.floor(wh);
  let g = wh - I;
  if (g === 0 && wl < 0) {
    I -= 1;
    g = 1;
  }
  const fh = g + wl;
  const bv = fh - g;
  const fl = g - (fh - bv) + (wl - bv);

  // 15 digits or fewer: floor(w) or its successor, whichever is within δ (never both: δ < 1/2).
  const f = fh + fl;
  if (Math.abs(f - delta) <= MARGIN || Math.abs(1 - f - delta) <= MARGIN) {
    return exactly(a, out, pos, I, fh, fl, delta, k, closed);
  }
  if (f < delta || 1 - f < delta) {
    const zeros = stripZeros(f < delta ? I : I + 1);
    const m = stripped;
    const count = m < 1e8 ? digitCount(m) : digitCount(Math.floor(m / 1e8)) + 8;
    return emit(out, pos, m, 0, 0, count + zeros - k);
  }
  // 16 digits: the multiples of 1/10 within δ of f; 17: of 1/100 (one always is: 200δ > 1).
  const count = digitCount(Math.floor(I / 1e8)) + 8;
  for (let scale = 10, extra = 1; extra <= 2; scale = 100, extra++) {
    const y = scale * f;
    const F = Math.floor(y);
    const r = scale * delta;
    const below = y - F;
    const above = 1 - below;
    if (Math.abs(below - r) <= MARGIN || Math.abs(above - r) <= MARGIN || Math.abs(below - 0.5) <= MARGIN) {
      return exactly(a, out, pos, I, fh, fl, delta, k, closed);
    }
    if (below < r || above < r) {
      const d = below < r && (above >= r || below < 0.5) ? F : F + 1;
      return I >= 1e14 ? emitLong(out, pos, I, d, extra, count - k) : emit(out, pos, I, d, extra, count - k);
    }
  }
  return fallback(a, out, pos);
}
