// Error-free transformations (Dekker, Knuth, Shewchuk) for the few places where double rounding
// is not good enough: the coefficient formulas subtract nearly equal terms for some inputs, and
// docs/format.md promises 1e-12 relative error against exact arithmetic whatever the cancellation.
// An "expansion" is an array of doubles whose exact sum is the value, smallest magnitude first.

const SPLITTER = 134217729; // 2^27 + 1, Veltkamp's constant for 53-bit doubles

/** a + b = hi + lo exactly. */
export function twoSum(a: number, b: number, out: number[]): void {
  const hi = a + b;
  const bv = hi - a;
  const av = hi - bv;
  out[0] = hi;
  out[1] = a - av + (b - bv);
}

/** a · b = hi + lo exactly (no fma in JavaScript, so split each factor in halves). */
export function twoProduct(a: number, b: number, out: number[]): void {
  const hi = a * b;
  let c = SPLITTER * a;
  const ahi = c - (c - a);
  const alo = a - ahi;
  c = SPLITTER * b;
  const bhi = c - (c - b);
  const blo = b - bhi;
  out[0] = hi;
  out[1] = alo * blo - (hi - ahi * bhi - alo * bhi - ahi * blo);
}

const pair = [0, 0];

/** Adds one double to an expansion exactly (Shewchuk's GROW-EXPANSION, zeros dropped). */
export function growExpansion(e: number[], b: number): number[] {
  const out: number[] = [];
  let q = b;
  for (const x of e) {
    twoSum(q, x, pair);
    q = pair[0];
    if (pair[1] !== 0) out.push(pair[1]);
  }
  if (q !== 0) out.push(q);
  return out;
}

export function sumExpansion(terms: readonly number[]): number[] {
  let e: number[] = [];
  for (const t of terms) e = growExpansion(e, t);
  return e;
}

/** The exact products of an expansion with a double, as a list of terms. */
export function scaleTerms(e: readonly number[], b: number): number[] {
  const out: number[] = [];
  for (const x of e) {
    twoProduct(x, b, pair);
    out.push(pair[0], pair[1]);
  }
  return out;
}

/** The value of an expansion as a double-double [hi, lo], |error| ≤ 2^-104 |value|. */
export function toDoubleDouble(e: readonly number[]): [number, number] {
  // Components are non-overlapping and increasing, so summing from the top with twoSum keeps
  // the leading pair exact enough.
  let hi = 0;
  let lo = 0;
  for (let i = e.length - 1; i >= 0; i--) {
    twoSum(hi, e[i], pair);
    hi = pair[0];
    lo += pair[1];
  }
  twoSum(hi, lo, pair);
  return [pair[0], pair[1]];
}

/** (nh + nl) / (dh + dl) rounded to a double, with about one ulp of error. */
export function divideDoubleDouble(nh: number, nl: number, dh: number, dl: number): number {
  const q1 = nh / dh;
  // remainder r = n - q1·d, computed without cancellation loss
  twoProduct(q1, dh, pair);
  const ph = pair[0];
  const pl = pair[1];
  const r = nh - ph - pl + nl - q1 * dl;
  return q1 + r / dh;
}
