// Exact rational arithmetic on BigInt, the reference the coefficient tests measure against.

export interface Rational {
  n: bigint;
  d: bigint; // > 0
}

function gcd(a: bigint, b: bigint): bigint {
  a = a < 0n ? -a : a;
  b = b < 0n ? -b : b;
  while (b !== 0n) [a, b] = [b, a % b];
  return a;
}

export function rational(n: bigint, d = 1n): Rational {
  if (d < 0n) [n, d] = [-n, -d];
  const g = gcd(n, d) || 1n;
  return { n: n / g, d: d / g };
}

/** The exact value of a finite double. */
export function fromDouble(x: number): Rational {
  if (!Number.isFinite(x)) throw new RangeError(`not finite: ${x}`);
  if (x === 0) return rational(0n);
  const view = new DataView(new ArrayBuffer(8));
  view.setFloat64(0, x);
  const bits = view.getBigUint64(0);
  const sign = bits >> 63n ? -1n : 1n;
  const exponent = Number((bits >> 52n) & 0x7ffn);
  let mantissa = bits & ((1n << 52n) - 1n);
  let e: number;
  if (exponent === 0) e = -1074;
  else {
    mantissa |= 1n << 52n;
    e = exponent - 1075;
  }
  return e >= 0 ? rational(sign * mantissa * (1n << BigInt(e))) : rational(sign * mantissa, 1n << BigInt(-e));
}

export const add = (a: Rational, b: Rational) => rational(a.n * b.d + b.n * a.d, a.d * b.d);
export const sub = (a: Rational, b: Rational) => rational(a.n * b.d - b.n * a.d, a.d * b.d);
export const mul = (a: Rational, b: Rational) => rational(a.n * b.n, a.d * b.d);
export const div = (a: Rational, b: Rational) => rational(a.n * b.d, a.d * b.n);
export const int = (k: number) => rational(BigInt(k));
export const abs = (a: Rational) => rational(a.n < 0n ? -a.n : a.n, a.d);
export const lessOrEqual = (a: Rational, b: Rational) => a.n * b.d <= b.n * a.d;

/** |approx − exact| ≤ tolerance · |exact|, decided exactly. */
export function withinRelative(approx: number, exact: Rational, tolerance: Rational): boolean {
  return lessOrEqual(abs(sub(fromDouble(approx), exact)), mul(tolerance, abs(exact)));
}

/** The seed document's six coefficients, exactly, for doubles p0 … a1 and T. */
export function exactCoefficients(
  p0: number,
  v0: number,
  a0: number,
  p1: number,
  v1: number,
  a1: number,
  T: number,
): Rational[] {
  const [P0, V0, A0, P1, V1, A1, t] = [p0, v0, a0, p1, v1, a1, T].map(fromDouble);
  const t2 = mul(t, t);
  const t3 = mul(t2, t);
  const dp = sub(P1, P0);
  const c3 = div(
    sub(sub(mul(int(20), dp), mul(add(mul(int(8), V1), mul(int(12), V0)), t)), mul(sub(mul(int(3), A0), A1), t2)),
    mul(int(2), t3),
  );
  const c4 = div(
    add(
      add(mul(int(30), sub(P0, P1)), mul(add(mul(int(14), V1), mul(int(16), V0)), t)),
      mul(sub(mul(int(3), A0), mul(int(2), A1)), t2),
    ),
    mul(int(2), mul(t3, t)),
  );
  const c5 = div(
    sub(sub(mul(int(12), dp), mul(mul(int(6), add(V1, V0)), t)), mul(sub(A0, A1), t2)),
    mul(int(2), mul(mul(t3, t), t)),
  );
  return [P0, V0, div(A0, int(2)), c3, c4, c5];
}

/** The value of c0 + c1 u + … (exact coefficients) and of its derivatives, order 0 … 3, at u. */
export function polynomialDerivative(c: readonly Rational[], u: Rational, order: number): Rational {
  // d^order/du^order of Σ c_k u^k = Σ_{k ≥ order} k!/(k − order)! c_k u^(k − order), by Horner.
  let value = rational(0n);
  for (let k = c.length - 1; k >= order; k--) {
    let falling = 1n;
    for (let j = 0; j < order; j++) falling *= BigInt(k - j);
    value = add(mul(value, u), mul(c[k], rational(falling)));
  }
  return value;
}

export const neg = (a: Rational) => rational(-a.n, a.d);

/** The double nearest to a rational, near enough for comparisons (about 1e-17 relative). */
export function toNumber(a: Rational): number {
  if (a.n === 0n) return 0;
  const negative = a.n < 0n;
  const n = negative ? -a.n : a.n;
  // Scale so that the quotient has about 64 significant bits, then divide exactly.
  const shift = BigInt(Math.max(0, 64 - (n.toString(2).length - a.d.toString(2).length)));
  const q = (n << shift) / a.d;
  const value = Number(q) / 2 ** Number(shift);
  return negative ? -value : value;
}
