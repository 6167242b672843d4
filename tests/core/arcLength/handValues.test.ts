// Arc length for via points typed in by hand, where the seed's whole numbers never go: values
// such as 1e-70 or 5e-324 next to ordinary ones. Powers of such speeds underflow; the table must
// still come out in bounded time and to SPEC's accuracy (these once halved without end).

import fc from "fast-check";
import { describe, expect, it } from "vitest";
import { buildContour, generate, type Contour, type ViaPoint } from "../../../src/core/index.ts";
import { arcLengthPieceCount } from "../../../src/core/internal.ts";
import { modestViaPoint, viaPoint } from "../../support/viaArbitraries.ts";

function expectAccurate(contour: Contour): void {
  const L = contour.length;
  expect(Number.isFinite(L)).toBe(true);
  if (L === 0) return;
  for (let j = 0; j < 20; j++) {
    const s = (j / 20) * L;
    expect(Math.abs(contour.lengthAt(contour.tAtLength(s)) - s)).toBeLessThanOrEqual(1e-9 * L);
  }
}

describe("arc length of via points set by hand", () => {
  it("handles a loop that barely moves: its length scales with its values", () => {
    const unit = buildContour([{ x: 0, y: 0, vx: 0, vy: 0, ax: 0, ay: 1 }], 10);
    const tiny = buildContour([{ x: 0.324, y: 0, vx: 0, vy: 0, ax: 0, ay: 1e-71 }], 10);
    expect(tiny.length / unit.length).toBeCloseTo(1e-71 / 1, 80);
    expect(Math.abs(tiny.length / (unit.length * 1e-71) - 1)).toBeLessThan(1e-12);
    expect(arcLengthPieceCount(tiny)).toBeLessThan(1000);
    expectAccurate(tiny);
    const subnormal = buildContour([{ x: 0, y: 0, vx: 5e-324, vy: 0, ax: 0, ay: -5e-324 }], 1);
    // Its true length is a few multiples of 5e-324, the smallest double: the pieces round to 0
    // or to that spacing. What matters is that it is built, quickly and finite.
    expect(subnormal.length).toBeGreaterThanOrEqual(0);
    expect(subnormal.length).toBeLessThan(1e-321);
    expect(arcLengthPieceCount(subnormal)).toBeLessThan(1000);
  });

  it("handles a coordinate at 1e-68 where the other stalls", () => {
    const via: ViaPoint[] = [
      {
        x: 4.827252948326487e-43,
        y: 4.8233719951183186e-209,
        vx: -8.2505671429339e-41,
        vy: 2.1384174601520322e-78,
        ax: 2.3746098179582458e-281,
        ay: 2.621924238781542e-195,
      },
      {
        x: -2.226065511728669e-225,
        y: 5.225208839485032e-62,
        vx: -3.1133822454017394e-77,
        vy: 9.511608001003584e-292,
        ax: 1.1509190451343848e-210,
        ay: -1.3992906872017861e-231,
      },
      { x: 178, y: 5.855518843004841e-261, vx: -765, vy: 445, ax: -435, ay: -558 },
      {
        x: 1.4978951297199771e-155,
        y: -7.144206939822139e-24,
        vx: -1.6850026100853172e-271,
        vy: 3.281845027193084e-34,
        ax: 4.207029330884647e-56,
        ay: 2.2896286657466792e-228,
      },
      {
        x: 0.1,
        y: 1.8859225201580256e-71,
        vx: 2.8746904223746225e-67,
        vy: 1.0188810283296782e-293,
        ax: 1000000,
        ay: -5e-324,
      },
      {
        x: -19.36952530500469,
        y: 4.0948707550153465e-167,
        vx: -4.582360811847412e-95,
        vy: 8.832859378702588e-187,
        ax: -15,
        ay: 909,
      },
      {
        x: 9.525337933727417e-9,
        y: 1.224729415725229e-77,
        vx: 2.9701674411642966e-80,
        vy: -1.0973834972838224e-286,
        ax: -1.6213393993582309e-158,
        ay: -9.604376350847752e-69,
      },
      {
        x: -1.31562378848614e-14,
        y: -5.032437664839766e-291,
        vx: -2.6327564487636124e-252,
        vy: -3.1779735487048737e-69,
        ax: 2.4075409592693295e-247,
        ay: 1.782607177115435e-75,
      },
    ];
    const contour = buildContour(via, 4);
    expect(arcLengthPieceCount(contour)).toBeLessThan(10_000);
    expectAccurate(contour);
  });

  it("builds any via points in range in bounded time, to SPEC's accuracy", () => {
    fc.assert(
      fc.property(
        fc.array(fc.oneof(viaPoint, modestViaPoint), { minLength: 1, maxLength: 6 }),
        fc.constantFrom(0.001, 1, 10, 1000),
        (via, T) => {
          const contour = generate({ stepSize: T }, "s", via).contour;
          // Bounded work, counted rather than timed: a runaway halving makes millions of pieces
          // (2^52 at worst), while a subnormal value next to ordinary ones can take some 2·10^4.
          expect(arcLengthPieceCount(contour)).toBeLessThan(100_000);
          expectAccurate(contour);
        },
      ),
      {
        numRuns: 300,
        // Found by fast-check: a stall at each end of a segment 558 long, whose speed near w = 1 is
        // rounding noise where no septic is monotone; its pieces, each far shorter than the
        // tolerance, halved to 221 906 before they took a straight line.
        examples: [
          [
            [
              { x: 558, y: 1 / 3, vx: 0, vy: 0, ax: 0, ay: 0.1 },
              { x: 0, y: 0, vx: 0, vy: 0, ax: 0, ay: 0 },
            ],
            1,
          ],
        ],
      },
    );
  });
});
