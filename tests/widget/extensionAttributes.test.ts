// The widget's track (issue 17) and retiming (issue 18) attributes in Node: read by the share
// link's rules, so `<quintic-loop track="20" vmax="30">` and `?track=20&vmax=30` mean the same
// loop with the same sentences; pacing turns "retimed" by itself with limits; the query the
// widget writes is the link's, and the properties read the values in use.

import { describe, expect, it } from "vitest";
import { parseQuery } from "../../src/core/index.ts";
import { queryOf, readAttributes } from "../../src/widget/attributes.ts";

const read = (attributes: Record<string, string>) =>
  readAttributes(
    (name) => attributes[name] ?? null,
    () => "fresh-seed-10",
  );

const CASES: Record<string, string>[] = [
  { seed: "t-1", n: "6", track: "20", gap: "10" },
  { seed: "t-1", n: "6", track: "20", kmax: "0.05" },
  { seed: "t-1", n: "6", track: "-5" },
  { seed: "t-1", n: "6", track: "20", gap: "wide", kmax: "0" },
  { seed: "t-1", n: "2", track: "20" },
  { seed: "t-1", n: "6", track: "700" },
  { seed: "t-1", n: "6", gap: "3" },
  { seed: "r-1", vmax: "30", alat: "9.81", along: "3" },
  { seed: "r-1", vmax: "30", alat: "9.81", along: "3", adec: "5", grip: "ellipse" },
  { seed: "r-1", vmax: "0" },
  { seed: "r-1", vmax: "NaN", alat: "2" },
  { seed: "r-1", vmax: "30", grip: "ellipse" },
  { seed: "r-1", alat: "9.81" },
];

describe("track and retiming attributes", () => {
  it("read as a share link reads the same keys: the same track, limits and sentences", () => {
    for (const attributes of CASES) {
      const link = parseQuery(new URLSearchParams(attributes));
      const { config, problems } = read(attributes);
      expect(config.track, JSON.stringify(attributes)).toEqual(link.track);
      expect(config.retime, JSON.stringify(attributes)).toEqual(link.retime);
      expect(problems, JSON.stringify(attributes)).toEqual(link.problems);
      // What the widget writes (contour-change, Open in app) reads back to the same loop.
      const again = parseQuery(queryOf(config));
      expect(again.track).toEqual(link.track);
      expect(again.retime).toEqual(link.retime);
      expect(again.problems).toEqual([]);
    }
  });

  it("paces by the retimed lap when there are limits, unless pacing says otherwise", () => {
    expect(read({ vmax: "30" }).config.display.pacing).toBe("retimed");
    expect(read({ vmax: "30", pacing: "length" }).config.display.pacing).toBe("length");
    expect(read({}).config.display.pacing).toBe("time");
    const lonely = read({ pacing: "Retimed" });
    expect(lonely.config.display.pacing).toBe("time");
    expect(lonely.problems).toEqual([
      'pacing="retimed" needs the limits of a retimed lap (a top speed vmax); using time',
    ]);
    const bad = read({ vmax: "-1", pacing: "retimed" });
    expect(bad.config.retime).toBeNull();
    expect(bad.config.display.pacing).toBe("time");
    expect(bad.problems).toHaveLength(2);
  });

  it("turns morph off for a track, saying why (the loops between seeds are no tracks)", () => {
    const { config, problems } = read({ seed: "t-1", n: "6", track: "20", morph: "8s" });
    expect(config.track).toEqual({ width: 20, gap: 0 });
    expect(config.display.morph).toBeNull();
    expect(problems).toEqual([
      "morph is off for a track: the loops between seeds are not tracks (allowed: morph without track)",
    ]);
    expect(read({ seed: "t-1", morph: "8s" }).config.display.morph).toBe(8);
  });
});
