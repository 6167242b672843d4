// `npm run bench:accuracy`: the worst |lengthAt(tAtLength(s)) − s| / L over 3000 random parameter
// sets (the property tests' generator, step sizes 0.001 to 10 000) and 1500 lengths each, a third
// of them crowded near the start and the end of the lap where stalls at via points hide.
import fc from "fast-check";
import { generate } from "../src/core/index.ts";
import { params, seed } from "../tests/support/arbitraries.ts";
const cases = fc.sample(fc.tuple(params(6), seed), 3000);
let worst = 0;
let worstCase: unknown = null;
for (const [p, s] of cases) {
  const c = generate(p, s).contour;
  const L = c.length;
  if (L === 0) continue;
  for (let k = 0; k < 1500; k++) {
    const u = Math.random();
    const x = k % 3 === 0 ? u ** 6 : k % 3 === 1 ? 1 - u ** 6 : u;
    const target = x * L;
    const diff = Math.abs(c.lengthAt(c.tAtLength(target)) - target);
    const e = Math.min(diff, L - diff) / L;
    if (e > worst) {
      worst = e;
      worstCase = [p, s, x];
    }
  }
}
console.log("worst", worst, JSON.stringify(worstCase));
