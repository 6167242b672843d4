// A recorded lap's tags read back by fromFile: a WebM's SimpleTags (as Mediabunny writes them,
// Tags after the Clusters) and an MP4's udta (ilst items and QuickTime ©-strings). Hostile
// files (sizes past the end, unknown sizes, 64-bit sizes, no moov) give a sentence, never a throw
// or a hang.

import { describe, expect, it } from "vitest";
import { fromFile, generate, toJSON, type ParsedFile } from "../../../src/core/index.ts";
import { readVideoComment } from "../../../src/core/codec/videoTags.ts";

const utf8 = (text: string) => [...new TextEncoder().encode(text)];
const LINK = "https://example.org/loops/?seed=video-loop&n=6";

/** An EBML element: its ID bytes, an 8-byte size (or the unknown size), its content. */
function ebml(id: number[], content: number[], unknownSize = false): number[] {
  const size = unknownSize ? [0x01, 0xff, 0xff, 0xff, 0xff, 0xff, 0xff, 0xff] : [0x01, 0, 0, 0, 0, 0, 0, 0];
  if (!unknownSize) {
    let n = content.length;
    for (let i = 7; i >= 1; i--) {
      size[i] = n % 256;
      n = Math.floor(n / 256);
    }
  }
  return [...id, ...size, ...content];
}

const simpleTag = (name: string, value: string) =>
  ebml([0x67, 0xc8], [...ebml([0x45, 0xa3], utf8(name)), ...ebml([0x44, 0x87], utf8(value))]);

function webm(tags: string[][], cluster = ebml([0x1f, 0x43, 0xb6, 0x75], new Array(5000).fill(7))): Uint8Array {
  const header = ebml([0x1a, 0x45, 0xdf, 0xa3], ebml([0x42, 0x82], utf8("webm")));
  const tagElements = ebml(
    [0x12, 0x54, 0xc3, 0x67],
    ebml(
      [0x73, 0x73],
      tags.flatMap(([n, v]) => simpleTag(n, v)),
    ),
  );
  return Uint8Array.from([...header, ...ebml([0x18, 0x53, 0x80, 0x67], [...cluster, ...tagElements])]);
}

/** An ISO BMFF box. */
function box(type: string, content: number[]): number[] {
  const size = 8 + content.length;
  const fourCC = [...type].map((c) => c.charCodeAt(0)); // Latin-1: "©nam" is four bytes
  return [(size >>> 24) & 255, (size >>> 16) & 255, (size >>> 8) & 255, size & 255, ...fourCC, ...content];
}

function mp4(udta: number[]): Uint8Array {
  const ftyp = box("ftyp", utf8("isom\0\0\x02\0isom"));
  return Uint8Array.from([
    ...ftyp,
    ...box("moov", [...box("mvhd", new Array(100).fill(0)), ...box("udta", udta)]),
    ...box("mdat", [1, 2, 3]),
  ]);
}

const ilstText = (type: string, text: string) => box(type, box("data", [0, 0, 0, 1, 0, 0, 0, 0, ...utf8(text)]));
const meta = (items: number[]) =>
  box("meta", [0, 0, 0, 0, ...box("hdlr", new Array(25).fill(0)), ...box("ilst", items)]);

function refused(read: ParsedFile, reason: RegExp): void {
  expect(read.params).toBeNull();
  expect(read.from).toBeNull();
  expect(read.problems).toHaveLength(1);
  expect(read.problems[0]).toMatch(reason);
}

describe("WebM tags", () => {
  it("reads the link from TITLE and COMMENT after the clusters", () => {
    const file = webm([
      ["TITLE", LINK],
      ["COMMENT", LINK],
    ]);
    expect(readVideoComment(file, "WebM", 1e6).comments).toEqual([LINK, LINK]);
    const read = fromFile(file);
    expect(read).toMatchObject({ kind: "WebM", from: "link", seed: "video-loop", problems: [] });
    expect(read.params?.viaPointCount).toBe(6);
  });

  it("reads the JSON of an unlinkable loop from its comment, edits and all", () => {
    const g = generate({}, "json-in-video", [
      { x: 0, y: 0, vx: 10, vy: 0, ax: 0, ay: 1 },
      { x: 5, y: 9, vx: 0, vy: -4, ax: 1, ay: 0 },
    ]);
    const read = fromFile(
      webm([
        ["TITLE", "Quintic loop (its JSON is in the comment)"],
        ["COMMENT", toJSON(g)],
      ]),
    );
    expect(read).toMatchObject({ from: "json", problems: [] });
    expect(toJSON(generate(read.params!, read.seed!, read.viaPoints))).toBe(toJSON(g));
  });

  it("a WebM of someone else's says so; a hostile one (sizes past the end, unknown sizes) never throws", () => {
    refused(
      fromFile(webm([["TITLE", "Holiday 2026"]])),
      /^this WebM was not made by Quintic Loops \(it carries no share link\)$/,
    );
    // An unknown-size cluster hides what follows: no tags found, no hang.
    const unsized = webm([["TITLE", LINK]], ebml([0x1f, 0x43, 0xb6, 0x75], [1, 2, 3], true));
    refused(fromFile(unsized), /not made by Quintic Loops/);
    // A cluster claiming 2^55 bytes: clipped to the file, the walk ends.
    const huge = webm([["TITLE", LINK]]);
    huge.set([0x01, 0x7f, 0xff, 0xff, 0xff, 0xff, 0xff, 0xfe], huge.indexOf(0x1f) + 4);
    refused(fromFile(huge), /not made by Quintic Loops/);
    refused(fromFile(Uint8Array.of(0x1a, 0x45, 0xdf, 0xa3, 0x00)), /not made by Quintic Loops \(it has no Segment\)/);
    const cut = webm([["TITLE", LINK]]).subarray(0, 60);
    expect(fromFile(cut).params).toBeNull();
  });
});

describe("MP4 tags", () => {
  it("reads the link from udta's ilst (©nam, ©cmt) and from QuickTime ©-strings", () => {
    const ilst = mp4(meta([...ilstText("\u00a9nam", LINK), ...ilstText("\u00a9cmt", LINK)]));
    expect(readVideoComment(ilst, "MP4", 1e6).comments).toEqual([LINK, LINK]);
    expect(fromFile(ilst)).toMatchObject({ kind: "MP4", from: "link", seed: "video-loop", problems: [] });
    const quicktime = mp4(box("\u00a9cmt", [0, LINK.length, 0x55, 0xc4, ...utf8(LINK)]));
    expect(fromFile(quicktime)).toMatchObject({ kind: "MP4", from: "link", seed: "video-loop" });
  });

  it("an MP4 of someone else's says so; a hostile one (no moov, huge, zero or 64-bit sizes) never throws", () => {
    refused(
      fromFile(mp4(meta(ilstText("\u00a9nam", "Holiday")))),
      /^this MP4 was not made by Quintic Loops \(it carries no share link\)$/,
    );
    refused(fromFile(Uint8Array.from(box("ftyp", utf8("isom")))), /it has no moov box/);
    const huge = mp4(meta(ilstText("\u00a9cmt", LINK)));
    huge.set([0xff, 0xff, 0xff, 0xf0], 16); // moov claims 4 GB: clipped to the file
    expect(fromFile(huge)).toMatchObject({ from: "link", seed: "video-loop" });
    const large = Uint8Array.from([
      ...box("ftyp", utf8("isom")),
      0,
      0,
      0,
      1,
      ...utf8("moov"),
      0xff,
      0xff,
      0xff,
      0xff,
      0,
      0,
      0,
      0,
    ]);
    refused(fromFile(large), /not made by Quintic Loops/);
    const zero = Uint8Array.from([...box("ftyp", utf8("isom")), 0, 0, 0, 0, ...utf8("moov"), ...box("udta", [])]);
    refused(fromFile(zero), /not made by Quintic Loops/);
    const tiny = Uint8Array.from([...box("ftyp", utf8("isom")), 0, 0, 0, 3, ...utf8("moov")]);
    refused(fromFile(tiny), /it has no moov box|not made by Quintic Loops/);
  });
});
