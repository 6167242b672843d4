// A WebCodecs VideoEncoder fed one canvas at a time, with backpressure: a frame waits while
// the encoder's queue is long, so memory stays bounded and the page keeps breathing. What
// the chunks become (WebM, MP4) is the muxer's business.

import type { LayerCanvas } from "../frame/layer.ts";
import { videoConfig } from "./codecs.ts";
import { frameTimestamp } from "./plan.ts";
import type { SinkSpec } from "./frameSink.ts";

/** Frames queued in the encoder at most before add() waits. */
const MAX_QUEUE = 4;
/** A keyframe this often (s) besides the first: a player can seek. */
const KEYFRAME_SECONDS = 2;

export interface ChunkTarget {
  addVideoChunk(chunk: EncodedVideoChunk, meta?: EncodedVideoChunkMetadata): void;
}

export class CanvasVideoEncoder {
  private readonly encoder: VideoEncoder;
  private failure: Error | null = null;
  private readonly keyEvery: number;

  constructor(
    private readonly spec: SinkSpec,
    codec: string,
    target: ChunkTarget,
  ) {
    this.encoder = new VideoEncoder({
      output: (chunk, meta) => {
        try {
          target.addVideoChunk(chunk, meta);
        } catch (error) {
          this.failure = error as Error;
        }
      },
      error: (error) => {
        this.failure = error;
      },
    });
    const { width, height, plan } = spec;
    this.encoder.configure(videoConfig(codec, width, height, plan.fps));
    this.keyEvery = Math.max(1, Math.round(KEYFRAME_SECONDS * plan.fps));
  }

  private check(): void {
    if (this.failure !== null) throw new Error(`video encoding failed: ${this.failure.message}`);
  }

  /** Waits for the encoder's queue to drain below MAX_QUEUE (its dequeue event, or a short poll). */
  private async roomInQueue(): Promise<void> {
    while (this.encoder.encodeQueueSize >= MAX_QUEUE && this.encoder.state === "configured") {
      await new Promise<void>((resolve) => {
        const done = () => {
          clearTimeout(timer);
          this.encoder.removeEventListener("dequeue", done);
          resolve();
        };
        const timer = setTimeout(done, 20);
        this.encoder.addEventListener("dequeue", done);
      });
      this.check();
    }
  }

  async add(canvas: LayerCanvas, k: number): Promise<void> {
    this.check();
    const { plan } = this.spec;
    const timestamp = frameTimestamp(plan, k);
    const frame = new VideoFrame(canvas, { timestamp, duration: frameTimestamp(plan, k + 1) - timestamp });
    try {
      this.encoder.encode(frame, { keyFrame: k % this.keyEvery === 0 });
    } finally {
      frame.close();
    }
    await this.roomInQueue();
  }

  async flush(): Promise<void> {
    await this.encoder.flush();
    this.check();
    this.encoder.close();
  }

  cancel(): void {
    if (this.encoder.state !== "closed") this.encoder.close();
  }
}
