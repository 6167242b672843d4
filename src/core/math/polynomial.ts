// Polynomials as coefficient arrays, lowest degree first: c[0] + c[1] x + … .

/** Horner's rule on c[offset … offset+degree]. */
export function horner(c: ArrayLike<number>, offset: number, degree: number, x: number): number {
  let v = c[offset + degree];
  for (let k = degree - 1; k >= 0; k--) v = v * x + c[offset + k];
  return v;
}

export function derivative(c: readonly number[]): number[] {
  const d: number[] = [];
  for (let k = 1; k < c.length; k++) d.push(k * c[k]);
  return d;
}

export function multiply(a: readonly number[], b: readonly number[]): number[] {
  const out = new Array<number>(a.length + b.length - 1).fill(0);
  for (let i = 0; i < a.length; i++) for (let j = 0; j < b.length; j++) out[i + j] += a[i] * b[j];
  return out;
}

export function add(a: readonly number[], b: readonly number[]): number[] {
  const out = new Array<number>(Math.max(a.length, b.length)).fill(0);
  a.forEach((v, i) => (out[i] += v));
  b.forEach((v, i) => (out[i] += v));
  return out;
}

function degreeOf(c: ArrayLike<number>): number {
  let d = c.length - 1;
  while (d > 0 && c[d] === 0) d--;
  return d;
}

/** The root of p (degree deg, slope dp) in [lo, hi], where p is monotone and changes sign. */
function bracketedRoot(p: Float64Array, dp: Float64Array, deg: number, lo: number, hi: number, flo: number): number {
  // relative, not absolute: a cusp at w = 1e-9 must be found to its own last digits
  const tolerance = 4 * Number.EPSILON * Math.max(Math.abs(lo), Math.abs(hi));
  let x = 0.5 * (lo + hi);
  for (let i = 0; i < 200; i++) {
    const fx = horner(p, 0, deg, x);
    if (fx === 0) return x;
    if (fx < 0 === flo < 0) lo = x;
    else hi = x;
    // Newton where it stays inside the bracket, bisection otherwise
    const next = x - fx / horner(dp, 0, deg - 1, x);
    const step = next > lo && next < hi ? next : 0.5 * (lo + hi);
    if (Math.abs(step - x) <= tolerance || hi - lo <= tolerance) return step;
    x = step;
  }
  return x;
}

/** rootsInInterval's derivative chain, chainBuffers[k] of length k + 1, grown as needed. */
const chainBuffers: Float64Array[] = [new Float64Array(1)];
/** rootsInInterval's two lists of roots, each at least as long as any list of roots yet. */
const rootBuffers: Float64Array[] = [new Float64Array(16), new Float64Array(16)];

/**
 * The real roots of c strictly inside (lo, hi), ascending. Each root lies between consecutive
 * roots of the derivative, where c is monotone, so none is missed, however close together:
 * the derivatives are solved from the linear one up.
 */
export function rootsInInterval(c: ArrayLike<number>, lo: number, hi: number): number[] {
  const deg = degreeOf(c);
  if (deg === 0) return [];
  // chain[k] is the (deg − k)-th derivative, of degree k: buffers kept between calls.
  while (chainBuffers.length <= deg) chainBuffers.push(new Float64Array(chainBuffers.length + 1));
  const chain = chainBuffers;
  const top = chain[deg];
  for (let k = 0; k <= deg; k++) top[k] = c[k];
  for (let k = deg; k > 0; k--) {
    const d = chain[k - 1];
    const ck = chain[k];
    for (let j = 1; j <= k; j++) d[j - 1] = j * ck[j];
  }
  if (rootBuffers[0].length < deg) {
    rootBuffers[0] = new Float64Array(deg);
    rootBuffers[1] = new Float64Array(deg);
  }
  // The roots of chain[k − 1] in roots[0 … count − 1]; those of chain[k] go to next.
  let roots = rootBuffers[0];
  let next = rootBuffers[1];
  let count = 0;
  const r = -chain[1][0] / chain[1][1];
  if (r > lo && r < hi) roots[count++] = r;
  for (let k = 2; k <= deg; k++) {
    const p = chain[k];
    let found = 0;
    let a = lo;
    let fa = horner(p, 0, k, a);
    for (let j = 0; j <= count; j++) {
      const b = j < count ? roots[j] : hi;
      const fb = horner(p, 0, k, b);
      if (fa === 0) {
        if (a > lo) next[found++] = a;
      } else if (fb !== 0 && fa < 0 !== fb < 0) {
        next[found++] = bracketedRoot(p, chain[k - 1], k, a, b, fa);
      }
      a = b;
      fa = fb;
    }
    const t = roots;
    roots = next;
    next = t;
    count = found;
  }
  return Array.from(roots.subarray(0, count));
}
