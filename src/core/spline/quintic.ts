// The coefficient formulas of docs/format.md. Two forms of one idea:
// - quinticCoefficients: the published c0…c5 in local time u ∈ [0, T], correctly rounded from
//   exact arithmetic (docs/format.md: relative error ≤ 1e-12, which plain doubles miss when the
//   numerator's terms cancel);
// - unitQuintic: the same Hermite interpolant on w ∈ [0, 1] in plain doubles, for evaluation.
//   With f' and f'' scaled by T and T², its coefficients are c_k·T^k, which keeps Horner's rule
//   well conditioned from T = 0.001 to 10 000 where powers of u would not be.

import { divideDoubleDouble, scaleTerms, sumExpansion, toDoubleDouble, twoProduct, twoSum } from "../math/exact.ts";
import { LIMITS } from "../params/params.ts";
import { show } from "../params/show.ts";

/** c0…c5 of one quintic, lowest degree first. */
export type Sextuple = [number, number, number, number, number, number];

const pair = [0, 0];

/** Exact terms of α(p1 − p0) + (β1 v1 + β0 v0) T + (γ0 a0 + γ1 a1) T². */
function numeratorTerms(
  alpha: number,
  beta1: number,
  beta0: number,
  gamma0: number,
  gamma1: number,
  p0: number,
  v0: number,
  a0: number,
  p1: number,
  v1: number,
  a1: number,
  T: number,
  T2: readonly number[],
): number[] {
  twoSum(p1, -p0, pair);
  const dp = [pair[1], pair[0]];
  const vel = sumExpansion([...scaleTerms([v1], beta1), ...scaleTerms([v0], beta0)]);
  const acc = sumExpansion([...scaleTerms([a0], gamma0), ...scaleTerms([a1], gamma1)]);
  return [...scaleTerms(dp, alpha), ...scaleTerms(vel, T), ...scaleTerms(acc, T2[0]), ...scaleTerms(acc, T2[1])];
}

/** T^k as a double-double, relative error about 2^-104 · k. */
function powerDoubleDouble(T: number, k: number): [number, number] {
  let hi = 1;
  let lo = 0;
  for (let i = 0; i < k; i++) {
    twoProduct(hi, T, pair);
    const h = pair[0];
    const l = pair[1] + lo * T;
    twoSum(h, l, pair);
    hi = pair[0];
    lo = pair[1];
  }
  return [hi, lo];
}

function ratio(terms: number[], T: number, k: number): number {
  const [nh, nl] = toDoubleDouble(sumExpansion(terms));
  if (nh === 0) return 0;
  const [dh, dl] = powerDoubleDouble(T, k);
  return divideDoubleDouble(nh, nl, 2 * dh, 2 * dl);
}

function checkFinite(name: string, value: unknown): asserts value is number {
  if (typeof value !== "number") throw new TypeError(`${name} must be a finite number, got ${show(value)}`);
  if (!Number.isFinite(value)) throw new RangeError(`${name} must be a finite number, got ${value}`);
}

/**
 * [c0, …, c5] of the quintic from (p0, v0, a0) at u = 0 to (p1, v1, a1) at u = T, by the seed
 * document's formulas, each within one rounding of the exact value.
 * @param p0 - position at u = 0
 * @param v0 - velocity at u = 0
 * @param a0 - acceleration at u = 0
 * @param p1 - position at u = T
 * @param v1 - velocity at u = T
 * @param a1 - acceleration at u = T
 * @param T - the step size, 0.001 to 10 000
 * @returns c0…c5
 */
export function quinticCoefficients(
  p0: number,
  v0: number,
  a0: number,
  p1: number,
  v1: number,
  a1: number,
  T: number,
): Sextuple {
  const args = { p0, v0, a0, p1, v1, a1 };
  for (const [name, value] of Object.entries(args)) {
    checkFinite(name, value);
    if (Math.abs(value) > LIMITS.maxViaMagnitude) {
      throw new RangeError(
        `${name} must be a number from ${-LIMITS.maxViaMagnitude} to ${LIMITS.maxViaMagnitude}, got ${value}`,
      );
    }
  }
  checkFinite("T", T);
  if (T < LIMITS.minStepSize || T > LIMITS.maxStepSize) {
    throw new RangeError(`T must be a number from ${LIMITS.minStepSize} to ${LIMITS.maxStepSize}, got ${T}`);
  }
  twoProduct(T, T, pair);
  const T2 = [pair[0], pair[1]];
  const c3 = ratio(numeratorTerms(20, -8, -12, -3, 1, p0, v0, a0, p1, v1, a1, T, T2), T, 3);
  const c4 = ratio(numeratorTerms(-30, 14, 16, 3, -2, p0, v0, a0, p1, v1, a1, T, T2), T, 4);
  const c5 = ratio(numeratorTerms(12, -6, -6, -1, 1, p0, v0, a0, p1, v1, a1, T, T2), T, 5);
  return [p0, v0, a0 / 2, c3, c4, c5];
}

/**
 * Writes into out[offset…offset+5] the quintic q(w) on w ∈ [0, 1] with q(0) = f0, q'(0) = g0,
 * q''(0) = h0 and q(1) = f1, q'(1) = g1, q''(1) = h1.
 */
export function unitQuintic(
  f0: number,
  g0: number,
  h0: number,
  f1: number,
  g1: number,
  h1: number,
  out: Float64Array,
  offset: number,
): void {
  const d = f1 - f0;
  out[offset] = f0;
  out[offset + 1] = g0;
  out[offset + 2] = h0 / 2;
  out[offset + 3] = 10 * d - 6 * g0 - 4 * g1 - (3 * h0 - h1) / 2;
  out[offset + 4] = -15 * d + 8 * g0 + 7 * g1 + (3 * h0 - 2 * h1) / 2;
  out[offset + 5] = 6 * d - 3 * g0 - 3 * g1 - (h0 - h1) / 2;
}
