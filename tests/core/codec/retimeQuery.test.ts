// SPEC.md's retiming keys in share links (vmax, alat, along, adec, grip): written as the keys
// that differ from their defaults, in SPEC's order, shortest round-trip decimals; read never
// throwing, a sentence for each value ignored, naming it and what is allowed.

import fc from "fast-check";
import { describe, expect, it } from "vitest";
import { parseQuery, toQuery, type RetimeLimits } from "../../../src/core/index.ts";
import { checkRetimeLimits } from "../../../src/core/retime/limits.ts";

const limitValue = fc.oneof(
  fc.constantFrom(1e-9, 1e9, 0.1, 9.81, 1 / 3, 1e-9 + 2e-24, 1e9 - 1e-7),
  fc.double({ min: 1e-9, max: 1e9, noNaN: true }),
);

const limitsArb: fc.Arbitrary<RetimeLimits> = fc
  .record(
    {
      vmax: limitValue,
      alat: limitValue,
      along: limitValue,
      adec: limitValue,
      grip: fc.constantFrom("box" as const, "ellipse" as const),
    },
    { requiredKeys: ["vmax"] },
  )
  .filter((l) => l.grip !== "ellipse" || (l.alat !== undefined && l.along !== undefined));

/** The link with these keys exactly as written (no URL encoding in the way). */
const read = (keys: Record<string, string>) => parseQuery(new URLSearchParams({ seed: "s", ...keys }));

describe("share links with retiming limits", () => {
  it("round-trips any valid limits to the bit, meaning what they meant", () => {
    fc.assert(
      fc.property(limitsArb, (limits) => {
        const query = toQuery({ viaPointCount: 7 }, "s", null, { retime: limits });
        const parsed = parseQuery(query);
        expect(parsed.problems).toEqual([]);
        expect(parsed.params.viaPointCount).toBe(7);
        expect(checkRetimeLimits(parsed.retime)).toEqual(checkRetimeLimits(limits));
        for (const key of ["vmax", "alat", "along"] as const) {
          expect(Object.is(parsed.retime![key], limits[key])).toBe(true);
        }
      }),
      { numRuns: 300 },
    );
  });

  it("writes only what differs from the defaults, in SPEC's order, after the parameters and before via", () => {
    const via = [{ x: 1, y: 2, vx: 3, vy: 4, ax: 5, ay: 6 }];
    expect(
      toQuery({ stepSize: 2 }, "s", via, { retime: { vmax: 30, alat: 9.81, along: 3, adec: 5, grip: "ellipse" } }),
    ).toBe("seed=s&n=1&T=2&vmax=30&alat=9.81&along=3&adec=5&grip=ellipse&via=1,2,3,4,5,6");
    expect(toQuery({}, "s", null, { retime: { vmax: 30, along: 3, adec: 3, grip: "box" } })).toBe(
      "seed=s&vmax=30&along=3",
    );
    expect(toQuery({}, "s", null, { retime: { vmax: 1e-9, adec: 1e9 } })).toBe("seed=s&vmax=1e-9&adec=1000000000");
    expect(toQuery({}, "s", null, { retime: null })).toBe("seed=s");
    expect(toQuery({}, "s")).toBe("seed=s");
  });

  it("reads no limits from a link without the keys", () => {
    expect(parseQuery("seed=s&n=4").retime).toBeNull();
    expect(parseQuery("?seed=s&vmax=30&alat=9.81&grip=ellipse&along=2").retime).toEqual({
      vmax: 30,
      alat: 9.81,
      along: 2,
      grip: "ellipse",
    });
    expect(parseQuery("https://example.org/?seed=s&vmax=%2030%20").retime).toEqual({ vmax: 30 });
  });

  it.each([
    [
      { vmax: "0" },
      "vmax (top speed) must be a number from 1e-9 to 1000000000, got 0; ignored, the loop keeps its own timing",
    ],
    [{ vmax: "-3" }, "vmax (top speed) must be a number from 1e-9 to 1000000000, got -3; ignored"],
    [{ vmax: "fast" }, 'vmax (top speed) must be a number from 1e-9 to 1000000000, got "fast"; ignored'],
    [{ vmax: "" }, 'vmax (top speed) must be a number from 1e-9 to 1000000000, got ""; ignored'],
    [{ vmax: "Infinity" }, 'got "Infinity"; ignored'],
    [{ vmax: "0x10" }, 'got "0x10"; ignored'],
    [{ vmax: "2e9" }, "got 2000000000; ignored"],
    [{ vmax: "NaN" }, 'got "NaN"; ignored'],
  ])("ignores a bad vmax %o with its sentence: no retiming", (keys, sentence) => {
    const parsed = read(keys);
    expect(parsed.retime).toBeNull();
    expect(parsed.problems).toHaveLength(1);
    expect(parsed.problems[0]).toContain(sentence);
  });

  it("ignores a bad alat, along or adec alone, keeping the rest", () => {
    const parsed = read({ vmax: "30", alat: "-1", along: "big", adec: "1e10" });
    expect(parsed.retime).toEqual({ vmax: 30 });
    expect(parsed.problems).toEqual([
      "alat (lateral acceleration limit) must be a number from 1e-9 to 1000000000, got -1; ignored, no alat",
      'along (forward acceleration limit) must be a number from 1e-9 to 1000000000, got "big"; ignored, no along',
      "adec (braking limit) must be a number from 1e-9 to 1000000000, got 10000000000; ignored, no adec",
    ]);
  });

  it("ignores the other keys without a valid vmax, saying why", () => {
    expect(read({ alat: "9.81", grip: "box" }).problems).toEqual([
      "alat, grip ignored: retiming applies only with a top speed vmax, and vmax is absent",
    ]);
    const bad = read({ vmax: "0", along: "3" });
    expect(bad.retime).toBeNull();
    expect(bad.problems[1]).toBe("along ignored: retiming applies only with a top speed vmax, and vmax is not valid");
  });

  it("falls back to box grip for an unknown grip or an ellipse without both axes", () => {
    const unknown = read({ vmax: "30", grip: "round" });
    expect(unknown.retime).toEqual({ vmax: 30 });
    expect(unknown.problems).toEqual(['grip must be "box" or "ellipse", got "round"; using grip=box']);
    const half = read({ vmax: "30", alat: "9.81", grip: "ellipse" });
    expect(half.retime).toEqual({ vmax: 30, alat: 9.81 });
    expect(half.problems[0]).toBe(
      "grip=ellipse needs both alat and along (the ellipse's axes); along missing: give it or use grip=box; using grip=box",
    );
    expect(read({ vmax: "30", grip: "box" })).toMatchObject({ retime: { vmax: 30 }, problems: [] });
  });

  it("uses the first of a key given twice", () => {
    const parsed = parseQuery("seed=s&vmax=30&vmax=40");
    expect(parsed.retime).toEqual({ vmax: 30 });
    expect(parsed.problems).toEqual(['"vmax" is given more than once; using the first']);
  });

  it("never throws, and what it reads retime accepts", () => {
    const text = fc.oneof(fc.string(), limitValue.map(String), fc.constantFrom("ellipse", "box", "", "-0", "1e-10"));
    fc.assert(
      fc.property(fc.dictionary(fc.constantFrom("vmax", "alat", "along", "adec", "grip"), text), (keys) => {
        const parsed = read(keys);
        if (parsed.retime !== null) expect(() => checkRetimeLimits(parsed.retime)).not.toThrow();
        else expect(keys.vmax === undefined || parsed.problems.length > 0).toBe(true);
      }),
      { numRuns: 500 },
    );
  });

  it("refuses to write bad limits, with the sentence", () => {
    expect(() => toQuery({}, "s", null, { retime: { vmax: 0 } })).toThrow(
      "vmax (top speed) must be a number from 1e-9 to 1000000000, got 0",
    );
    expect(() => toQuery({}, "s", null, { retime: { vmax: 3, grip: "ellipse" } })).toThrow(
      "grip=ellipse needs both alat and along",
    );
  });
});
