// toJSON and fileMetadata of a retimed loop: the link carries the limits and the JSON adds the
// format's `retime` object, last; without a profile every byte is format 1's as it always was.

import { describe, expect, it } from "vitest";
import { fileMetadata, fromFile, fromJSON, generate, retime, toJSON, toSVG } from "../../../src/core/index.ts";

const loop = generate({ viaPointCount: 7 }, "drive-json");
const limits = { vmax: 30, alat: 9.81, along: 4 };
const profile = retime(loop.contour, limits);

describe("a retimed loop's JSON", () => {
  it("adds the retime object last and the limits to its query; fromJSON reads them back", () => {
    const text = toJSON(loop, { retime: profile });
    const doc = JSON.parse(text);
    expect(Object.keys(doc).at(-1)).toBe("retime");
    expect(doc.retime).toEqual({ vmax: 30, alat: 9.81, along: 4, grip: "box", lapTime: profile.lapTime });
    expect(doc.query).toBe("seed=drive-json&n=7&vmax=30&alat=9.81&along=4");
    const read = fromJSON(text);
    expect(read.retime).toEqual(limits);
    expect(read.problems).toEqual([]);
    // Everything before it is the plain export's.
    const plain = JSON.parse(toJSON(loop));
    delete doc.retime;
    expect({ ...doc, query: plain.query }).toEqual(plain);
  });

  it("is format 1's to the byte without a profile (null or absent)", () => {
    expect(toJSON(loop, { retime: null })).toBe(toJSON(loop));
    expect(toJSON(loop, {})).toBe(toJSON(loop));
  });

  it("spells out an ellipse grip and keeps adec when given", () => {
    const ellipse = retime(loop.contour, { vmax: 12, alat: 5, along: 2, adec: 3, grip: "ellipse" });
    const doc = JSON.parse(toJSON(loop, { retime: ellipse }));
    expect(doc.retime).toEqual({ vmax: 12, alat: 5, along: 2, adec: 3, grip: "ellipse", lapTime: ellipse.lapTime });
    expect(fromJSON(toJSON(loop, { retime: ellipse })).retime).toEqual({
      vmax: 12,
      alat: 5,
      along: 2,
      adec: 3,
      grip: "ellipse",
    });
  });

  it("refuses what is no profile of this loop, naming it", () => {
    expect(() => toJSON(loop, { retime: { lapTime: 3 } as never })).toThrow(
      /options\.retime must be retime\(contour, limits\) of this loop, got/,
    );
    const other = retime(generate({}, "another").contour, { vmax: 5 });
    expect(() => toJSON(loop, { retime: other })).toThrow(
      /options\.retime must be retime\(contour, limits\) of this loop, got/,
    );
    expect(() => fileMetadata(loop, undefined, { retime: other })).toThrow(TypeError);
  });
});

describe("a retimed loop's files", () => {
  it("carry the limits in the link and the JSON, and an SVG opens back to them", () => {
    const metadata = fileMetadata(loop, "https://example.org/loops/?seed=x#top", { retime: profile });
    expect(metadata.link).toBe("https://example.org/loops/?seed=drive-json&n=7&vmax=30&alat=9.81&along=4");
    expect(JSON.parse(metadata.json).retime.lapTime).toBe(profile.lapTime);
    const read = fromFile(toSVG(loop.contour, { metadata }));
    expect(read.retime).toEqual(limits);
    expect(fileMetadata(loop).link).toBe("?seed=drive-json&n=7");
  });
});
