// Every file remembers its loop: what the SVG, PNG, GIF and table writers put in, fromFile reads
// back to the same JSON; the image bytes stay as they were; hostile files give a sentence and
// nothing else, never a throw, never an entity expanded, never a hang.

import { deflateSync } from "node:zlib";
import { describe, expect, it } from "vitest";
import {
  fileMetadata,
  fromFile,
  generate,
  linkComment,
  PNG_JSON_LIMIT,
  toCSV,
  toJSON,
  toSVG,
  withPNGMetadata,
  type Generated,
  type ParsedFile,
  type ViaPoint,
} from "../../../src/core/index.ts";
import { mediaComment, withGIFComment } from "../../../src/core/internal.ts";
import { crc32, readPNGText, withPNGText } from "../../../src/core/codec/pngText.ts";
import { readGIFComments } from "../../../src/core/codec/gifComment.ts";
import { readXmlText } from "../../../src/core/codec/fileMeta.ts";

const BASE = "https://example.org/loops/";
const point = (x: number, y = 0, vx = 0, vy = 0, ax = 0, ay = 0): ViaPoint => ({ x, y, vx, vy, ax, ay });
const edited = () =>
  generate({ randPointCount: 3 }, "edited <&> loop", [point(0, 0, 10, 0, 0, 1), point(50, 40.25, 0, -5)]);
const utf8 = (text: string) => new TextEncoder().encode(text);

/** toJSON of the loop fromFile read, as the app would rebuild it. */
function again(read: ParsedFile): string {
  expect(read.params).not.toBeNull();
  return toJSON(generate(read.params!, read.seed!, read.viaPoints));
}

function refused(read: ParsedFile, reason: RegExp): void {
  expect(read.params).toBeNull();
  expect(read.seed).toBeNull();
  expect(read.viaPoints).toBeNull();
  expect(read.from).toBeNull();
  expect(read.problems).toHaveLength(1);
  expect(read.problems[0]).toMatch(reason);
}

function chunk(type: string, data: Uint8Array, crc?: number): Uint8Array {
  const out = new Uint8Array(12 + data.length);
  const view = new DataView(out.buffer);
  view.setUint32(0, data.length);
  out.set(utf8(type), 4);
  out.set(data, 8);
  view.setUint32(8 + data.length, crc ?? crc32(out, 4, 8 + data.length));
  return out;
}

function concat(...parts: Uint8Array[]): Uint8Array {
  const out = new Uint8Array(parts.reduce((n, p) => n + p.length, 0));
  let at = 0;
  for (const p of parts) {
    out.set(p, at);
    at += p.length;
  }
  return out;
}

/** A real 2 × 2 RGB PNG, as a browser's encoder would write one (signature, IHDR, IDAT, IEND). */
function tinyPNG(...extra: Uint8Array[]): Uint8Array {
  const ihdr = Uint8Array.of(0, 0, 0, 2, 0, 0, 0, 2, 8, 2, 0, 0, 0);
  const rows = Uint8Array.of(0, 255, 0, 0, 0, 255, 0, 0, 0, 0, 0, 255, 255, 255, 255);
  return concat(
    Uint8Array.of(0x89, 0x50, 0x4e, 0x47, 0x0d, 0x0a, 0x1a, 0x0a),
    chunk("IHDR", ihdr),
    ...extra,
    chunk("IDAT", new Uint8Array(deflateSync(rows))),
    chunk("IEND", new Uint8Array(0)),
  );
}

/** An iTXt chunk's data: keyword, no compression, no language, label, text. */
function iTXt(keyword: string, text: string, compressed = 0): Uint8Array {
  return concat(utf8(keyword), Uint8Array.of(0, compressed, 0, 0), utf8("label"), Uint8Array.of(0), utf8(text));
}

/** A one-frame 1 × 1 GIF with a two-colour global table, as gifenc writes it. */
function tinyGIF(): Uint8Array {
  return concat(
    utf8("GIF89a"),
    Uint8Array.of(1, 0, 1, 0, 0x80, 0, 0), // 1 × 1, global table of 2 colours
    Uint8Array.of(0, 0, 0, 255, 255, 255),
    Uint8Array.of(0x21, 0xf9, 4, 0, 10, 0, 0, 0), // graphic control
    Uint8Array.of(0x2c, 0, 0, 0, 0, 1, 0, 1, 0, 0, 2, 2, 0x4c, 0x01, 0), // image, LZW data
    Uint8Array.of(0x3b),
  );
}

describe("fileMetadata", () => {
  it("gives the share link on the app's address, or the query alone, and toJSON's document", () => {
    const g = generate({ viaPointCount: 7 }, "misty-heron-42");
    expect(fileMetadata(g, `${BASE}index.html?seed=old#x`)).toEqual({
      link: `${BASE}index.html?seed=misty-heron-42&n=7`,
      json: toJSON(g),
    });
    expect(fileMetadata(g).link).toBe("?seed=misty-heron-42&n=7");
    expect(() => fileMetadata(g, "not an address")).toThrow(/baseUrl must be an absolute address.*"not an address"/);
  });

  it("gives no link for an edited loop of more than 1 000 via points (SPEC: a link holds 1 000)", () => {
    const via = Array.from({ length: 1001 }, (_, i) => point(i, (i * 7) % 13, 1, 0, 0, 0));
    const g = generate({}, "many", via);
    expect(fileMetadata(g, BASE).link).toBeNull();
    expect(linkComment(fileMetadata(g, BASE))).toBeNull();
    expect(mediaComment(fileMetadata(g))).toBe(toJSON(g));
  });
});

describe("SVG metadata", () => {
  it("holds the link and the JSON, escaped as XML, and reads back to the same JSON, edits and all", () => {
    const g = edited();
    const metadata = fileMetadata(g, BASE);
    const svg = toSVG(g.contour, { metadata, randomPoints: g.randomPoints, showViaPoints: true });
    expect(svg).toContain(`<metadata xmlns:ql="urn:quintic-loops:metadata:1">`);
    expect(svg).toContain("&lt;&amp;&gt;"); // the seed's characters, escaped
    expect(svg).not.toContain("<&>");
    const read = fromFile(svg);
    expect(read).toMatchObject({ kind: "SVG", from: "json", problems: [] });
    expect(again(read)).toBe(toJSON(g));
    expect(again(fromFile(utf8(svg)))).toBe(toJSON(g));
  });

  it("adds only the metadata: without it, and with it taken out, the bytes are as before", () => {
    const g = generate({}, "same-bytes");
    const before = toSVG(g.contour, { randomPoints: g.randomPoints });
    const after = toSVG(g.contour, { randomPoints: g.randomPoints, metadata: fileMetadata(g) });
    expect(after.replace(/<metadata[\s\S]*<\/metadata>\n/, "")).toBe(before);
    const plotter = { size: "A4", seam: 10 } as const;
    const page = toSVG(g.contour, { ...plotter, metadata: fileMetadata(g, BASE) });
    expect(page.replace(/<metadata[\s\S]*<\/metadata>\n/, "")).toBe(toSVG(g.contour, plotter));
    expect(again(fromFile(page))).toBe(toJSON(g));
  });

  it("reads the link when the metadata holds no JSON", () => {
    const svg = `<svg xmlns="http://www.w3.org/2000/svg"><metadata><ql:link>${BASE}?seed=a&amp;n=4</ql:link></metadata></svg>`;
    const read = fromFile(svg);
    expect(read).toMatchObject({ kind: "SVG", from: "link", seed: "a", viaPoints: null, problems: [] });
    expect(read.params?.viaPointCount).toBe(4);
  });

  it("never runs or expands anything: scripts are text, entities other than XML's five are refused", () => {
    const g = generate({}, "hostile");
    const json = toJSON(g).replace('"seed": "hostile"', '"seed": "&xxe;"');
    const entity = `<?xml version="1.0"?>\n<!DOCTYPE svg [<!ENTITY xxe SYSTEM "file:///etc/passwd">]>\n<svg xmlns="http://www.w3.org/2000/svg"><script>globalThis.ran = true</script><metadata><ql:json>${json}</ql:json></metadata></svg>`;
    refused(fromFile(entity), /metadata cannot be read: it uses the entity "&xxe;", which no export writes/);
    expect((globalThis as { ran?: boolean }).ran).toBeUndefined();
    const lol = `<!DOCTYPE svg [<!ENTITY a "aaaaaaaaaa"><!ENTITY b "&a;&a;&a;&a;&a;&a;&a;&a;&a;&a;">]><svg><metadata><ql:link>?seed=&b;</ql:link></metadata></svg>`;
    refused(fromFile(lol), /the entity "&b;"/);
    const script = `<svg onload="globalThis.ran = true"><script>globalThis.ran = true</script></svg>`;
    refused(fromFile(script), /^this SVG was not made by Quintic Loops \(it has no metadata\)$/);
    expect((globalThis as { ran?: boolean }).ran).toBeUndefined();
  });

  it("refuses a __proto__ key, an unclosed element, a bare ampersand, a link without a seed", () => {
    const proto = toJSON(generate({}, "p")).replace('"params": {', '"params": { "__proto__": { "x": 1 },');
    const svg = (inner: string) => `<svg><metadata>${inner}</metadata></svg>`;
    refused(fromFile(svg(`<ql:json>${proto}</ql:json>`)), /loop JSON cannot be read: .*"__proto__" key/);
    expect(({} as Record<string, unknown>).x).toBeUndefined();
    refused(fromFile(svg(`<ql:json>{"format":`)), /its <ql:json> is not closed/);
    refused(fromFile(svg(`<ql:link>?seed=a&n=4</ql:link>`)), /the entity "&n=4<\/ql:link>"|the entity "&n=4/);
    refused(fromFile(svg(`<ql:link>https://example.org/?n=4</ql:link>`)), /share link has no seed/);
    expect(readXmlText("a &amp; &#60; &#x3e; &quot;")).toBe('a & < > "');
  });
});

describe("PNG iTXt chunks", () => {
  it("CRC-32 is PNG's (the check value of 123456789 and IEND's known CRC)", () => {
    expect(crc32(utf8("123456789"))).toBe(0xcbf43926);
    expect(crc32(utf8("IEND"))).toBe(0xae426082);
  });

  it("go in after IHDR with correct CRCs, the image's bytes untouched, and read back to the same JSON", () => {
    const g = edited();
    const png = tinyPNG();
    const out = withPNGMetadata(png, fileMetadata(g, BASE));
    expect(out.subarray(0, 33)).toEqual(png.subarray(0, 33));
    expect(out.subarray(out.length - (png.length - 33))).toEqual(png.subarray(33));
    // Walk the chunks: every CRC right, two quintic-loops iTXt chunks right after IHDR.
    const types: string[] = [];
    const view = new DataView(out.buffer);
    for (let at = 8; at < out.length;) {
      const length = view.getUint32(at);
      types.push(new TextDecoder().decode(out.subarray(at + 4, at + 8)));
      expect(view.getUint32(at + 8 + length)).toBe(crc32(out, at + 4, at + 8 + length));
      at += 12 + length;
    }
    expect(types).toEqual(["IHDR", "iTXt", "iTXt", "IDAT", "IEND"]);
    expect(readPNGText(out, "quintic-loops", 1e6).texts).toEqual([fileMetadata(g, BASE).link, toJSON(g)]);
    const read = fromFile(out);
    expect(read).toMatchObject({ kind: "PNG", from: "json", problems: [] });
    expect(again(read)).toBe(toJSON(g));
  });

  it("carry the link alone when the JSON is over PNG_JSON_LIMIT, and that reads back too", () => {
    const g = generate({ randPointCount: 5000 }, "many-points");
    expect(utf8(toJSON(g)).length).toBeGreaterThan(PNG_JSON_LIMIT);
    const out = withPNGMetadata(tinyPNG(), fileMetadata(g, BASE));
    expect(readPNGText(out, "quintic-loops", 1e9).texts).toEqual([`${BASE}?seed=many-points&r=5000`]);
    const read = fromFile(out);
    expect(read).toMatchObject({ kind: "PNG", from: "link", problems: [] });
    expect(again(read)).toBe(toJSON(g));
  });

  it("a PNG without them says so in a sentence", () => {
    refused(fromFile(tinyPNG()), /^this PNG was not made by Quintic Loops \(it carries no quintic-loops text\)$/);
    const other = tinyPNG(chunk("iTXt", iTXt("Comment", "?seed=not-ours")));
    refused(fromFile(other), /^this PNG was not made by Quintic Loops/);
  });

  it("hostile PNGs: a broken CRC, a huge or cut chunk, a compressed chunk, bad UTF-8, a __proto__ key", () => {
    const link = iTXt("quintic-loops", "?seed=good");
    refused(
      fromFile(tinyPNG(chunk("iTXt", link, 1234))),
      /not made by Quintic Loops \(a quintic-loops text chunk has a wrong CRC/,
    );
    // A chunk claiming 2 GB, with nothing after it: the walk stops at once.
    const huge = concat(tinyPNG().subarray(0, 33), Uint8Array.of(0x7f, 0xff, 0xff, 0xf0), utf8("iTXt"), link);
    refused(fromFile(huge), /"iTXt" chunk claims 2147483632 bytes, past the file's end/);
    refused(fromFile(tinyPNG(chunk("iTXt", iTXt("quintic-loops", "x", 1)))), /is compressed, which no export writes/);
    const badUtf8 = concat(iTXt("quintic-loops", ""), Uint8Array.of(0xff, 0xfe, 0xc0));
    refused(fromFile(tinyPNG(chunk("iTXt", badUtf8))), /is not UTF-8 text/);
    const unterminated = concat(utf8("quintic-loops"), Uint8Array.of(0, 0, 0), utf8("no nul anywhere"));
    refused(fromFile(tinyPNG(chunk("iTXt", unterminated))), /is malformed/);
    const proto = toJSON(generate({}, "p")).replace('"params": {', '"params": { "__proto__": { "x": 1 },');
    refused(fromFile(tinyPNG(chunk("iTXt", iTXt("quintic-loops", proto)))), /JSON cannot be read: .*"__proto__"/);
    // A good link chunk after a bad one still counts, and the bad one is said.
    const mixed = fromFile(tinyPNG(chunk("iTXt", link, 1), chunk("iTXt", link)));
    expect(mixed).toMatchObject({ seed: "good", from: "link" });
    expect(mixed.problems).toEqual(["a quintic-loops text chunk has a wrong CRC (the file was changed or cut)"]);
    expect(() => withPNGText(utf8("not a png"), [])).toThrow(/expects a PNG/);
  });

  it("a million empty chunks are walked in bounded time, never a hang", () => {
    const empty = chunk("tEXt", new Uint8Array(0));
    const many = new Uint8Array(12 * 1_000_000);
    for (let k = 0; k < 1_000_000; k++) many.set(empty, 12 * k);
    refused(fromFile(tinyPNG(many)), /not made by Quintic Loops/);
  });
});

describe("GIF comments", () => {
  it("go in after the global colour table, frames untouched, and read back", () => {
    const gif = tinyGIF();
    const text = `${BASE}?seed=gif-loop&n=6`;
    const out = withGIFComment(gif, text);
    expect(out.subarray(0, 19)).toEqual(gif.subarray(0, 19));
    expect(out.subarray(out.length - (gif.length - 19))).toEqual(gif.subarray(19));
    expect(readGIFComments(out, 1e6)).toEqual({ comments: [text], problems: [] });
    const read = fromFile(out);
    expect(read).toMatchObject({ kind: "GIF", from: "link", seed: "gif-loop", problems: [] });
    // A comment longer than one 255-byte sub-block: the JSON of an unlinkable loop.
    const g = edited();
    const long = withGIFComment(gif, mediaComment({ link: null, json: toJSON(g) }));
    expect(again(fromFile(long))).toBe(toJSON(g));
  });

  it("a GIF without one, or cut short, says so", () => {
    refused(fromFile(tinyGIF()), /^this GIF was not made by Quintic Loops \(it carries no share link\)$/);
    const cut = withGIFComment(tinyGIF(), "?seed=x").subarray(0, 22);
    refused(fromFile(cut), /not made by Quintic Loops \(it is cut short/);
  });
});

describe("CSV link line", () => {
  it("is a first # line only when asked, and reads back", () => {
    const g = generate({ viaPointCount: 4 }, "table");
    const table = toCSV(g.randomPoints);
    expect(table.startsWith("x,y,t,s\n")).toBe(true);
    const line = linkComment(fileMetadata(g, BASE));
    expect(line).toBe(`# quintic-loops: ${BASE}?seed=table&n=4\n`);
    const read = fromFile(line + table);
    expect(read).toMatchObject({ kind: "CSV", from: "link", seed: "table", problems: [] });
    expect(again(read)).toBe(toJSON(g));
    refused(fromFile(table), /^this CSV was not made by Quintic Loops or carries no link/);
  });
});

describe("fromFile on anything", () => {
  it("reads a JSON export as fromJSON does", () => {
    const g: Generated = edited();
    expect(again(fromFile(toJSON(g)))).toBe(toJSON(g));
    expect(fromFile(utf8(toJSON(g)))).toMatchObject({ kind: "JSON", from: "json" });
    refused(fromFile("{ not json"), /not JSON/);
  });

  it("never throws, whatever it is given", () => {
    refused(fromFile(new Uint8Array(0)), /is not one Quintic Loops writes/);
    refused(fromFile("hello"), /is not one Quintic Loops writes/);
    refused(fromFile(42 as unknown as string), /expects the file's bytes/);
    for (let n = 0; n < 200; n++) {
      const bytes = new Uint8Array(64 + n).map((_, i) => (i * 131 + n * 17) & 0xff);
      bytes.set([0x89, 0x50, 0x4e, 0x47, 0x0d, 0x0a, 0x1a, 0x0a], 0);
      expect(fromFile(bytes).params).toBeNull();
      bytes.set(utf8("GIF89a"), 0);
      expect(fromFile(bytes).params).toBeNull();
    }
  });
});
