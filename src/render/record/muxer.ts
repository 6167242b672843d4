// The container around the encoded frames, for WebM and MP4: Mediabunny's muxer, fed the
// WebCodecs chunks in order (each waits for the muxer to take the one before), writing the
// file's duration itself and the loop's link in its title and comment tags (WebM Tags, MP4
// udta/ilst ©nam and ©cmt) so that any player or ffprobe shows it and fromFile reads it back.
// A loop no link can hold carries its JSON: a WebM as an attached file (Matroska Attachments,
// application/json), which is made for files of any size, with a comment saying so; an MP4
// in its comment.

import {
  AttachedFile,
  BufferTarget,
  EncodedPacket,
  EncodedVideoPacketSource,
  Mp4OutputFormat,
  Output,
  WebMOutputFormat,
  type MetadataTags,
  type VideoCodec as MuxerCodec,
} from "mediabunny";
import type { ChunkTarget } from "./videoEncoding.ts";

export type { MuxerCodec };

/** The name of a WebM's attached JSON. */
export const ATTACHED_JSON_NAME = "quintic-loop.json";

/** The tags (and attachment) a recording carries for `comment`: a share link, or a loop's JSON. */
export function recordingTags(container: "webm" | "mp4", comment: string): MetadataTags {
  if (!comment.startsWith("{")) return { title: comment, comment };
  // The title stays a title.
  if (container === "mp4") return { title: "Quintic loop (its JSON is in the comment)", comment };
  const note = `Quintic loop (its JSON is the attached file ${ATTACHED_JSON_NAME})`;
  const json = new AttachedFile(new TextEncoder().encode(comment), "application/json", ATTACHED_JSON_NAME, "the loop");
  // Matroska's FileUID: any number but 0, unique in the file.
  return { title: note, comment: note, raw: { "1": json } };
}

export class PacketMuxer implements ChunkTarget {
  private readonly output: Output<WebMOutputFormat | Mp4OutputFormat, BufferTarget>;
  private readonly source: EncodedVideoPacketSource;
  private queue: Promise<void> = Promise.resolve();
  private failure: Error | null = null;

  /**
   * @param container - "webm" or "mp4" (the index at the front: plays while loading)
   * @param codec - Mediabunny's name of the track's codec
   * @param comment - what the file carries: the loop's share link (or its JSON), or none
   */
  constructor(container: "webm" | "mp4", codec: MuxerCodec, fps: number, comment: string | undefined) {
    const format = container === "webm" ? new WebMOutputFormat() : new Mp4OutputFormat({ fastStart: "in-memory" });
    this.output = new Output({ format, target: new BufferTarget() });
    this.source = new EncodedVideoPacketSource(codec);
    this.output.addVideoTrack(this.source, { frameRate: fps });
    if (comment !== undefined) this.output.setMetadataTags(recordingTags(container, comment));
  }

  /** Resolves when the muxer takes packets. */
  start(): Promise<void> {
    return this.output.start();
  }

  addVideoChunk(chunk: EncodedVideoChunk, meta?: EncodedVideoChunkMetadata): void {
    if (this.failure !== null) throw this.failure;
    const packet = EncodedPacket.fromEncodedChunk(chunk);
    this.queue = this.queue.then(() =>
      this.failure === null
        ? this.source.add(packet, meta).catch((error: Error) => {
            this.failure = error;
          })
        : undefined,
    );
  }

  /** Every chunk is in: the file's bytes. */
  async finish(): Promise<ArrayBuffer> {
    await this.queue;
    if (this.failure !== null) throw new Error(`muxing failed: ${this.failure.message}`);
    this.source.close();
    await this.output.finalize();
    const buffer = this.output.target.buffer;
    if (buffer === null) throw new Error("muxing failed: no file was written");
    return buffer;
  }

  cancel(): void {
    if (this.output.state !== "finalized" && this.output.state !== "canceled") void this.output.cancel();
  }
}
