// SPEC.md's track keys in share links (track, gap, kmax): written after the parameters, gap only
// when not 0, kmax only when set, shortest round-trip decimals; read never throwing, a sentence for
// each value ignored naming it and its range; n 3 … 100 and a width that cannot fit refused
// before any attempt (the link is then no track); with `via`, validity is reported, not enforced.

import fc from "fast-check";
import { describe, expect, it } from "vitest";
import { generateTrack, parseQuery, toQuery } from "../../../src/core/index.ts";
import {
  correctTrackOption,
  readNumberField,
  TRACK_RULES,
  trackFitProblem,
  writeTrackQuery,
} from "../../../src/core/internal.ts";
import { DEFAULT_PARAMS } from "../../../src/core/params/params.ts";

/** The link with these keys exactly as written (no URL encoding in the way). */
const read = (keys: Record<string, string>) => parseQuery(new URLSearchParams({ seed: "s", ...keys }));

const width = fc.oneof(
  fc.constantFrom(100_000, 5e-324, 20, 1 / 3),
  fc.double({ min: 5e-324, max: 100_000, noNaN: true }),
);
const gap = fc.oneof(fc.constantFrom(0, 100_000, 10), fc.double({ min: 0, max: 100_000, noNaN: true }));
const kmax = fc.oneof(fc.constantFrom(1e6, 5e-324, 0.05), fc.double({ min: 5e-324, max: 1e6, noNaN: true }));

describe("share links with a track", () => {
  it("writes track, gap and kmax after the parameters, defaults left out", () => {
    expect(toQuery({ viaPointCount: 8 }, "s", null, { track: { width: 20, gap: 10 } })).toBe(
      "seed=s&n=8&track=20&gap=10",
    );
    expect(toQuery({}, "s", null, { track: { width: 20, gap: 0, kmax: 0.05 } })).toBe("seed=s&track=20&kmax=0.05");
    expect(toQuery({}, "s", null, { track: null })).toBe("seed=s");
    expect(toQuery({}, "s", null, { track: { width: 20, gap: 0 }, retime: { vmax: 30 } })).toBe(
      "seed=s&track=20&vmax=30",
    );
  });

  it("round-trips any valid keys to the bit on a wide enough box", () => {
    fc.assert(
      fc.property(width, gap, fc.option(kmax, { nil: undefined }), (w, g, k) => {
        const track = k === undefined ? { width: w, gap: g } : { width: w, gap: g, kmax: k };
        const params = { maxX: 1_000_000, maxY: 1_000_000 };
        const parsed = parseQuery(toQuery(params, "s", null, { track }));
        expect(parsed.problems).toEqual([]);
        expect(parsed.track).toEqual(track);
        expect(Object.isFrozen(parsed.track)).toBe(true);
      }),
    );
  });

  it("reads a link without track keys as no track", () => {
    expect(read({ n: "7" }).track).toBeNull();
  });

  it("ignores a bad width with a sentence naming it and SPEC's range, and the rest stays valid", () => {
    for (const [text, what] of [
      ["0", "0 is out of range"],
      ["-3", "-3 is out of range"],
      ["100001", "100001 is out of range"],
      ["abc", '"abc" is not a number'],
      ["1e999", "1e999 is out of range"],
      ["0x10", '"0x10" is not a number'],
    ]) {
      const parsed = read({ n: "7", track: text });
      expect(parsed.track).toBeNull();
      expect(parsed.params.viaPointCount).toBe(7);
      expect(parsed.problems).toEqual([`track=${what} (allowed: 0 < track ≤ 100000); ignored, not a track`]);
    }
    expect(read({ track: "" }).problems).toEqual([
      "track is empty (allowed: 0 < track ≤ 100000); ignored, not a track",
    ]);
  });

  it("ignores a bad gap or kmax alone, keeping the track", () => {
    const parsed = read({ track: "20", gap: "-1", kmax: "0" });
    expect(parsed.track).toEqual({ width: 20, gap: 0 });
    expect(parsed.problems).toEqual([
      "gap=-1 is out of range (allowed: 0 ≤ gap ≤ 100000); ignored, using gap=0",
      "kmax=0 is out of range (allowed: 0 < kmax ≤ 1000000); ignored, no cap",
    ]);
    expect(read({ track: "20", kmax: "2e6" }).problems).toEqual([
      "kmax=2e6 is out of range (allowed: 0 < kmax ≤ 1000000); ignored, no cap",
    ]);
  });

  it("ignores gap and kmax without a valid track, saying why", () => {
    expect(read({ gap: "10", kmax: "0.1" })).toMatchObject({
      track: null,
      problems: ["gap, kmax ignored: they apply only to a track of width track, and track is absent"],
    });
    expect(read({ track: "x", gap: "10" }).problems).toEqual([
      'track="x" is not a number (allowed: 0 < track ≤ 100000); ignored, not a track',
      "gap ignored: they apply only to a track of width track, and track is not valid",
    ]);
  });

  it("refuses n outside 3 … 100 for a track, and a width that cannot fit, before any attempt", () => {
    expect(read({ n: "2", track: "20" })).toMatchObject({
      track: null,
      params: { viaPointCount: 2 },
      problems: ["a track needs n from 3 to 100, got n=2; track ignored, not a track"],
    });
    expect(read({ n: "101", track: "20" }).problems).toEqual([
      "a track needs n from 3 to 100, got n=101; track ignored, not a track",
    ]);
    // Default bounds 800 × 600: w + g must be below 600.
    expect(read({ track: "590", gap: "10" }).problems).toEqual([
      "a track of width 590 and gap 10 cannot fit: width + gap must be less than the smaller side of the bounds, 600; track ignored, not a track",
    ]);
    expect(read({ track: "589.5", gap: "10" }).track).toEqual({ width: 589.5, gap: 10 });
    // The same verdict as generateTrack's own refusal.
    expect(() => generateTrack({}, "s", { width: 590, gap: 10 })).toThrow(/cannot fit/);
    expect(() => generateTrack({ viaPointCount: 2 }, "s", { width: 20 })).toThrow(/from 3 to 100/);
    expect(trackFitProblem(DEFAULT_PARAMS, { width: 20, gap: 10 })).toBeNull();
  });

  it("with via, keeps the track whatever n and the width: validity is reported, not enforced", () => {
    const via = "0,0,1,0,0,0;10,0,0,1,0,0";
    const parsed = read({ track: "700", via });
    expect(parsed.problems).toEqual([]);
    expect(parsed.viaPoints).toHaveLength(2);
    expect(parsed.track).toEqual({ width: 700, gap: 0 });
  });

  it("uses the first of repeated keys, like every key", () => {
    const parsed = parseQuery("seed=s&track=20&track=30");
    expect(parsed.track).toEqual({ width: 20, gap: 0 });
    expect(parsed.problems).toEqual(['"track" is given more than once; using the first']);
  });

  it("refuses bad options on writing, naming the value", () => {
    expect(() => writeTrackQuery({ width: 0, gap: 0 })).toThrow(RangeError);
    expect(() => writeTrackQuery({ width: Number.NaN, gap: 0 })).toThrow(/width/);
  });

  it("corrects a typed option by the same rules: refused, never moved", () => {
    expect(correctTrackOption("width", "25")).toEqual({ value: 25 });
    expect(correctTrackOption("width", 25)).toEqual({ value: 25 });
    expect(correctTrackOption("width", "-1")).toEqual({
      value: null,
      problem: "track=-1 is out of range (allowed: 0 < track ≤ 100000)",
    });
    expect(correctTrackOption("gap", Number.NaN).value).toBeNull();
    expect(correctTrackOption("kmax", {}).problem).toBe("kmax=a object is not a number (allowed: 0 < kmax ≤ 1000000)");
  });

  it("gives the panel's number rule an open lower end: 0 is refused and the kept value stays", () => {
    expect(readNumberField(TRACK_RULES.width, "0", 20)).toEqual({
      value: null,
      note: "track width: 0 is out of range; keeping 20 (allowed: a number above 0, up to 100000)",
    });
    expect(readNumberField(TRACK_RULES.width, "200000", 20)).toEqual({
      value: 100_000,
      note: "track width: 200000 is out of range; using 100000 (allowed: a number above 0, up to 100000)",
    });
    expect(readNumberField(TRACK_RULES.gap, "0", 5)).toEqual({ value: 0, note: null });
  });
});
