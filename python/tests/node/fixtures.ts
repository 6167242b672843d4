// Small JSON fixtures from the JavaScript core for the Python package's tests, written into
// python/tests/data (committed; rerun after a change to the core's figures or readers):
//   npx tsx python/tests/node/fixtures.ts
// - stats.json: contourStats (with selfIntersections) for every golden case and a few loops that
//   cross themselves many times or touch at via points;
// - points.json: SHA-256 of pointAtLength's doubles at many lengths (wrapped, negative, past L);
// - retime-query.json: parseQuery's retime and problems for links with the retiming keys, and
//   toQuery's text for some limits;
// - retime.json: retime's lap time and phases (box grip) for some loops and limits;
// - files/*: small files the app writes (SVG, PNG, CSV, JSON) and hostile ones, and
//   files/expected.json: what fromFile reads from each (track and retime only when it reads one);
// - files/*.webm, *.mp4: recordings muxed by Mediabunny here in Node from a stand-in frame, with the
//   tags (and, for a loop's JSON, the WebM's attached quintic-loop.json) the recorder writes, and
//   hostile ones (cut, no Segment or moov, sizes past the end, wrong IDs); a track's JSON and link,
//   a retimed loop's JSON.

import { createHash } from "node:crypto";
import { readFileSync, writeFileSync } from "node:fs";
import {
  contourStats,
  fileMetadata,
  fromFile,
  generate,
  generateTrack,
  linkComment,
  parseQuery,
  retime,
  toJSON,
  toQuery,
  toSVG,
  withPNGMetadata,
  type Extreme,
} from "../../../src/core/index.ts";
import { mediaComment, withGIFComment } from "../../../src/core/internal.ts";
import { mkdirSync } from "node:fs";
import { BufferTarget, EncodedPacket, EncodedVideoPacketSource, Mp4OutputFormat, Output, WebMOutputFormat } from "mediabunny";
import { recordingTags } from "../../../src/render/record/muxer.ts";

/** A one-frame recording with the tags the recorder writes for `comment` (tests/render/record/recordingTags.test.ts). */
async function mux(container: "webm" | "mp4", comment: string): Promise<Uint8Array> {
  const format = container === "webm" ? new WebMOutputFormat() : new Mp4OutputFormat({ fastStart: "in-memory" });
  const output = new Output({ format, target: new BufferTarget() });
  const source = new EncodedVideoPacketSource(container === "webm" ? "vp9" : "avc");
  output.addVideoTrack(source, { frameRate: 30 });
  // A fixed creation time: the same bytes on every run.
  output.setMetadataTags({ ...recordingTags(container, comment), creationTime: new Date(Date.UTC(2026, 0, 1)) });
  await output.start();
  const decoderConfig =
    container === "webm"
      ? { codec: "vp09.00.10.08", codedWidth: 16, codedHeight: 16 }
      : { codec: "avc1.42001f", codedWidth: 16, codedHeight: 16, description: Uint8Array.of(1, 0x42, 0, 0x1f, 0xff, 0xe0, 0) };
  await source.add(new EncodedPacket(new Uint8Array(64), "key", 0, 1 / 30), { decoderConfig });
  source.close();
  await output.finalize();
  return new Uint8Array(output.target.buffer!);
}

const root = new URL("../../../", import.meta.url);
const out = (name: string, value: unknown) =>
  writeFileSync(new URL(`python/tests/data/${name}`, root), `${JSON.stringify(value, null, 1)}\n`);
/** A double as JSON can hold it: Infinity, −Infinity and NaN as strings. */
const num = (v: number) => (Number.isFinite(v) ? v : String(v));
const extreme = (e: Extreme) => [num(e.value), e.t, e.s];

const golden = JSON.parse(readFileSync(new URL("tests/golden/v1.json", root), "utf8")) as {
  cases: { seed: string; params: Record<string, number> }[];
};
const extra: { seed: string; params: Record<string, number>; via?: string }[] = [
  { seed: "scribble", params: { viaPointCount: 30 } },
  { seed: "scribble-2", params: { viaPointCount: 60, velThresh: 2000 } },
  { seed: "knots", params: { viaPointCount: 20, accThresh: 1000 } },
];
const stats = [...golden.cases, ...extra].map((c) => {
  const loop = generate(c.params, c.seed);
  const s = contourStats(loop.contour);
  return {
    seed: c.seed,
    params: c.params,
    selfIntersections: s.selfIntersections,
    length: s.length,
    maxSpeed: extreme(s.maxSpeed),
    minSpeed: extreme(s.minSpeed),
    maxAcceleration: extreme(s.maxAcceleration),
    maxJerk: extreme(s.maxJerk),
    maxCurvature: extreme(s.maxCurvature),
    minRadius: extreme(s.minRadius),
  };
});
// A figure eight through one via point twice (a contact at a via point) and a retraced stretch.
const viaLinks = [
  "seed=eight&via=0,0,10,10,0,0;50,50,10,-10,0,0;0,0,-10,10,0,0;-50,50,-10,-10,0,0",
  "seed=touch&via=0,0,10,0,0,0;100,0,0,10,0,0;0,0,-10,0,0,0;100,0,0,-10,0,0",
  "seed=back&via=0,0,10,0,0,0;100,0,-10,0,0,0",
];
for (const link of viaLinks) {
  const q = parseQuery(link);
  const loop = generate(q.params, q.seed ?? "x", q.viaPoints ?? undefined);
  const s = contourStats(loop.contour);
  stats.push({
    seed: link,
    params: {},
    selfIntersections: s.selfIntersections,
    length: s.length,
    maxSpeed: extreme(s.maxSpeed),
    minSpeed: extreme(s.minSpeed),
    maxAcceleration: extreme(s.maxAcceleration),
    maxJerk: extreme(s.maxJerk),
    maxCurvature: extreme(s.maxCurvature),
    minRadius: extreme(s.minRadius),
  });
}
out("stats.json", stats);

// pointAtLength at lengths s_k = (k·φ mod 1)·3L − L (k < 4096) and a few edge values.
const points = [
  { seed: "bench-sampling", params: {} },
  { seed: "tiny", params: { stepSize: 0.001, viaPointCount: 40 } },
  { seed: "big", params: { stepSize: 10000, viaPointCount: 3 } },
  { seed: "long", params: { viaPointCount: 200 } },
].map((c) => {
  const contour = generate(c.params, c.seed).contour;
  const L = contour.length;
  const s: number[] = [];
  for (let k = 0; k < 4096; k++) s.push(((k * 0.6180339887498949) % 1) * 3 * L - L);
  s.push(0, -0, L, -L, 2 * L, 1e-300, -1e-300, 1e300, -1e300, L * (1 - Number.EPSILON));
  const xy = new Float64Array(2 * s.length);
  s.forEach((v, k) => {
    const p = contour.pointAtLength(v);
    xy[2 * k] = p.x;
    xy[2 * k + 1] = p.y;
  });
  return {
    seed: c.seed,
    params: c.params,
    length: L,
    count: s.length,
    first: [xy[0], xy[1]],
    sha256: createHash("sha256").update(new Uint8Array(xy.buffer)).digest("hex"),
  };
});
out("points.json", points);

// The retiming keys of a share link, read and written.
const links = [
  "seed=a&vmax=30",
  "seed=a&vmax=30&alat=9.81",
  "seed=a&vmax=30&alat=9.81&along=3&adec=5&grip=ellipse",
  "seed=a&vmax=30&along=3&grip=ellipse",
  "seed=a&vmax=30&grip=ellipse",
  "seed=a&vmax=30&grip=sand",
  "seed=a&vmax=30&grip=box",
  "seed=a&vmax=%2030%20&alat=+9.81",
  "seed=a&vmax=0",
  "seed=a&vmax=1e10&alat=1",
  "seed=a&vmax=abc&alat=2",
  "seed=a&alat=2&along=3",
  "seed=a&grip=ellipse",
  "seed=a&vmax=&alat=",
  "seed=a&vmax=1e-9&alat=1e9&along=0.000000001",
  "seed=a&vmax=Infinity",
  "seed=a&vmax=0x10",
  "seed=a&vmax=30&vmax=40&alat=1&alat=x",
  "seed=a&vmax=30&adec=4",
  "seed=a&vmax=30&along=-1",
  "seed=a&n=7&vmax=12.5&T=2&alat=3",
  "seed=a&vmax=1.0000000000000002&alat=.5&along=5.&adec=2E1",
  "seed=a&vmax=30&grip=%20ellipse%20&alat=1&along=2",
  "seed=a&vmax=30&grip=Ellipse&alat=1&along=2",
];
const read = links.map((link) => {
  const q = parseQuery(link);
  return { link, retime: q.retime, problems: q.problems };
});
const limits = [
  { vmax: 30 },
  { vmax: 30, alat: 9.81 },
  { vmax: 30, alat: 9.81, along: 3 },
  { vmax: 30, alat: 9.81, along: 3, adec: 3 },
  { vmax: 30, alat: 9.81, along: 3, adec: 5, grip: "ellipse" as const },
  { vmax: 0.1 + 0.2, adec: 1e-9, grip: "box" as const },
  { vmax: 1e9, along: 123456789.125 },
];
const written = limits.map((retime) => ({ retime, query: toQuery({ viaPointCount: 7 }, "s", null, { retime }) }));
out("retime-query.json", { read, written });
// The track keys of a share link (trackQuery.ts), read.
const trackLinks = [
  "seed=a&track=20",
  "seed=a&n=8&track=20&gap=10&kmax=0.25",
  "seed=a&track=%2020%20&gap=+3",
  "seed=a&track=",
  "seed=a&track=0",
  "seed=a&track=-0",
  "seed=a&track=100000",
  "seed=a&track=100000.0001",
  "seed=a&track=1e400",
  "seed=a&track=abc",
  "seed=a&track=0x10",
  "seed=a&track=Infinity",
  "seed=a&track=20&gap=",
  "seed=a&track=20&gap=-1",
  "seed=a&track=20&gap=100001",
  "seed=a&track=20&kmax=0",
  "seed=a&track=20&kmax=1000000",
  "seed=a&track=20&kmax=1e7",
  "seed=a&gap=3",
  "seed=a&kmax=3",
  "seed=a&gap=3&kmax=1",
  "seed=a&track=x&gap=3&kmax=1",
  "seed=a&n=2&track=10",
  "seed=a&n=101&track=10",
  "seed=a&n=100&track=10",
  "seed=a&track=590&gap=10",
  "seed=a&track=589.5&gap=10",
  "seed=a&track=1e3&via=0,0,10,0,0,0;100,0,0,10,0,0;50,50,-10,0,0,0",
  "seed=a&n=2&track=5&via=0,0,10,0,0,0;100,0,0,10,0,0",
  "seed=a&track=20&track=30&gap=1&gap=x",
  "seed=a&track=5.&gap=.5&kmax=2E1",
  "seed=a&track=20&vmax=30&alat=2&gap=4",
  "seed=a&x0=0&x1=10&track=9.99",
  "seed=a&x0=0&x1=10&track=5&gap=5",
];
out(
  "track-query.json",
  trackLinks.map((link) => {
    const q = parseQuery(link);
    return { link, track: q.track, retime: q.retime, problems: q.problems };
  }),
);
// retime (box grip): lap time and phases.
const retimeLoops = [
  { seed: "misty-heron-42", params: {} },
  { seed: "alpha", params: { viaPointCount: 9 } },
  { seed: "slow", params: { velThresh: 0 } },
  { seed: "big", params: { stepSize: 1000, viaPointCount: 3 } },
];
const retimeLimits = [
  { vmax: 30 },
  { vmax: 300, alat: 9.81 },
  { vmax: 30, alat: 9.81, along: 3 },
  { vmax: 50, alat: 20, along: 4, adec: 8 },
  { vmax: 1e9, alat: 1, adec: 2 },
  { vmax: 0.5, along: 1e-9 },
];
// Loops that stall (tests/core/retime/stalls.test.ts's cases): velThresh 0, accThresh 0.
const stallLoops = [
  { seed: "a", params: { velThresh: 0, viaPointCount: 12 } },
  { seed: "slow", params: { accThresh: 0 } },
  { seed: "slow", params: { velThresh: 0, accThresh: 0 } },
];
const stallLimits = [
  { vmax: 300, alat: 9.81 },
  { vmax: 30, alat: 9.81, along: 3, adec: 5 },
];
const retimeCase = (c: { seed: string; params: object }, limits: object) => {
  const profile = retime(generate(c.params, c.seed).contour, limits as { vmax: number });
  return { seed: c.seed, params: c.params, limits, lapTime: profile.lapTime, phases: profile.phases.map((p) => [p.kind, p.from, p.to]) };
};
const retimed = [
  ...retimeLoops.flatMap((c) => retimeLimits.map((limits) => retimeCase(c, limits))),
  ...stallLoops.flatMap((c) => stallLimits.map((limits) => retimeCase(c, limits))),
];
out("retime.json", retimed);
console.log(`wrote ${retimed.length} retimed laps`);

// Files: a loop with edited via points and one from its seed alone, in each format.
mkdirSync(new URL("python/tests/data/files/", root), { recursive: true });
const file = (name: string, bytes: Uint8Array | string) => writeFileSync(new URL(`python/tests/data/files/${name}`, root), bytes);
// A 1×1 grey PNG (signature, IHDR, IDAT, IEND).
const PIXEL = Buffer.from(
  "iVBORw0KGgoAAAANSUhEUgAAAAEAAAABCAAAAAA6fptVAAAACklEQVR4nGNoAAAAggCBd81ytgAAAABJRU5ErkJggg==",
  "base64",
);
const plain = generate({ viaPointCount: 3 }, "file-plain");
const edited = generate({ viaPointCount: 3 }, "file-edited", [
  { x: 0, y: 0, vx: 10, vy: 0, ax: 0, ay: 1 },
  { x: 100.5, y: 20, vx: 0, vy: 10, ax: -1, ay: 0 },
  { x: 40, y: 80, vx: -10, vy: -5, ax: 0, ay: 0.25 },
]);
const files: Record<string, Uint8Array | string> = {};
for (const [name, result] of [
  ["plain", plain],
  ["edited", edited],
] as const) {
  const meta = fileMetadata(result, "https://example.org/loops/");
  files[`${name}.svg`] = toSVG(result.contour, { metadata: meta });
  files[`${name}.png`] = withPNGMetadata(PIXEL, meta);
  files[`${name}.csv`] = `${linkComment(meta)}t,x,y\n0,1,2\n`;
  files[`${name}.json`] = toJSON(result);
}
const linkOnly = fileMetadata(plain);
files["link-only.png"] = withPNGMetadata(PIXEL, { link: linkOnly.link, json: "not json" }).slice();
{
  // a PNG whose link chunk was changed after writing (its CRC no longer matches)
  const png = withPNGMetadata(PIXEL, fileMetadata(plain)).slice();
  const at = Buffer.from(png).indexOf("seed=");
  png[at + 5] ^= 1;
  files["bad-crc.png"] = png;
}
files["pixel.png"] = PIXEL;
files["entity.svg"] = `<svg xmlns="http://www.w3.org/2000/svg"><metadata><ql:link>?seed=a&foo;</ql:link></metadata></svg>`;
files["numeric.svg"] = `<svg xmlns="http://www.w3.org/2000/svg"><metadata><ql:link>?seed=caf&#xe9;&amp;n=4&#38;T=2</ql:link></metadata></svg>`;
files["unclosed.svg"] = `<svg xmlns="http://www.w3.org/2000/svg"><metadata><ql:json>{"a":1}</metadata></svg>`;
files["bare.svg"] = `<svg xmlns="http://www.w3.org/2000/svg"><path d="M0 0"/></svg>`;
files["no-seed.csv"] = "# quintic-loops: https://example.org/loops/?n=4\r\nt,x\r\n";
files["table.csv"] = "t,x,y\n0,1,2\n";
files["notes.txt"] = "just some words";
files["proto.json"] = '{"__proto__": {"x": 1}, "format": "quintic-loops"}';
files["clip.gif"] = Uint8Array.from([0x47, 0x49, 0x46, 0x38, 0x39, 0x61, 0, 0]);
// A 1×1 GIF (with a graphic control extension and an image), with the link or the JSON as its comment.
const GIF = Buffer.from("R0lGODlhAQABAIAAAAAAAP///yH5BAEAAAAALAAAAAABAAEAAAIBRAA7", "base64");
files["plain.gif"] = withGIFComment(GIF, mediaComment(fileMetadata(plain, "https://example.org/loops/")));
files["edited-json.gif"] = withGIFComment(GIF, mediaComment({ link: null, json: toJSON(edited) }));
files["no-comment.gif"] = GIF;
files["cut.gif"] = withGIFComment(GIF, mediaComment(fileMetadata(plain))).slice(0, 40);
// Recordings: the link in title and comment; a loop's JSON attached (WebM) or in the comment (MP4).
const plainLink = mediaComment(fileMetadata(plain, "https://example.org/loops/"));
const editedJSON = mediaComment({ link: null, json: toJSON(edited) });
files["plain.webm"] = await mux("webm", plainLink);
files["plain.mp4"] = await mux("mp4", plainLink);
files["edited-json.webm"] = await mux("webm", editedJSON);
files["edited-json.mp4"] = await mux("mp4", editedJSON);
// A track's JSON, its link in a recording, and a loop's JSON with driving limits.
const track = generateTrack({ viaPointCount: 5 }, "file-track", { width: 20, gap: 5, kmax: 0.5 });
files["track.json"] = toJSON(track);
const retimeLink = toQuery(plain.params, plain.seed, null, {
  track: { width: 30, gap: 0 },
  retime: { vmax: 30, alat: 9.81, along: 3, grip: "ellipse" },
});
files["track-link.webm"] = await mux("webm", `https://example.org/loops/?${retimeLink}`);
files["bad-track-link.mp4"] = await mux("mp4", `https://example.org/loops/?seed=t&n=2&track=abc&gap=5&kmax=-1&vmax=0`);
{
  const doc = JSON.parse(toJSON(plain)) as Record<string, unknown>;
  files["retimed.json"] = JSON.stringify({ ...doc, retime: { vmax: 30, alat: 9.81, adec: 5, grip: "box" } });
  files["bad-retime.json"] = JSON.stringify({ ...doc, retime: [1], track: { width: "wide", gap: true } });
}
// Track keys refused by the fit checks (n outside 3 … 100; w + g not less than the bounds' side).
files["track-n.csv"] = "# quintic-loops: ?seed=t&n=2&track=10&kmax=3\nt,x\n";
files["track-wide.csv"] = "# quintic-loops: ?seed=t&n=5&track=790&gap=10.5&x1=800\nt,x\n";
files["track-via.csv"] = "# quintic-loops: ?seed=t&track=1e3&gap=0&via=0,0,10,0,0,0;100,0,0,10,0,0;50,50,-10,0,0,0\nt,x\n";
// Hostile recordings.
{
  const webm = files["plain.webm"] as Uint8Array;
  const at = Buffer.from(webm).indexOf(Uint8Array.of(0x12, 0x54, 0xc3, 0x67)); // Tags, after the clusters
  files["cut.webm"] = webm.slice(0, at + 10); // cut inside the Tags
  files["cut-early.webm"] = webm.slice(0, 60);
  const mp4 = files["plain.mp4"] as Uint8Array;
  files["cut.mp4"] = mp4.slice(0, 200);
  // the Segment's first byte changed: a wrong ID, so no Segment
  const header = Buffer.from(webm).indexOf(Uint8Array.of(0x18, 0x53, 0x80, 0x67));
  const wrong = webm.slice();
  wrong[header] = 0x28;
  files["wrong-id.webm"] = wrong;
  // a TagString claiming 2^56 − 2 bytes: clipped to its parent, never read past the end
  const huge = webm.slice();
  const tagString = Buffer.from(huge).indexOf(Uint8Array.of(0x44, 0x87), at);
  huge.set([0x01, 0xff, 0xff, 0xff, 0xff, 0xff, 0xff, 0xfe], tagString + 2);
  files["huge-size.webm"] = huge;
  // an MP4 whose moov claims a 64-bit size far past the file's end, and one without moov
  const ftyp = mp4.slice(0, (mp4[0] << 24) | (mp4[1] << 16) | (mp4[2] << 8) | mp4[3]);
  files["huge-box.mp4"] = Uint8Array.from([...ftyp, 0, 0, 0, 1, ...Buffer.from("moov"), 0xff, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 8, ...Buffer.from("udta")]);
  files["no-moov.mp4"] = Uint8Array.from([...ftyp, 0, 0, 0, 11, ...Buffer.from("mdat"), 1, 2, 3]);
  files["bare.webm"] = Uint8Array.from([0x1a, 0x45, 0xdf, 0xa3, 0x84, 0x42, 0x82, 0x81, 0x00]);
}
const expected: Record<string, unknown> = {};
for (const [name, bytes] of Object.entries(files)) {
  file(name, bytes);
  const data = typeof bytes === "string" ? new TextEncoder().encode(bytes) : bytes;
  const r = fromFile(data);
  expected[name] = {
    kind: r.kind,
    from: r.from,
    params: r.params,
    seed: r.seed,
    viaPoints: r.viaPoints,
    problems: r.problems,
    ...(r.track ? { track: r.track } : {}),
    ...(r.retime ? { retime: r.retime } : {}),
  };
}
out("files/expected.json", expected);
console.log(`wrote ${Object.keys(files).length} files`);
console.log(`wrote ${stats.length} stats, ${points.length} point sets, ${read.length + written.length} retime links`);
