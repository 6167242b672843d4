// SPEC.md's `via` key in share links: written with the shortest round-trip decimals, read by
// SPEC's rules (ignore the whole key for a malformed tuple, naming it; clamp a value out of
// range; n follows the tuples), never throwing, whatever the text.

import fc from "fast-check";
import { describe, expect, it } from "vitest";
import {
  DEFAULT_PARAMS,
  LIMITS,
  generate,
  parseQuery,
  resolveParams,
  toQuery,
  type ViaPoint,
} from "../../../src/core/index.ts";
import { AWKWARD, sameBits, viaPoint } from "../../support/viaArbitraries.ts";

const FIELDS = ["x", "y", "vx", "vy", "ax", "ay"] as const;
const point = (x: number, y = 0, vx = 0, vy = 0, ax = 0, ay = 0): ViaPoint => ({ x, y, vx, vy, ax, ay });

/** The query with `via` exactly this text (no URL decoding in the way). */
function withVia(text: string, extra: Record<string, string> = {}) {
  return parseQuery(new URLSearchParams({ seed: "s", ...extra, via: text }));
}

describe("toQuery with via points", () => {
  it("round-trips every via point to the bit, awkward doubles and −0 included", () => {
    fc.assert(
      fc.property(fc.array(viaPoint, { minLength: 1, maxLength: 40 }), (via) => {
        const query = toQuery({}, "s", via);
        const parsed = parseQuery(query);
        expect(parsed.problems).toEqual([]);
        expect(sameBits(parsed.viaPoints!, via)).toBe(true);
        expect(parsed.params.viaPointCount).toBe(via.length);
        // And again from the page's address: `?` and all.
        expect(sameBits(parseQuery(`?${query}`).viaPoints!, via)).toBe(true);
      }),
      { numRuns: 300 },
    );
  });

  it("writes each awkward double as its shortest decimal, −0 as -0, with , and ; unescaped", () => {
    const query = toQuery({}, "s", [point(0.1, 1e-7, -0, 5e-324, 999999.9999999999, -1e6), point(1e6, 0, 0, 0, 0, 0)]);
    expect(query).toBe("seed=s&n=2&via=0.1,1e-7,-0,5e-324,999999.9999999999,-1000000;1000000,0,0,0,0,0");
    const back = parseQuery(query).viaPoints!;
    expect(Object.is(back[0].vx, -0)).toBe(true);
    expect(back[0].vy).toBe(5e-324);
  });

  it("writes n as their count, and via last", () => {
    const via = [point(1), point(2), point(3), point(4), point(5)];
    expect(toQuery({ viaPointCount: 9, stepSize: 2 }, "s", via)).toBe(
      "seed=s&T=2&via=1,0,0,0,0,0;2,0,0,0,0,0;3,0,0,0,0,0;4,0,0,0,0,0;5,0,0,0,0,0",
    );
    expect(toQuery({}, "s", null)).toBe(toQuery({}, "s"));
  });

  it("refuses what a link cannot carry, naming the limit", () => {
    const many = Array.from({ length: 1001 }, (_, i) => point(i));
    expect(() => toQuery({}, "s", many)).toThrow(RangeError);
    expect(() => toQuery({}, "s", many)).toThrow(/viaPoints must hold 1 to 1000 via points for a share link.*got 1001/);
    expect(toQuery({}, "s", many.slice(0, 1000))).toContain("via=0,0,0,0,0,0;1,");
    expect(() => toQuery({}, "s", [])).toThrow(/viaPoints must hold 1 to 1000 via points .*got 0/);
    expect(() => toQuery({}, "s", [point(2e6)])).toThrow(
      /viaPoints\[0\]\.x must be a number from -1000000 to 1000000, got 2000000/,
    );
    expect(() => toQuery({}, "s", [{ ...point(0), ay: "1" } as never])).toThrow(TypeError);
    expect(() => toQuery({}, "s", [point(NaN)])).toThrow(RangeError);
  });
});

describe("parseQuery's via", () => {
  it("is null, with no problem, when the link has none", () => {
    const parsed = parseQuery("seed=s&n=7");
    expect(parsed.viaPoints).toBeNull();
    expect(parsed.params.viaPointCount).toBe(7);
    expect(parsed.problems).toEqual([]);
  });

  it("sets n to the count of tuples, saying so when an n key disagrees", () => {
    const five = "1,2,3,4,5,6;".repeat(5).slice(0, -1);
    expect(withVia(five, { n: "5" }).problems).toEqual([]);
    const disagreeing = withVia(five, { n: "7" });
    expect(disagreeing.params.viaPointCount).toBe(5);
    expect(disagreeing.problems).toEqual(["n=7 disagrees with the 5 tuples of via; using 5"]);
    expect(withVia(five).params.viaPointCount).toBe(5);
  });

  it("ignores the whole key for a tuple of the wrong count, naming the first bad one from 0", () => {
    const parsed = withVia("1,2,3,4,5,6;1,2,3;1,2", { n: "3" });
    expect(parsed.viaPoints).toBeNull();
    expect(parsed.params.viaPointCount).toBe(3);
    expect(parsed.problems).toEqual([
      `via tuple 1 ("1,2,3") has 3 values, not 6; ignoring via (using the seed's via points)`,
    ]);
  });

  it("ignores the whole key for a value that is not a number, naming its tuple", () => {
    for (const junk of ["0x1A", "Infinity", "-Infinity", "NaN", " 1", "1 ", "1e", "½", "1_000"]) {
      const parsed = withVia(`1,2,3,4,5,6;1,2,3,4,5,${junk}`);
      expect(parsed.viaPoints).toBeNull();
      expect(parsed.params).toEqual(DEFAULT_PARAMS);
      expect(parsed.problems).toEqual([
        `via tuple 1 holds ${JSON.stringify(junk)}, which is not a number; ignoring via (using the seed's via points)`,
      ]);
    }
    expect(withVia("1,2,,4,5,6").problems).toEqual([
      "via tuple 0 has an empty value; ignoring via (using the seed's via points)",
    ]);
  });

  it("clamps a value out of range, with one sentence naming the first", () => {
    const parsed = withVia("1,2,3,4,5,2e7;1e999,0,0,0,0,-1e999");
    expect(parsed.viaPoints).toEqual([point(1, 2, 3, 4, 5, 1e6), point(1e6, 0, 0, 0, 0, -1e6)]);
    expect(parsed.problems).toEqual([
      'via tuple 0 ay="2e7" is out of range; using 1000000 (allowed: -1000000 to 1000000) (and 2 more values out of range, clamped alike)',
    ]);
  });

  it("ignores an empty key, a trailing ; and more than 1 000 tuples, saying which", () => {
    expect(withVia("").problems).toEqual(["via is empty; ignoring via (using the seed's via points)"]);
    expect(withVia("1,2,3,4,5,6;").problems).toEqual([
      "via tuple 1 is empty; ignoring via (using the seed's via points)",
    ]);
    const many = withVia(Array(1001).fill("1,2,3,4,5,6").join(";"));
    expect(many.viaPoints).toBeNull();
    expect(many.problems).toEqual([
      "via holds 1001 tuples, more than the 1000 a link may carry; ignoring via (using the seed's via points)",
    ]);
    expect(withVia(Array(1000).fill("1,2,3,4,5,6").join(";")).viaPoints).toHaveLength(1000);
  });

  it("uses the first via of several, like every key", () => {
    const parsed = parseQuery("seed=s&via=1,2,3,4,5,6&via=junk");
    expect(parsed.viaPoints).toEqual([point(1, 2, 3, 4, 5, 6)]);
    expect(parsed.problems).toEqual(['"via" is given more than once; using the first']);
  });

  it("reads a long run of digits (a backtracking grammar would not end within the test's timeout)", () => {
    expect(withVia(`${"1".repeat(100_000)}x,0,0,0,0,0`).viaPoints).toBeNull();
    expect(parseQuery(`seed=s&n=${"1".repeat(100_000)}x`).params.viaPointCount).toBe(5);
  });
});

// ---- the hostile fuzz ----------------------------------------------------------------------

/** A case and what SPEC.md says must come of it. */
interface Case {
  text: string;
  /** null: the key is ignored; else the via points' count. */
  count: number | null;
  /** The one problem expected (a pattern), or null for none. */
  problem: RegExp | null;
}

const valid = fc.oneof(
  fc.constantFrom(...AWKWARD).map((v) => (Object.is(v, -0) ? "-0" : String(v))),
  fc.double({ min: -1e6, max: 1e6, noNaN: true }).map(String),
  fc.integer({ min: -1e6, max: 1e6 }).map(String),
  fc.constantFrom("1.", ".5", "+3", "1E3", "-0", "0.000", "007", "1e-400", "-1e-400"),
);
const outOfRange = fc.constantFrom("2e6", "1e999", "-1e999", "1000000.0000001", "-1000001", "9".repeat(400), "1e308");
const junk = fc.oneof(
  fc.constantFrom(
    "0x1A",
    "0b1",
    "Infinity",
    "-Infinity",
    "NaN",
    " 1",
    "1 ",
    " ",
    "1e",
    "e5",
    "--1",
    "1.2.3",
    "+",
    ".",
    "１",
    "1_0",
    "%20",
    "∞",
  ),
  fc
    .string({ minLength: 1, maxLength: 8 })
    .filter((s) => !/^[+-]?(?:\d+(?:\.\d*)?|\.\d+)(?:[eE][+-]?\d+)?$/.test(s) && !/[,;]/.test(s)),
);
const tuple = (token: fc.Arbitrary<string>) => fc.array(token, { minLength: 6, maxLength: 6 }).map((t) => t.join(","));
const escape = (s: string) => s.replace(/[.*+?^${}()|[\]\\]/g, "\\$&");

const validCase: fc.Arbitrary<Case> = fc
  .array(
    fc.array(fc.oneof({ weight: 9, arbitrary: valid }, { weight: 1, arbitrary: outOfRange }), {
      minLength: 6,
      maxLength: 6,
    }),
    {
      minLength: 1,
      maxLength: 30,
    },
  )
  .map((tuples) => {
    const flat = tuples.flat();
    const first = flat.findIndex((t) => !(Math.abs(Number(t)) <= 1e6));
    const problem =
      first === -1
        ? null
        : new RegExp(
            `^via tuple ${Math.floor(first / 6)} ${FIELDS[first % 6]}=${escape(JSON.stringify(flat[first].length > 40 ? `${flat[first].slice(0, 40)}…` : flat[first]))} is out of range`,
          );
    return { text: tuples.map((t) => t.join(",")).join(";"), count: tuples.length, problem };
  });

const badCountCase: fc.Arbitrary<Case> = fc
  .tuple(
    fc.array(tuple(valid), { maxLength: 10 }),
    fc.integer({ min: 1, max: 12 }).filter((m) => m !== 6),
    fc.array(fc.oneof(tuple(valid), tuple(junk), fc.constant("")), { maxLength: 4 }),
  )
  .map(([before, m, after]) => {
    const bad = Array(m).fill("1").join(",");
    return {
      text: [...before, bad, ...after].join(";"),
      count: null,
      problem: new RegExp(`^via tuple ${before.length} \\(.*\\) has ${m} values, not 6; ignoring via`),
    };
  });

const emptyTupleCase: fc.Arbitrary<Case> = fc
  .tuple(fc.array(tuple(valid), { maxLength: 10 }), fc.boolean())
  .map(([before, trailing]) => ({
    // An empty tuple in the middle, or the trailing `;` that makes one at the end.
    text: trailing ? `${before.join(";")}${before.length > 0 ? ";" : ""}` : [...before, "", "1,2,3,4,5,6"].join(";"),
    count: null,
    problem:
      trailing && before.length === 0
        ? /^via is empty; ignoring via/
        : new RegExp(`^via tuple ${before.length} is empty; ignoring via`),
  }));

const junkCase: fc.Arbitrary<Case> = fc
  .tuple(
    fc.array(tuple(valid), { maxLength: 10 }),
    fc.array(valid, { minLength: 5, maxLength: 5 }),
    junk,
    fc.integer({ min: 0, max: 5 }),
  )
  .map(([before, rest, bad, at]) => {
    const fields = [...rest];
    fields.splice(at, 0, bad);
    return {
      text: [...before, fields.join(",")].join(";"),
      count: null,
      problem: new RegExp(`^via tuple ${before.length} holds .*, which is not a number; ignoring via`),
    };
  });

const tooManyCase: fc.Arbitrary<Case> = fc.integer({ min: 1001, max: 1600 }).map((k) => ({
  text: Array(k).fill("1,2,3,4,5,6").join(";"),
  count: null,
  problem: new RegExp(`^via holds ${k} tuples, more than the 1000 a link may carry; ignoring via`),
}));

const hugeCase: fc.Arbitrary<Case> = fc.constantFrom<Case>(
  { text: "1".repeat(10_240), count: null, problem: /^via tuple 0 \(.*\) has 1 values, not 6/ },
  { text: `${"9".repeat(10_000)},0,0,0,0,0`, count: 1, problem: /^via tuple 0 x=.* is out of range; using 1000000/ },
  { text: "1,".repeat(5_000), count: null, problem: /^via tuple 0 \(.*\) has 5001 values, not 6/ },
  { text: ";".repeat(10_000), count: null, problem: /^via holds 10001 tuples/ },
  { text: "1,2,3,4,5,6;".repeat(850).slice(0, -1), count: 850, problem: null },
  { text: "", count: null, problem: /^via is empty/ },
);

// 10 kB of anything: no oracle for the outcome, only for its validity.
const noise: fc.Arbitrary<Case> = fc
  .oneof(
    fc.string({ minLength: 0, maxLength: 10_240 }),
    fc.string({ unit: fc.constantFrom("1", "2", ".", "e", "-", ",", ";", " ", "x"), minLength: 0, maxLength: 10_240 }),
  )
  .map((text) => ({ text, count: -1, problem: null }));

describe("parseQuery's via under a hostile fuzz", () => {
  it("always gives a valid state and SPEC's problem (1 000 cases)", () => {
    fc.assert(
      fc.property(
        fc.oneof(
          { weight: 4, arbitrary: validCase },
          { weight: 3, arbitrary: badCountCase },
          { weight: 2, arbitrary: emptyTupleCase },
          { weight: 3, arbitrary: junkCase },
          { weight: 1, arbitrary: tooManyCase },
          { weight: 1, arbitrary: hugeCase },
          { weight: 2, arbitrary: noise },
        ),
        ({ text, count, problem }) => {
          const parsed = withVia(text);
          // A valid state, whatever came in.
          expect(() => resolveParams(parsed.params)).not.toThrow();
          expect(parsed.seed).toBe("s");
          const via = parsed.viaPoints;
          if (via !== null) {
            expect(via.length).toBeGreaterThanOrEqual(1);
            expect(via.length).toBeLessThanOrEqual(LIMITS.maxLinkViaPoints);
            expect(parsed.params.viaPointCount).toBe(via.length);
            expect(via.every((p) => FIELDS.every((k) => Math.abs(p[k]) <= 1e6))).toBe(true);
            // And the link it makes again reads back to the same points, with nothing to say.
            expect(sameBits(parseQuery(toQuery(parsed.params, "s", via)).viaPoints!, via)).toBe(true);
          } else {
            expect(parsed.params).toEqual(DEFAULT_PARAMS);
            expect(parsed.problems).toHaveLength(1);
            expect(parsed.problems[0]).toMatch(/ignoring via \(using the seed's via points\)$/);
          }
          if (count === -1) return;
          expect(via === null ? null : via.length).toBe(count);
          if (problem === null) expect(parsed.problems).toEqual([]);
          else {
            expect(parsed.problems).toHaveLength(1);
            expect(parsed.problems[0]).toMatch(problem);
          }
        },
      ),
      { numRuns: 1000 },
    );
  });

  it("gives via points that generate takes as they are", () => {
    const parsed = withVia("1,2,3,4,5,2e7;-0,1e-7,5e-324,0.1,-1e6,1e999;10,20,30,40,50,60");
    expect(() => generate(parsed.params, parsed.seed!, parsed.viaPoints)).not.toThrow();
    expect(generate(parsed.params, parsed.seed!, parsed.viaPoints).contour.viaPointCount).toBe(3);
  });
});
