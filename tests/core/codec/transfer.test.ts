// Contours and Generated results across a Worker boundary: structuredClone with a transfer list
// is what postMessage does, so a clone that rehydrates to the same bits is a worker that would.

import { readFileSync } from "node:fs";
import vm from "node:vm";
import { describe, expect, it } from "vitest";
import {
  buildContour,
  contourFromData,
  contourTransfer,
  evenlySpacedPoints,
  flattenContour,
  generate,
  generatedFromData,
  generatedTransfer,
  naiveRandomPoints,
  randomPoints,
  samplePointsAtFractions,
  samplePointsAtTimeFractions,
  toJSON,
  toSVG,
  type Contour,
  type ContourData,
  type GeneratedData,
} from "../../../src/core/index.ts";
import { GOLDEN_CASES } from "../../golden/cases.ts";

const golden = JSON.parse(readFileSync(new URL("../../golden/v1.json", import.meta.url), "utf8")) as {
  cases: { seed: string; params: object; json: unknown }[];
};

/** The bytes of the numbers: equal only if every one is the same double (−0 and NaN included). */
function bits(values: ArrayLike<number>): Buffer {
  return Buffer.from(Float64Array.from(values).buffer);
}

/** Every sampler's output over a spread of t and s, as one array of numbers. */
function samples(c: Contour): Float64Array {
  const out: number[] = [c.length, c.period, c.viaPointCount, c.stepSize];
  out.push(c.bounds.minX, c.bounds.minY, c.bounds.maxX, c.bounds.maxY);
  for (const p of c.viaPoints) out.push(p.x, p.y, p.vx, p.vy, p.ax, p.ay);
  for (let i = 0; i < c.viaPointCount; i++) out.push(...c.segmentCoefficients(i).x, ...c.segmentCoefficients(i).y);
  const xy = new Float64Array(2);
  for (let k = 0; k < 400; k++) {
    const t = ((k * 0.6180339887498949) % 3) * c.period - c.period;
    const s = ((k * 0.41421356237309503) % 3) * c.length - c.length;
    const p = c.pointAt(t);
    const v = c.velocityAt(t);
    const a = c.accelerationAt(t);
    const q = c.pointAtLength(s);
    out.push(p.x, p.y, v.x, v.y, a.x, a.y, c.lengthAt(t), c.tAtLength(s), q.x, q.y);
    out.push(c.writePointAtLength(s, xy, 0), xy[0], xy[1]);
    c.writePointAt(t, xy, 0);
    out.push(xy[0], xy[1]);
  }
  const fractions = Float64Array.from({ length: 2000 }, (_, k) => (k * 0.7548776662466927) % 1);
  const batch = new Float64Array(2 * fractions.length);
  samplePointsAtFractions(c, fractions, batch);
  for (const v of batch) out.push(v);
  samplePointsAtTimeFractions(c, fractions, batch);
  for (const v of batch) out.push(v);
  const size = Math.max(1, c.bounds.maxX - c.bounds.minX, c.bounds.maxY - c.bounds.minY);
  const line = flattenContour(c, 1e-4 * size);
  out.push(line.count);
  for (const v of [...line.xy, ...line.t]) out.push(v);
  for (const p of [...evenlySpacedPoints(c, 64), ...randomPoints(c, 20, "r"), ...naiveRandomPoints(c, 20, "r")]) {
    out.push(p.x, p.y, p.t, p.s);
  }
  return Float64Array.from(out);
}

/** postMessage(data, transfer), as the receiving side sees it. */
function post<T>({ data, transfer }: { data: T; transfer: ArrayBuffer[] }): T {
  return structuredClone(data, { transfer });
}

describe("generatedTransfer / generatedFromData", () => {
  it.each(golden.cases.map((c, k) => [k, c] as const))(
    "golden case %i: the rehydrated result's JSON is the golden file's, to the byte",
    (_, { seed, params, json }) => {
      const received = generatedFromData(post(generatedTransfer(generate(params, seed))));
      expect(toJSON(received)).toBe(`${JSON.stringify(json, null, 2)}\n`);
    },
  );

  it("gives bit-identical samplers, SVG and random points for every golden case", () => {
    for (const { seed, params } of GOLDEN_CASES) {
      const original = generate(params, seed);
      const received = generatedFromData(post(generatedTransfer(generate(params, seed))));
      expect(bits(samples(received.contour)).equals(bits(samples(original.contour)))).toBe(true);
      const b = original.contour.bounds;
      const tolerance = Math.max(0.05, 1e-4 * Math.max(b.maxX - b.minX, b.maxY - b.minY));
      expect(toSVG(received.contour, { tolerance, showViaPoints: true, randomPoints: received.randomPoints })).toBe(
        toSVG(original.contour, { tolerance, showViaPoints: true, randomPoints: original.randomPoints }),
      );
      expect(received.randomPoints).toEqual(original.randomPoints);
      expect(received.viaPoints).toBe(received.contour.viaPoints);
      expect(Object.isFrozen(received) && Object.isFrozen(received.params)).toBe(true);
    }
  });

  it("really transfers: the sender's buffers are detached and its contour is refused, saying why", () => {
    const g = generate({ viaPointCount: 6, randPointCount: 3 }, "sender");
    const sent = generatedTransfer(g);
    expect(sent.transfer.length).toBeGreaterThanOrEqual(8);
    expect(new Set(sent.transfer).size).toBe(sent.transfer.length);
    const received = post(sent);
    for (const buffer of sent.transfer) expect(buffer.byteLength).toBe(0);
    expect(sent.data.contour.coef.length).toBe(0);
    expect(received.contour.coef.length).toBe(72);
    expect(() => flattenContour(g.contour, 1)).toThrow(/transferred to another thread.*contourFromData/);
    expect(() => toJSON(g)).toThrow(TypeError);
    expect(() => generatedFromData(sent.data)).toThrow(
      /data\.contour\.viaPoints .* got 0 \(its buffer was transferred/,
    );
  });

  it("refuses bad data with the field and the expected value", () => {
    const fresh = (): GeneratedData => structuredClone(generatedTransfer(generate({ viaPointCount: 3 }, "bad")).data);
    const refuse = (change: (d: Record<string, unknown>) => void, kind: ErrorConstructor, message: RegExp) => {
      const d = fresh() as unknown as Record<string, unknown>;
      change(d);
      expect(() => generatedFromData(d as unknown as GeneratedData)).toThrow(kind);
      expect(() => generatedFromData(d as unknown as GeneratedData)).toThrow(message);
    };
    expect(() => generatedFromData(null as never)).toThrow(/data must be the data of generatedTransfer, got null/);
    refuse((d) => (d.formatVersion = 2), RangeError, /data\.formatVersion must be 1, got 2/);
    refuse((d) => (d.seed = ""), RangeError, /data\.seed must be 1 to 64 characters long, got 0/);
    refuse((d) => (d.seed = 7), TypeError, /data\.seed must be a string/);
    refuse((d) => delete (d.params as Record<string, unknown>).maxY, TypeError, /data\.params\.maxY .* got undefined/);
    refuse(
      (d) => ((d.params as Record<string, unknown>).stepSize = 11),
      RangeError,
      /data\.params\.stepSize must equal data\.contour\.stepSize = 10, got 11/,
    );
    refuse(
      (d) => ((d.params as Record<string, unknown>).viaPointCount = 4),
      RangeError,
      /data\.params\.viaPointCount must equal data\.contour\.count = 3, got 4/,
    );
    refuse(
      (d) => (d.randomPoints = new Float64Array(4)),
      RangeError,
      /data\.randomPoints must be a Float64Array of 4 × randPointCount = 8 numbers, got 4/,
    );
    refuse((d) => (d.randomPoints = [1, 2, 3, 4, 5, 6, 7, 8]), TypeError, /data\.randomPoints must be a Float64Array/);
    refuse(
      (d) => ((d.randomPoints as Float64Array)[5] = NaN),
      RangeError,
      /data\.randomPoints\[5\] must be a finite number, got NaN/,
    );
    refuse(
      (d) => ((d.contour as ContourData & { count: unknown }).count = 4),
      RangeError,
      /data\.contour\.viaPoints must be a Float64Array of 24 numbers, got 18/,
    );
    expect(() => generatedTransfer({} as never)).toThrow(/result must be the result of generate\(params, seed\)/);
  });
});

describe("contourTransfer / contourFromData", () => {
  const build = () => buildContour(generate({ viaPointCount: 8, stepSize: 2.5 }, "contour-only").viaPoints, 2.5);

  it("rehydrates a posted contour, bit-identical, and spends the sender's", () => {
    const sender = build();
    const reference = samples(build());
    const sent = contourTransfer(sender);
    const received = contourFromData(post(sent));
    expect(bits(samples(received)).equals(bits(reference))).toBe(true);
    for (const buffer of sent.transfer) expect(buffer.byteLength).toBe(0);
    expect(() => sender.pointAtLength(1)).toThrow();
    expect(() => samplePointsAtFractions(sender, new Float64Array(1), new Float64Array(2))).toThrow(/transferred/);
  });

  it("leaves the sender usable when the data is copied, not transferred", () => {
    const sender = build();
    const copy = contourFromData(structuredClone(contourTransfer(sender).data));
    expect(bits(samples(copy)).equals(bits(samples(sender)))).toBe(true);
  });

  it("refuses bad data with the field and the expected value", () => {
    const fresh = () => structuredClone(contourTransfer(build()).data) as unknown as Record<string, unknown>;
    const table = (d: Record<string, unknown>) => d.arcLength as Record<string, unknown>;
    const refuse = (change: (d: Record<string, unknown>) => void, kind: ErrorConstructor, message: RegExp) => {
      const d = fresh();
      change(d);
      expect(() => contourFromData(d as unknown as ContourData)).toThrow(kind);
      expect(() => contourFromData(d as unknown as ContourData)).toThrow(message);
    };
    expect(() => contourFromData(undefined as never)).toThrow(
      /data must be contour data from contourTransfer, got undefined/,
    );
    expect(() => contourFromData([] as never)).toThrow(TypeError);
    refuse((d) => (d.count = "8"), TypeError, /data\.count must be a whole number from 1 to 10000, got "8"/);
    refuse((d) => (d.count = 0), RangeError, /data\.count must be a whole number from 1 to 10000, got 0/);
    refuse((d) => (d.stepSize = 0), RangeError, /data\.stepSize must be a number from 0\.001 to 10000, got 0/);
    refuse((d) => delete d.coef, TypeError, /data\.coef must be a Float64Array of 96 numbers, got undefined/);
    refuse(
      (d) => (d.coef = new Float32Array(96)),
      TypeError,
      /data\.coef must be a Float64Array of 96 numbers, got a Float32Array of 96/,
    );
    refuse(
      (d) => (d.coef = new Float64Array(95)),
      RangeError,
      /data\.coef must be a Float64Array of 96 numbers, got 95/,
    );
    refuse(
      (d) => ((d.viaPoints as Float64Array)[3] = NaN),
      RangeError,
      /data\.viaPoints\[3\] must be a number from -1000000000 to 1000000000, got NaN/,
    );
    refuse(
      (d) => ((d.coef as Float64Array)[7] = Infinity),
      RangeError,
      /data\.coef\[7\] must be a finite number, got Infinity/,
    );
    refuse((d) => (d.bounds = null), TypeError, /data\.bounds must be a box/);
    refuse(
      (d) => ((d.bounds as Record<string, number>).maxX = -1e9),
      RangeError,
      /data\.bounds\.maxX must be a finite number of at least minX/,
    );
    refuse((d) => delete d.arcLength, TypeError, /data\.arcLength must be an arc-length table, got undefined/);
    refuse(
      (d) => (table(d).length = -1),
      RangeError,
      /data\.arcLength\.length must be a finite number of at least 0, got -1/,
    );
    refuse(
      (d) => (table(d).firstPiece = new Float64Array(9)),
      TypeError,
      /data\.arcLength\.firstPiece must be a Int32Array of 9 numbers/,
    );
    refuse(
      (d) => ((table(d).firstPiece as Int32Array)[2] = 0),
      RangeError,
      /data\.arcLength\.firstPiece\[2\] must exceed/,
    );
    refuse(
      (d) => (table(d).records = new Float64Array(11)),
      RangeError,
      /data\.arcLength\.records must be a Float64Array of \d+ numbers, got 11/,
    );
    refuse(
      (d) => ((table(d).records as Float64Array)[4] = NaN),
      RangeError,
      /data\.arcLength\.records\[4\] must be a finite number, got NaN/,
    );
    refuse(
      (d) => ((table(d).records as Float64Array)[2] = 12),
      RangeError,
      /data\.arcLength\.records\[2\] must be 0 \(segment 0's offset\), got 12/,
    );
    refuse(
      (d) => (table(d).records as Float64Array).fill(0, -11),
      RangeError,
      /must be Infinity \(the sentinel\), got 0/,
    );
    refuse(
      (d) => ((table(d).grid as Int32Array)[0] = 5),
      RangeError,
      /data\.arcLength\.grid\[0\] must be a record offset \(a multiple of 11/,
    );
    refuse(
      (d) => (table(d).inverseTolerance = NaN),
      RangeError,
      /data\.arcLength\.inverseTolerance must be a finite number of at least 0, got NaN/,
    );
    refuse(
      (d) => ((table(d).toleranceRange as Float64Array)[1] = 0),
      RangeError,
      /data\.arcLength\.toleranceRange\[0…1\] must hold/,
    );
    expect(() => contourTransfer({} as never)).toThrow(/contour must be a contour from buildContour or generate/);
  });

  it("records per segment the tolerances for which its pieces stay the same", () => {
    const { arcLength: t, count } = contourTransfer(build()).data;
    expect(t.toleranceRange.length).toBe(2 * count);
    for (let i = 0; i < count; i++) {
      expect(t.toleranceRange[2 * i]).toBeLessThanOrEqual(t.inverseTolerance);
      expect(t.toleranceRange[2 * i + 1]).toBeGreaterThan(t.inverseTolerance);
    }
  });
});

describe("checkContour", () => {
  const contour = generate({ viaPointCount: 5 }, "shape").contour;

  it("accepts rehydrated contours and contours whose data comes from another realm", () => {
    const rehydrated = contourFromData(structuredClone(contourTransfer(contour).data));
    expect(toJSON({ ...generate({ viaPointCount: 5 }, "shape"), contour: rehydrated })).toBe(
      toJSON(generate({ viaPointCount: 5 }, "shape")),
    );
    expect(flattenContour(rehydrated, 0.1).count).toBe(flattenContour(contour, 0.1).count);

    // A copy of the data made of another realm's arrays (an iframe, a second bundle): instanceof
    // fails on them, the shape check does not.
    const foreign = vm.runInNewContext(
      `const copy = (v) =>
        ArrayBuffer.isView(v)
          ? new globalThis[Object.prototype.toString.call(v).slice(8, -1)](v)
          : v !== null && typeof v === "object"
            ? Object.fromEntries(Object.entries(v).map(([k, x]) => [k, copy(x)]))
            : v;
      copy(data)`,
      { data: contourTransfer(contour).data },
    ) as ContourData;
    expect(foreign.coef instanceof Float64Array).toBe(false);
    const fromThere = contourFromData(foreign);
    expect(bits(samples(fromThere)).equals(bits(samples(contour)))).toBe(true);
    const sameSymbol = vm.runInNewContext('Symbol.for("quintic-loops/contour-data/v1")');
    const lookalike = Object.create(Object.getPrototypeOf(contour), { [sameSymbol]: { value: foreign } }) as Contour;
    const out = new Float64Array(2);
    const reference = new Float64Array(2);
    samplePointsAtFractions(lookalike, Float64Array.of(0.3), out);
    samplePointsAtFractions(contour, Float64Array.of(0.3), reference);
    expect(bits(out).equals(bits(reference))).toBe(true);
  });

  it("refuses fakes with the message it always gave", () => {
    const message = /contour must be a contour from buildContour or generate, got/;
    const duck = {
      ...contour,
      viaPoints: contour.viaPoints,
      pointAt: contour.pointAt.bind(contour),
      pointAtLength: contour.pointAtLength.bind(contour),
    };
    for (const fake of [null, 7, {}, duck, Object.create(Object.getPrototypeOf(contour)), { [Symbol("x")]: 1 }]) {
      expect(() => flattenContour(fake as never, 1)).toThrow(TypeError);
      expect(() => flattenContour(fake as never, 1)).toThrow(message);
    }
    const broken = Object.create(null, { [Symbol.for("quintic-loops/contour-data/v1")]: { value: { count: 2 } } });
    expect(() => evenlySpacedPoints(broken, 3)).toThrow(message);
  });
});
