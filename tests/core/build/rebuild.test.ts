// The incremental rebuild (replaceViaPoints, withViaPoints): whatever moves, the result is the
// full build's to the bit: the same toJSON bytes, the same samples, the same data in every array.

import fc from "fast-check";
import { describe, expect, it } from "vitest";
import {
  buildContour,
  contourFromData,
  contourTransfer,
  generate,
  generatedFromData,
  generatedTransfer,
  replaceViaPoints,
  samplePointsAtFractions,
  toJSON,
  withViaPoints,
  type Contour,
  type Generated,
  type ViaPoint,
} from "../../../src/core/index.ts";
import { params, seed } from "../../support/arbitraries.ts";
import { modestViaPoint, viaPoint } from "../../support/viaArbitraries.ts";

const U = Float64Array.from({ length: 300 }, (_, k) => (k * 0.618033988749895) % 1);

/** Equal to the bit: every array of the data, the samples, time and length both ways. */
function expectSameContour(a: Contour, b: Contour): void {
  const da = contourTransfer(a).data;
  const db = contourTransfer(b).data;
  expect(da.count).toBe(db.count);
  expect(da.bounds).toEqual(db.bounds);
  const ta = da.arcLength;
  const tb = db.arcLength;
  expect(ta.length).toBe(tb.length);
  expect(ta.inverseTolerance).toBe(tb.inverseTolerance);
  for (const [x, y] of [
    [da.viaPoints, db.viaPoints],
    [da.coef, db.coef],
    [ta.firstPiece, tb.firstPiece],
    [ta.pieceLength, tb.pieceLength],
    [ta.records, tb.records],
    [ta.grid, tb.grid],
    [ta.toleranceRange, tb.toleranceRange],
  ] as const) {
    expect(x.length).toBe(y.length);
    expect(
      Buffer.from(x.buffer, x.byteOffset, x.byteLength).equals(Buffer.from(y.buffer, y.byteOffset, y.byteLength)),
    ).toBe(true);
  }
  const oa = new Float64Array(600);
  const ob = new Float64Array(600);
  samplePointsAtFractions(a, U, oa);
  samplePointsAtFractions(b, U, ob);
  expect(Buffer.from(oa.buffer).equals(Buffer.from(ob.buffer))).toBe(true);
  for (const u of U.subarray(0, 40)) {
    expect(Object.is(a.lengthAt(u * a.period), b.lengthAt(u * b.period))).toBe(true);
    expect(Object.is(a.tAtLength(u * a.length), b.tAtLength(u * b.length))).toBe(true);
  }
}

function expectSameResult(a: Generated, b: Generated): void {
  expect(toJSON(a)).toBe(toJSON(b));
  expect(a.edited).toBe(b.edited);
  expectSameContour(a.contour, b.contour);
}

/** A change to one via point: a nudge as a drag makes it, or anything at all. */
const change = fc.record({
  at: fc.nat(),
  kind: fc.constantFrom("nudge", "any", "field"),
  point: fc.oneof(modestViaPoint, viaPoint),
  field: fc.constantFrom("x", "y", "vx", "vy", "ax", "ay"),
  by: fc.double({ min: -50, max: 50, noNaN: true }),
});

function apply(via: readonly ViaPoint[], c: { at: number; kind: string; point: ViaPoint; field: string; by: number }) {
  const next = via.slice();
  const i = c.at % via.length;
  const f = c.field as keyof ViaPoint;
  if (c.kind === "any") next[i] = c.point;
  else if (c.kind === "field") next[i] = { ...via[i], [f]: c.point[f] };
  else next[i] = { ...via[i], [f]: Math.max(-1e6, Math.min(1e6, via[i][f] + c.by)) };
  return next;
}

describe("withViaPoints", () => {
  it("equals a full build, bit for bit, at random edits (copying or reusing)", () => {
    fc.assert(
      fc.property(
        params(12),
        seed,
        fc.array(change, { minLength: 1, maxLength: 3 }),
        fc.boolean(),
        (p, s, changes, reuse) => {
          let current = generate(p, s);
          let via = current.viaPoints;
          for (const c of changes) {
            via = apply(via, c);
            current = withViaPoints(current, via, { reuse });
            expectSameResult(current, generate(p, s, via));
          }
        },
      ),
      { numRuns: 150 },
    );
  });

  it("follows a long drag at n = 200 with reuse, each step the full build's", () => {
    const p = { viaPointCount: 200 };
    let current = generate(p, "drag");
    let via = current.viaPoints;
    for (let step = 0; step < 25; step++) {
      const i = (step * 37) % 200;
      via = via.map((q, k) => (k === i ? { ...q, x: q.x + 3.25 * step, vy: q.vy - step } : q));
      current = withViaPoints(current, via, { reuse: true });
    }
    expectSameResult(current, generate(p, "drag", via));
  });

  it("recuts untouched segments whose tolerance range a big move leaves", () => {
    // Moving one point a million units multiplies L: every tolerance comparison is in play.
    const g = generate({ viaPointCount: 40 }, "far");
    const via = g.viaPoints.map((q, k) => (k === 7 ? { ...q, x: 1e6, vx: -1e6 } : q));
    expectSameResult(withViaPoints(g, via), generate(g.params, g.seed, via));
    const back = g.viaPoints.map((q) => q);
    expectSameResult(withViaPoints(withViaPoints(g, via), back), generate(g.params, g.seed, back));
  });

  it("handles the wrap (via point 0 ends the last segment), n = 1 and n = 2", () => {
    for (const n of [1, 2, 3]) {
      const g = generate({ viaPointCount: n }, `wrap-${n}`);
      for (const i of [0, n - 1]) {
        const via = g.viaPoints.map((q, k) => (k === i ? { ...q, y: q.y + 11, ax: -3 } : q));
        expectSameResult(withViaPoints(g, via), generate(g.params, g.seed, via));
      }
    }
  });

  it("is a full build when the count changes, and keeps the seed's random stream", () => {
    const g = generate({ viaPointCount: 4, randPointCount: 5 }, "count");
    const more = [...g.viaPoints, { x: 1, y: 2, vx: 3, vy: 4, ax: 5, ay: 6 }];
    expectSameResult(withViaPoints(g, more), generate(g.params, g.seed, more));
    expectSameResult(withViaPoints(g, more.slice(0, 2)), generate(g.params, g.seed, more.slice(0, 2)));
  });

  it("rebuilds a contour that crossed a Worker boundary (no rebuild cache yet)", () => {
    const g = generatedFromData(structuredClone(generatedTransfer(generate({ viaPointCount: 9 }, "worker")).data));
    const via = g.viaPoints.map((q, k) => (k === 4 ? { ...q, x: q.x - 40 } : q));
    expectSameResult(withViaPoints(g, via), generate(g.params, g.seed, via));
    expectSameResult(withViaPoints(g, via, { reuse: true }), generate(g.params, g.seed, via));
  });

  it("returns an edited result even when nothing moved; the same one when it was edited already", () => {
    const g = generate({}, "same");
    const edited = withViaPoints(g, g.viaPoints);
    expect(edited.edited).toBe(true);
    expect(edited.contour).toBe(g.contour);
    expect(
      withViaPoints(
        edited,
        edited.viaPoints.map((q) => ({ ...q })),
      ),
    ).toBe(edited);
    expect(toJSON(edited)).toBe(toJSON(generate(g.params, g.seed, g.viaPoints)));
  });

  it("leaves previous as it was, unless asked to reuse it, which spends it, saying so", () => {
    const g = generate({ viaPointCount: 6 }, "spend");
    const before = toJSON(g);
    const via = g.viaPoints.map((q, k) => (k === 2 ? { ...q, x: q.x + 1 } : q));
    withViaPoints(g, via);
    expect(toJSON(g)).toBe(before);
    const next = withViaPoints(g, via, { reuse: true });
    expect(() => g.contour.pointAt(1)).toThrow(/replaceViaPoints or withViaPoints with reuse/);
    expect(() => toJSON(g)).toThrow(TypeError);
    expect(() => withViaPoints(g, via)).toThrow(/transferred/);
    expectSameResult(next, generate(g.params, g.seed, via));
  });

  it("checks its arguments like generate", () => {
    const g = generate({}, "args");
    expect(() => withViaPoints(null as never, g.viaPoints)).toThrow(
      /^previous must be the result of generate, got null$/,
    );
    expect(() => withViaPoints({ ...g, contour: {} as Contour }, g.viaPoints)).toThrow(/contour must be a contour/);
    expect(() => withViaPoints(g, [])).toThrow(/^viaPoints must hold 1 to 10000 via points, got 0$/);
    expect(() => withViaPoints(g, [{ ...g.viaPoints[0], x: 2e6 }])).toThrow(RangeError);
    expect(() => withViaPoints(g, g.viaPoints, { reuse: "yes" } as never)).toThrow(
      /^options\.reuse must be true or false, got "yes"$/,
    );
    expect(() => withViaPoints(g, g.viaPoints, 5 as never)).toThrow(/^options must be an object/);
  });
});

describe("replaceViaPoints", () => {
  it("equals buildContour of the changed via points, bit for bit", () => {
    fc.assert(
      fc.property(
        fc.array(modestViaPoint, { minLength: 1, maxLength: 10 }),
        fc.array(change, { minLength: 1, maxLength: 4 }),
        (via, changes) => {
          const contour = buildContour(via, 4);
          let next = via;
          const list = changes.map((c) => {
            next = apply(next, c);
            const index = c.at % via.length;
            return { index, point: next[index] };
          });
          expectSameContour(replaceViaPoints(contour, list), buildContour(next, 4));
        },
      ),
      { numRuns: 100 },
    );
  });

  it("lets a later change of the same index win, keeps −0 as buildContour does, and returns the contour when nothing changes", () => {
    const via = [
      { x: 0, y: 0, vx: 10, vy: 0, ax: 0, ay: 1 },
      { x: 30, y: 20, vx: 0, vy: -10, ax: 0, ay: 0 },
      { x: 60, y: -5, vx: 5, vy: 5, ax: 1, ay: 1 },
    ];
    const contour = buildContour(via, 2);
    expect(replaceViaPoints(contour, [])).toBe(contour);
    expect(replaceViaPoints(contour, [{ index: 1, point: { ...via[1] } }])).toBe(contour);
    const twice = replaceViaPoints(contour, [
      { index: 1, point: { ...via[1], x: 99 } },
      { index: 1, point: { ...via[1], x: 31 } },
    ]);
    expectSameContour(twice, buildContour([via[0], { ...via[1], x: 31 }, via[2]], 2));
    const negative = replaceViaPoints(contour, [{ index: 0, point: { ...via[0], x: -0 } }]);
    expect(Object.is(negative.viaPoints[0].x, -0)).toBe(true);
    expect(negative.viaPoints[2]).toBe(contour.viaPoints[2]);
    expectSameContour(negative, buildContour([{ ...via[0], x: -0 }, via[1], via[2]], 2));
  });

  it("names the change, the field and the range of a bad one, and changes nothing", () => {
    const contour = buildContour([{ x: 0, y: 0, vx: 1, vy: 0, ax: 0, ay: 0 }], 1);
    const p = contour.viaPoints[0];
    const cases: [unknown, ErrorConstructor, RegExp][] = [
      ["x", TypeError, /^changes must be an array of \{ index, point \}, got "x"$/],
      [[null], TypeError, /^changes\[0\] must be an object \{ index, point \}, got null$/],
      [[{ index: "0", point: p }], TypeError, /^changes\[0\]\.index must be a whole number from 0 to 0, got "0"$/],
      [[{ index: 1, point: p }], RangeError, /^changes\[0\]\.index must be a whole number from 0 to 0, got 1$/],
      [[{ index: 0.5, point: p }], RangeError, /got 0\.5$/],
      [[{ index: 0, point: 3 }], TypeError, /^changes\[0\]\.point must be an object/],
      [
        [{ index: 0, point: { ...p, vy: "1" } }],
        TypeError,
        /^changes\[0\]\.point\.vy must be a number from -1000000000 to 1000000000, got "1"$/,
      ],
      [
        [
          { index: 0, point: p },
          { index: 0, point: { ...p, ax: NaN } },
        ],
        RangeError,
        /^changes\[1\]\.point\.ax .* got NaN$/,
      ],
    ];
    for (const [changes, kind, message] of cases) {
      expect(() => replaceViaPoints(contour, changes as never)).toThrow(kind);
      expect(() => replaceViaPoints(contour, changes as never)).toThrow(message);
    }
    expect(contour.pointAt(0.5)).toEqual(buildContour([p], 1).pointAt(0.5));
  });

  it("reuses a contour rehydrated by contourFromData as well", () => {
    const via = generate({ viaPointCount: 7 }, "rehydrate").viaPoints;
    const copy = contourFromData(structuredClone(contourTransfer(buildContour(via, 10)).data));
    const point = { ...via[6], y: via[6].y + 2 };
    const next = replaceViaPoints(copy, [{ index: 6, point }], { reuse: true });
    expectSameContour(next, buildContour([...via.slice(0, 6), point], 10));
    expect(() => copy.length && copy.pointAt(0)).toThrow(/transferred/);
  });
});
