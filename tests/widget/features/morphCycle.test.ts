// The widget's morph mode in Node: the attribute's grammar and range, and the cycle itself
// (morphCycle.ts has no DOM): it reaches each seed's exact loop, in the order its seed gives.

import { describe, expect, it } from "vitest";
import { generate, toJSON, toQuery, type Generated } from "../../../src/core/index.ts";
import { morphSeedAt } from "../../../src/core/internal.ts";
import { readAttributes } from "../../../src/widget/attributes.ts";
import { MAX_MORPH_VIA_POINTS, MorphCycle } from "../../../src/widget/features/morphCycle.ts";
import { expectC2 } from "../../support/contourChecks.ts";

const read = (attributes: Record<string, string>) =>
  readAttributes(
    (name) => attributes[name] ?? null,
    () => "fresh-seed-10",
  );

const RANGE = '(allowed: a time from 0.5s to 3600s such as "8s", or off)';

describe("the morph attribute", () => {
  it("reads seconds or milliseconds, a bare attribute as 8 s, and off", () => {
    expect(read({}).config.display.morph).toBeNull();
    expect(read({ morph: "8s" }).config.display.morph).toBe(8);
    expect(read({ morph: " 2.5S " }).config.display.morph).toBe(2.5);
    expect(read({ morph: "12" }).config.display.morph).toBe(12);
    expect(read({ morph: "1500ms" }).config.display.morph).toBe(1.5);
    expect(read({ morph: "" }).config.display.morph).toBe(8);
    expect(read({ morph: "off" }).config.display.morph).toBeNull();
    expect(read({ morph: "8s" }).problems).toEqual([]);
  });

  it("turns a bad or out-of-range value off, naming it and the range", () => {
    for (const bad of ["abc", "-1s", "0.1s", "4000s", "8 s", "1e3s", "NaN"]) {
      const { config, problems } = read({ morph: bad });
      expect(config.display.morph).toBeNull();
      expect(problems).toEqual([`morph=${JSON.stringify(bad)} is not a morph time; using off ${RANGE}`]);
    }
  });
});

/** A cycle driven frame by frame, recording what it shows. */
function driven(seed: string, seconds: number | null, params = {}) {
  const shown: { generated: Generated; retimed: boolean; query: string | null }[] = [];
  const warnings: string[] = [];
  const cycle = new MorphCycle({
    show: (generated, retime, query) => shown.push({ generated, retimed: retime !== null, query }),
    warn: (message) => warnings.push(message),
  });
  const config = read({ seed, ...params }).config;
  cycle.configure(seconds, config, generate(config.params, config.seed, config.viaPoints), true);
  return { cycle, shown, warnings };
}

describe("MorphCycle", () => {
  it("reaches the seeds morphSeedAt gives, each as generate makes it, through C² frames", () => {
    const { cycle, shown } = driven("cycle-start", 1);
    expect(cycle.active).toBe(true);
    // 60 frames a second for 3.5 s: three morphs of 1 s.
    for (let k = 0; k <= 210; k++) cycle.frame(1000 + (k * 1000) / 60);
    const reached = shown.filter((s) => s.query !== null);
    expect(reached.map((s) => s.query)).toEqual([1, 2, 3].map((k) => toQuery({}, morphSeedAt("cycle-start", k))));
    reached.forEach((s, i) =>
      expect(toJSON(s.generated)).toBe(toJSON(generate({}, morphSeedAt("cycle-start", i + 1)))),
    );
    // Only the first frame of each leg moves the point to the loop's rotated start.
    expect(shown.filter((s) => s.retimed).length).toBeLessThanOrEqual(4);
    expect(shown[0].retimed).toBe(true);
    const between = shown.filter((s) => s.query === null);
    expect(between.length).toBeGreaterThan(150);
    for (const s of between.filter((_, i) => i % 10 === 0)) expectC2(s.generated.contour);
  });

  it("holds still between frames that never advance the clock, and resumes without a jump", () => {
    const { cycle, shown } = driven("cycle-still", 2);
    cycle.frame(0);
    cycle.frame(50);
    cycle.resetClock(); // paused or off screen for a minute
    cycle.frame(60_000);
    cycle.frame(60_050);
    expect(shown.filter((s) => s.query !== null)).toHaveLength(0);
  });

  it("stays off without a time, and above MAX_MORPH_VIA_POINTS with a warning", () => {
    const off = driven("cycle-off", null);
    expect(off.cycle.active).toBe(false);
    off.cycle.frame(0);
    off.cycle.frame(5000);
    expect(off.shown).toEqual([]);
    const big = driven("cycle-big", 1, { n: String(MAX_MORPH_VIA_POINTS + 1) });
    expect(big.cycle.active).toBe(false);
    expect(big.warnings).toEqual([
      `attribute morph is off for n = ${MAX_MORPH_VIA_POINTS + 1}: frames are built on the page's thread (allowed: n up to ${MAX_MORPH_VIA_POINTS})`,
    ]);
  });
});
