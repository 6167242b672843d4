// handTrack: a track whose via points were set by hand keeps the format's track object in its
// files (keys, start pose, trackStats' verdict, no attempts), the writers take it, and it reads
// back as its keys and its via points. Validity is reported, never enforced.

import { describe, expect, it } from "vitest";
import {
  fromJSON,
  generate,
  generateTrack,
  handTrack,
  toJSON,
  toTrackSVG,
  toTumCSV,
  trackStart,
  trackStats,
} from "../../../src/core/index.ts";

const drawn = generateTrack({ viaPointCount: 8 }, "alpha", { width: 20, gap: 10 });
const moved = drawn.viaPoints.map((p, i) => (i === 2 ? { ...p, y: p.y + 3 } : p));
const edited = generate(drawn.params, "alpha", moved);

describe("handTrack", () => {
  it("adds the track object a drawn track has, without attempts, judged by trackStats", () => {
    const t = handTrack(edited, { width: 20, gap: 10 });
    expect(t.contour).toBe(edited.contour);
    expect(t.track.attempts).toBeUndefined();
    const stats = trackStats(edited.contour, { width: 20, gap: 10 });
    expect(t.track.stats).toEqual(stats);
    expect(t.track.start).toEqual(trackStart(edited.contour, stats.maxCurvature));
    const doc = JSON.parse(toJSON(t));
    expect(doc.track).toEqual({ width: 20, gap: 10, start: t.track.start });
    expect(doc.query).toMatch(/&track=20&gap=10&via=/);
    const read = fromJSON(toJSON(t));
    expect(read.track).toEqual({ width: 20, gap: 10 });
    expect(read.viaPoints).toEqual(moved);
  });

  it("reports a broken condition rather than refusing, and the writers take it", () => {
    const wide = handTrack(edited, { width: 400, gap: 10, kmax: 0.01 });
    expect(wide.track.stats.fails).not.toBeNull();
    expect(wide.track.kmax).toBe(0.01);
    expect(toTumCSV(wide)).toContain('# quintic-loops track "alpha"');
    expect(toTrackSVG(wide)).toContain("<svg");
  });

  it("refuses what is no loop, bad keys, and a loop of length 0, naming them", () => {
    expect(() => handTrack(null as never, { width: 1 })).toThrow(/handTrack expects the result of generate/);
    expect(() => handTrack(edited, { width: -1 })).toThrow(/-1/);
    const still = generate({}, "s", [{ x: 0, y: 0, vx: 0, vy: 0, ax: 0, ay: 0 }]);
    expect(() => handTrack(still, { width: 1 })).toThrow(/length 0 has no track/);
  });
});
