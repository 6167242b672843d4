// A track's files remember the track: its JSON export adds the `track` object and a query with
// the track keys, its file metadata's link carries them, fromJSON and fromFile read them back,
// the embed snippets pass them on; a loop without a track keeps every byte it had.

import { describe, expect, it } from "vitest";
import {
  embedSnippets,
  fileMetadata,
  fromFile,
  fromJSON,
  generate,
  generateTrack,
  parseQuery,
  toJSON,
  toSVG,
  toTrackJSON,
} from "../../../src/core/index.ts";

const track = generateTrack({ viaPointCount: 8 }, "remembered", { width: 20, gap: 10, kmax: 0.5 });

describe("a track's JSON", () => {
  it("adds the track object last and a query that reads back to the same track", () => {
    const doc = JSON.parse(toJSON(track));
    expect(Object.keys(doc).at(-1)).toBe("track");
    expect(doc.track).toEqual({
      width: 20,
      gap: 10,
      kmax: 0.5,
      attempts: track.track.attempts,
      start: { ...track.track.start },
    });
    const parsed = parseQuery(doc.query);
    expect(parsed.track).toEqual({ width: 20, gap: 10, kmax: 0.5 });
    const again = generateTrack(parsed.params, parsed.seed!, parsed.track!);
    expect(toJSON(again)).toBe(toJSON(track));
    expect(toTrackJSON(track)).toBe(toJSON(track));
  });

  it("is read back by fromJSON to the same track, and a bad track object is a sentence", () => {
    const read = fromJSON(toJSON(track));
    expect(read.problems).toEqual([]);
    expect(read.viaPoints).toBeNull();
    expect(read.track).toEqual({ width: 20, gap: 10, kmax: 0.5 });
    expect(toJSON(generateTrack(read.params!, read.seed!, read.track!))).toBe(toJSON(track));
    const bad = JSON.parse(toJSON(track));
    bad.track.width = -3;
    const refused = fromJSON(JSON.stringify(bad));
    expect(refused.track).toBeNull();
    expect(refused.problems[0]).toMatch(/-3 is out of range \(allowed: 0 < track ≤ 100000\); ignored, not a track/);
    bad.track = "wide";
    expect(fromJSON(JSON.stringify(bad)).problems[0]).toBe('track must be an object, got "wide"; ignored');
  });

  it("leaves a loop without a track as it was", () => {
    const loop = generate({ viaPointCount: 8 }, "remembered");
    const doc = JSON.parse(toJSON(loop));
    expect(doc.track).toBeUndefined();
    expect(doc.query).toBe("seed=remembered&n=8");
    expect(fromJSON(toJSON(loop)).track).toBeNull();
  });
});

describe("a track's picture and embed", () => {
  it("keeps the track keys in the file's link and JSON, so fromFile gives the track back", () => {
    const metadata = fileMetadata(track, "https://example.org/loops/");
    expect(metadata.link).toBe("https://example.org/loops/?seed=remembered&n=8&track=20&gap=10&kmax=0.5");
    const svg = toSVG(track.contour, { metadata });
    const read = fromFile(svg);
    expect(read.from).toBe("json");
    expect(read.track).toEqual({ width: 20, gap: 10, kmax: 0.5 });
  });

  it("passes the track keys and the driving limits to the widget and the frame", () => {
    const { script, iframe } = embedSnippets("seed=a&n=8&track=20&gap=10&vmax=30&alat=9.81", "https://example.org/");
    expect(script).toContain('<quintic-loop seed="a" n="8" track="20" gap="10" vmax="30" alat="9.81">');
    expect(iframe).toContain("embed.html?seed=a&amp;n=8&amp;track=20&amp;gap=10&amp;vmax=30&amp;alat=9.81");
  });
});
