// SPEC.md's trajectory and coefficient tables: the sampler's rows, the time-scaling identities,
// and the CSV and JSON forms read back.

import { describe, expect, it } from "vitest";
import {
  generate,
  sampleTrajectory,
  toCoefficientCSV,
  toTrajectoryCSV,
  toTrajectoryJSON,
  trajectoryCSVChunks,
  trajectoryJSONChunks,
  TRAJECTORY_COLUMNS,
  type Trajectory,
} from "../../../src/core/index.ts";
import { writeShortest } from "../../../src/core/export/shortestDecimal.ts";

const SPEC_HEADER = "t,s,x,y,vx,vy,ax,ay,jx,jy,speed,curvature";

describe("sampleTrajectory", () => {
  const { contour } = generate({ viaPointCount: 6 }, "trajectory");

  it("by time: rows at t = k·n·T/m, each value pointAt's, velocityAt's … to the bit", () => {
    const m = 997;
    const table = sampleTrajectory(contour, { count: m, by: "time" });
    expect(table.count).toBe(m);
    expect(table.duration).toBe(contour.period);
    for (let k = 0; k < m; k++) {
      const t = k * (contour.period / m);
      expect(table.t[k]).toBe(t);
      const p = contour.pointAt(t);
      const v = contour.velocityAt(t);
      const a = contour.accelerationAt(t);
      const j = contour.jerkAt(t);
      expect([table.x[k], table.y[k], table.vx[k], table.vy[k]]).toEqual([p.x, p.y, v.x, v.y]);
      expect([table.ax[k], table.ay[k], table.jx[k], table.jy[k]]).toEqual([a.x, a.y, j.x, j.y]);
      expect(table.speed[k]).toBe(Math.sqrt(v.x * v.x + v.y * v.y));
      expect(table.curvature[k]).toBe(contour.curvatureAt(t));
    }
  });

  it("by time: s within 1e-10 of lengthAt, rising, at any row count and step size", () => {
    for (const [n, T, m, v] of [
      [6, 10, 20_000, 500],
      [3, 0.01, 7, 500],
      [1, 100, 333, 0],
      [5, 10, 5000, 0], // stalls at every via point
      [40, 10, 1000, 500],
    ] as const) {
      const c = generate({ viaPointCount: n, stepSize: T, velThresh: v }, `s-${n}-${m}`).contour;
      const table = sampleTrajectory(c, { count: m, by: "time" });
      for (let k = 0; k < m; k++) {
        const exact = c.lengthAt(table.t[k]);
        expect(Math.abs(table.s[k] - exact)).toBeLessThanOrEqual(1e-10 * exact);
        if (k > 0) expect(table.s[k]).toBeGreaterThanOrEqual(table.s[k - 1]);
      }
    }
  });

  it("by length: rows at s = k·L/m, at tAtLength(s) and pointAtLength(s)", () => {
    const m = 500;
    const table = sampleTrajectory(contour, { count: m, by: "length" });
    for (let k = 0; k < m; k++) {
      const s = (k * contour.length) / m;
      expect(table.s[k]).toBe(s);
      expect(table.t[k]).toBe(contour.tAtLength(s));
      const p = contour.pointAtLength(s);
      expect([table.x[k], table.y[k]]).toEqual([p.x, p.y]);
    }
  });

  it("rescales time for a lap duration exactly: v·q, a·q², j·q³; x, y, s, curvature unchanged", () => {
    for (const by of ["time", "length"] as const) {
      const plain = sampleTrajectory(contour, { count: 300, by });
      const D = 17.25;
      const timed = sampleTrajectory(contour, { count: 300, by, duration: D });
      const q = contour.period / D;
      expect(timed.duration).toBe(D);
      for (let k = 0; k < 300; k++) {
        expect(timed.t[k]).toBe(plain.t[k] * (D / contour.period));
        for (const name of ["x", "y", "s", "curvature"] as const) expect(timed[name][k]).toBe(plain[name][k]);
        expect([timed.vx[k], timed.vy[k]]).toEqual([plain.vx[k] * q, plain.vy[k] * q]);
        expect([timed.ax[k], timed.ay[k]]).toEqual([plain.ax[k] * (q * q), plain.ay[k] * (q * q)]);
        expect([timed.jx[k], timed.jy[k]]).toEqual([plain.jx[k] * (q * q * q), plain.jy[k] * (q * q * q)]);
        expect(timed.speed[k]).toBeCloseTo(plain.speed[k] * q, 9);
      }
    }
  });

  it("leaves curvature empty (NaN) exactly where the speed is 0", () => {
    const still = generate({ minX: 5, maxX: 5, minY: 7, maxY: 7, velThresh: 0, accThresh: 0 }, "still").contour;
    const table = sampleTrajectory(still, { count: 10, by: "length" });
    expect([...table.speed]).toEqual(new Array(10).fill(0));
    expect([...table.curvature].every(Number.isNaN)).toBe(true);
    const stall = generate({ viaPointCount: 4, velThresh: 0 }, "stall").contour;
    const rows = sampleTrajectory(stall, { count: 8, by: "time" }); // rows at the via points
    for (let k = 0; k < 8; k++) expect(Number.isNaN(rows.curvature[k])).toBe(rows.speed[k] === 0);
    expect(rows.speed[0]).toBe(0);
  });

  it("checks its arguments, naming the option, the value and the range", () => {
    expect(() => sampleTrajectory(contour, { count: 0, by: "time" })).toThrow(
      /count must be a whole number from 1 to 10000000, got 0/,
    );
    expect(() => sampleTrajectory(contour, { count: 1.5, by: "time" })).toThrow(RangeError);
    expect(() => sampleTrajectory(contour, { count: "9" as never, by: "time" })).toThrow(TypeError);
    expect(() => sampleTrajectory(contour, { count: 1e7 + 1, by: "time" })).toThrow(RangeError);
    expect(() => sampleTrajectory(contour, { count: 5, by: "arc" as never })).toThrow(
      /by must be "time" or "length", got "arc"/,
    );
    expect(() => sampleTrajectory(contour, { count: 5, by: "time", duration: 0 })).toThrow(/duration must be/);
    expect(() => sampleTrajectory(contour, { count: 5, by: "time", duration: Infinity })).toThrow(RangeError);
    expect(() => sampleTrajectory(contour, { count: 5, by: "time", duration: "1" as never })).toThrow(TypeError);
    expect(() => sampleTrajectory({} as never, { count: 5, by: "time" })).toThrow(/contour must be a contour/);
    expect(() => sampleTrajectory(contour, null as never)).toThrow(/options must be an object/);
  });
});

/** Reads a CSV back into columns, "" as NaN. */
function readCSV(text: string): { header: string; rows: number[][] } {
  const [header, ...lines] = text.trimEnd().split("\n");
  return { header, rows: lines.map((line) => line.split(",").map((cell) => (cell === "" ? NaN : Number(cell)))) };
}

function expectRows(rows: (number | null)[][], table: Trajectory): void {
  expect(rows).toHaveLength(table.count);
  rows.forEach((row, k) => {
    expect(row).toHaveLength(12);
    TRAJECTORY_COLUMNS.forEach((name, c) => {
      const want = table[name][k];
      if (Number.isNaN(want)) expect(row[c] === null || Number.isNaN(row[c])).toBe(true);
      else expect(row[c]).toBe(want);
    });
  });
}

describe("toTrajectoryCSV and toTrajectoryJSON", () => {
  const g = generate({ viaPointCount: 5, velThresh: 0 }, "table"); // with stalls: empty cells
  const options = { count: 2000, by: "time", duration: 12.5 } as const;
  const table = sampleTrajectory(g.contour, options);

  it("writes SPEC's header and columns, numbers that read back to the same doubles", () => {
    expect(TRAJECTORY_COLUMNS.join(",")).toBe(SPEC_HEADER);
    const csv = toTrajectoryCSV(g.contour, options);
    const { header, rows } = readCSV(csv);
    expect(header).toBe(SPEC_HEADER);
    expectRows(rows, table);
    // Shortest round-trip decimals: what String() writes; an empty cell for the stalls.
    expect(csv.split("\n")[1].split(",")[0]).toBe("0");
    expect(csv).toMatch(/,\n/);
    const line = csv.split("\n")[7].split(",");
    line.forEach((cell, c) => {
      const v = table[TRAJECTORY_COLUMNS[c]][6];
      expect(cell).toBe(Number.isNaN(v) ? "" : String(v));
    });
  });

  it("writes SPEC's JSON document, null for an empty curvature", () => {
    const doc = JSON.parse(toTrajectoryJSON(g, options));
    expect(Object.keys(doc)).toEqual(["formatVersion", "seed", "params", "columns", "rows"]);
    expect(doc).toMatchObject({ formatVersion: 1, seed: "table", params: g.params, columns: [...TRAJECTORY_COLUMNS] });
    expectRows(doc.rows, table);
    expect(doc.rows.some((row: unknown[]) => row[11] === null)).toBe(true);
  });

  it("gives the same text in chunks (for tables too long for one string)", () => {
    const chunks = [...trajectoryCSVChunks(g.contour, { count: 10_000, by: "length" })];
    expect(chunks.length).toBeGreaterThan(2);
    expect(chunks.join("")).toBe(toTrajectoryCSV(g.contour, { count: 10_000, by: "length" }));
    expect([...trajectoryJSONChunks(g, { count: 5000, by: "time" })].join("")).toBe(
      toTrajectoryJSON(g, { count: 5000, by: "time" }),
    );
    // Arguments are checked at the call, not when the first chunk is asked for.
    expect(() => trajectoryCSVChunks(g.contour, { count: -1, by: "time" })).toThrow(RangeError);
    expect(() => toTrajectoryJSON({} as never, { count: 1, by: "time" })).toThrow(
      /result must be the result of generate/,
    );
  });

  it("takes the Generated result as the JSON does, and still (deprecated) a contour: the same text", () => {
    const fromResult = toTrajectoryCSV(g, options);
    expect(fromResult).toBe(toTrajectoryCSV(g.contour, options));
    expect([...trajectoryCSVChunks(g, options)].join("")).toBe(fromResult);
    expect(() => toTrajectoryCSV({ seed: "x", contour: {} } as never, options)).toThrow(/contour must be a contour/);
    expect(() => toTrajectoryCSV(null as never, options)).toThrow(
      "result must be the result of generate(params, seed) (or, deprecated, a contour), got null",
    );
  });

  it("writes a one-row table", () => {
    const { rows } = readCSV(toTrajectoryCSV(g.contour, { count: 1, by: "length" }));
    expect(rows).toHaveLength(1);
    expect(rows[0].slice(0, 4)).toEqual([0, 0, g.viaPoints[0].x, g.viaPoints[0].y]);
  });
});

describe("writeShortest (the tables' number writer)", () => {
  const bytes = new Uint8Array(64);
  const decoder = new TextDecoder();
  const text = (v: number) => decoder.decode(bytes.subarray(0, writeShortest(v, bytes, 0)));
  const view = new DataView(new ArrayBuffer(8));

  it("writes what String() writes, for doubles of every kind", () => {
    const values: number[] = [0, -0, 1, -1, 0.1, 0.5, 1 / 3, 2 / 3, 1e-6, 1e-7, 1e15, 1e21, 123.456, 5e-324];
    values.push(Number.MAX_VALUE, 2 ** 52, 2 ** 53 + 2, 4.35, 0.000001234, 999999999999999.9, 100, 1e14);
    for (let k = -8; k < 17; k++) for (const f of [1, 1 + 2 ** -52, 1 - 2 ** -53, 3, 7.5]) values.push(f * 10 ** k);
    let state = 12345;
    const next = () => (state = (Math.imul(state, 1103515245) + 12345) >>> 0);
    for (let j = 0; j < 200_000; j++) {
      // random significands at exponents from 1e-7 to 1e16, and short decimals
      view.setUint32(0, ((1000 + (next() % 80)) << 20) | (next() & 0xfffff));
      view.setUint32(4, next());
      values.push(view.getFloat64(0), -view.getFloat64(0), Number(((next() % 1e6) / 1000).toFixed(3)));
    }
    const wrong = values.filter((v) => text(v) !== (Object.is(v, -0) ? "0" : String(v)));
    expect(wrong).toEqual([]);
  });
});

describe("toCoefficientCSV", () => {
  it("holds segmentCoefficients, two rows a segment, t0 = i·T (SPEC's coefficient table)", () => {
    const { contour } = generate({ viaPointCount: 7, stepSize: 2.5 }, "coefficients");
    const [header, ...lines] = toCoefficientCSV(contour).trimEnd().split("\n");
    expect(header).toBe("segment,axis,t0,T,c0,c1,c2,c3,c4,c5");
    expect(lines).toHaveLength(14);
    for (let i = 0; i < 7; i++) {
      const c = contour.segmentCoefficients(i);
      for (const [r, axis] of [
        [0, "x"],
        [1, "y"],
      ] as const) {
        const cells = lines[2 * i + r].split(",");
        expect(cells.slice(0, 2)).toEqual([String(i), axis]);
        expect(cells.slice(2).map(Number)).toEqual([i * 2.5, 2.5, ...c[axis]]);
      }
    }
    expect(() => toCoefficientCSV(null as never)).toThrow(TypeError);
  });
});
