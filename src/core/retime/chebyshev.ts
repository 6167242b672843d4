// Chebyshev interpolation on a panel [a, b], degree 16: a smooth integrand (the retimed lap's
// dt/dw, the speed ds/dw) is sampled at the 17 Chebyshev points, its series integrated term by
// term, so that the integral from a to any w in the panel is one Clenshaw sum, and the inverse
// (the w at which the integral reaches a value) a few Newton steps on it. The nodes are literals
// (cos(πm/16), correctly rounded), not Math.cos, which the core does not use.

/** The degree: 17 samples a panel. */
export const CHEB_DEGREE = 16;
const N = CHEB_DEGREE;

/** cos(π·m/16) for m = 0 … 31: the nodes (m ≤ 16) and the cosine transform's table. */
const COS = Float64Array.from([
  1, 0.9807852804032304, 0.9238795325112867, 0.8314696123025452, 0.7071067811865476, 0.5555702330196023,
  0.38268343236508984, 0.19509032201612833, 0, -0.1950903220161282, -0.3826834323650897, -0.555570233019602,
  -0.7071067811865475, -0.8314696123025453, -0.9238795325112867, -0.9807852804032304, -1, -0.9807852804032304,
  -0.9238795325112868, -0.8314696123025455, -0.7071067811865477, -0.5555702330196022, -0.38268343236509034,
  -0.19509032201612866, 0, 0.1950903220161283, 0.38268343236509, 0.5555702330196018, 0.7071067811865474,
  0.8314696123025452, 0.9238795325112865, 0.9807852804032303,
]);

/** The k-th Chebyshev point of [a, b] (k = 0 is b, k = 16 is a). */
export function chebNode(a: number, b: number, k: number): number {
  if (k === 0) return b;
  if (k === N) return a;
  return 0.5 * (a + b) + 0.5 * (b - a) * COS[k];
}

/**
 * The Chebyshev coefficients c_0 … c_16 of the interpolant through values f_k at chebNode(k),
 * into out[o … o + 16].
 */
export function chebCoefficients(values: Float64Array, out: Float64Array, o: number): void {
  for (let j = 0; j <= N; j++) {
    let sum = 0.5 * (values[0] + (j % 2 === 0 ? values[N] : -values[N]));
    for (let k = 1; k < N; k++) sum += values[k] * COS[(j * k) % (2 * N)];
    out[o + j] = ((j === 0 || j === N ? 1 : 2) / N) * sum;
  }
}

/**
 * The antiderivative's coefficients C_0 … C_17 (in x ∈ [−1, 1], zero at x = −1) of the series c
 * at c[o …], scaled by half the panel's width so that it is the integral in w, into out[p …].
 * @returns the integral over the whole panel
 */
export function chebIntegral(c: Float64Array, o: number, halfWidth: number, out: Float64Array, p: number): number {
  let atMinusOne = 0;
  let atOne = 0;
  for (let j = 1; j <= N + 1; j++) {
    const before = c[o + j - 1] * (j === 1 ? 2 : 1);
    const after = j + 1 <= N ? c[o + j + 1] : 0;
    const C = (halfWidth * (before - after)) / (2 * j);
    out[p + j] = C;
    atMinusOne += j % 2 === 0 ? C : -C;
    atOne += C;
  }
  out[p] = -atMinusOne;
  return atOne - atMinusOne;
}

/** Σ c_j T_j(x) for j = 0 … degree, by Clenshaw's recurrence. */
export function chebValue(c: Float64Array, o: number, degree: number, x: number): number {
  let b1 = 0;
  let b2 = 0;
  const x2 = 2 * x;
  for (let j = degree; j >= 1; j--) {
    const b = c[o + j] + x2 * b1 - b2;
    b2 = b1;
    b1 = b;
  }
  return c[o] + x * b1 - b2;
}

/** Size of the series' last two terms against its largest: how well 16 degrees resolve it. */
export function chebTail(c: Float64Array, o: number): number {
  let largest = 0;
  for (let j = 0; j <= N; j++) largest = Math.max(largest, Math.abs(c[o + j]));
  const tail = Math.abs(c[o + N]) + Math.abs(c[o + N - 1]);
  return largest > 0 ? tail / largest : 0;
}
