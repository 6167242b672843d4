// What a recording carries (issue 20): a share link in the title and comment tags; a loop no
// link can hold, its JSON: a WebM as a Matroska attached file (application/json), an MP4 in its
// comment. Files muxed by Mediabunny here in Node from a stand-in frame, read back by our reader
// (fromFile) and by ffprobe, an independent one.

import { spawnSync } from "node:child_process";
import { mkdtempSync, readFileSync, writeFileSync } from "node:fs";
import { tmpdir } from "node:os";
import { join } from "node:path";
import {
  BufferTarget,
  EncodedPacket,
  EncodedVideoPacketSource,
  Mp4OutputFormat,
  Output,
  WebMOutputFormat,
} from "mediabunny";
import { describe, expect, it } from "vitest";
import { fromFile, generate, toJSON, toQuery, type ViaPoint } from "../../../src/core/index.ts";
import { readVideoComment } from "../../../src/core/codec/videoTags.ts";
import { ATTACHED_JSON_NAME, recordingTags } from "../../../src/render/record/muxer.ts";

async function mux(container: "webm" | "mp4", comment: string): Promise<Uint8Array> {
  const format = container === "webm" ? new WebMOutputFormat() : new Mp4OutputFormat({ fastStart: "in-memory" });
  const output = new Output({ format, target: new BufferTarget() });
  const codec = container === "webm" ? "vp9" : "avc";
  const source = new EncodedVideoPacketSource(codec);
  output.addVideoTrack(source, { frameRate: 30 });
  output.setMetadataTags(recordingTags(container, comment));
  await output.start();
  const decoderConfig =
    container === "webm"
      ? { codec: "vp09.00.10.08", codedWidth: 16, codedHeight: 16 }
      : {
          codec: "avc1.42001f",
          codedWidth: 16,
          codedHeight: 16,
          description: Uint8Array.of(1, 0x42, 0, 0x1f, 0xff, 0xe0, 0),
        };
  await source.add(new EncodedPacket(new Uint8Array(64), "key", 0, 1 / 30), { decoderConfig });
  source.close();
  await output.finalize();
  return new Uint8Array(output.target.buffer!);
}

function probe(
  bytes: Uint8Array,
  ext: string,
): { streams: { codec_type: string; tags?: Record<string, string> }[]; format: { tags?: Record<string, string> } } {
  const dir = mkdtempSync(join(tmpdir(), "rec-tags-"));
  const file = join(dir, `lap.${ext}`);
  writeFileSync(file, bytes);
  const run = spawnSync("ffprobe", ["-v", "error", "-print_format", "json", "-show_streams", "-show_format", file], {
    encoding: "utf8",
  });
  if (run.status !== 0) throw new Error(run.stderr);
  return JSON.parse(run.stdout);
}

/** 1 200 edited via points: past what a share link holds, so the file carries the JSON. */
const via: ViaPoint[] = Array.from({ length: 1200 }, (_, i) => ({
  x: 100 * Math.cos(i / 191),
  y: 80 * Math.sin(i / 191) + (i % 7),
  vx: -3 * Math.sin(i / 191),
  vy: 3 * Math.cos(i / 191),
  ax: 0,
  ay: 0,
}));
const unlinkable = generate({}, "big-recording", via);

describe("a recording's tags and attachment", () => {
  it("a WebM of an unlinkable loop attaches its JSON; fromFile and ffprobe both find it", async () => {
    const json = toJSON(unlinkable);
    const webm = await mux("webm", json);
    const read = fromFile(webm);
    expect(read).toMatchObject({ kind: "WebM", from: "json", problems: [] });
    expect(toJSON(generate(read.params!, read.seed!, read.viaPoints))).toBe(json);
    // An attachment past what the reader takes is a sentence, not a read.
    expect(readVideoComment(webm, "WebM", 1000).problems).toContain(
      "an attached file holds more than the 1000 bytes read",
    );
    const info = probe(webm, "webm");
    const attachment = info.streams.find((s) => s.codec_type === "attachment");
    expect(attachment?.tags).toMatchObject({ filename: ATTACHED_JSON_NAME, mimetype: "application/json" });
    // The tags say where the JSON is, and do not hold it (ffprobe names them MOVIE/TITLE here: the
    // attachment makes Mediabunny write the tags' target, 50, the movie).
    const tags = Object.fromEntries(
      Object.entries(info.format.tags ?? {}).map(([k, v]) => [k.toLowerCase().replace(/^movie\//, ""), v]),
    );
    expect(tags.title).toBe(`Quintic loop (its JSON is the attached file ${ATTACHED_JSON_NAME})`);
    expect(tags.comment).toBe(tags.title);
    // ffmpeg's own copy of the attachment is the JSON, byte for byte (it then says it has no
    // output file, which is all it was asked for).
    const dir = mkdtempSync(join(tmpdir(), "rec-att-"));
    const file = join(dir, "lap.webm");
    writeFileSync(file, webm);
    const out = join(dir, "out.json");
    spawnSync("ffmpeg", ["-v", "error", "-y", "-dump_attachment:t:0", out, "-i", file], { encoding: "utf8" });
    expect(readFileSync(out, "utf8")).toBe(json);
  });

  it("a link goes in the title and comment as before, and an MP4 keeps the JSON in its comment", async () => {
    const link = toQuery(generate({ viaPointCount: 6 }, "linked-lap").params, "linked-lap");
    expect(recordingTags("webm", link)).toEqual({ title: link, comment: link });
    const webm = await mux("webm", link);
    expect(probe(webm, "webm").streams.some((s) => s.codec_type === "attachment")).toBe(false);
    expect(fromFile(webm)).toMatchObject({ from: "link", seed: "linked-lap", problems: [] });
    const json = toJSON(unlinkable);
    expect(recordingTags("mp4", json)).toEqual({ title: "Quintic loop (its JSON is in the comment)", comment: json });
    const mp4 = await mux("mp4", json);
    const read = fromFile(mp4);
    expect(read).toMatchObject({ kind: "MP4", from: "json", problems: [] });
    expect(toJSON(generate(read.params!, read.seed!, read.viaPoints))).toBe(json);
  });
});
