// MP4: H.264 through WebCodecs, muxed by mp4-muxer, the index at the front (plays while loading).

import { ArrayBufferTarget, Muxer } from "mp4-muxer";
import { firstSupported, MP4_CODECS } from "./codecs.ts";
import type { FrameSink, SinkSpec } from "./frameSink.ts";
import { CanvasVideoEncoder } from "./videoEncoding.ts";

export async function openMP4(spec: SinkSpec): Promise<FrameSink> {
  const { width, height, plan } = spec;
  const codec = await firstSupported(MP4_CODECS, width, height, plan.fps);
  if (codec === null) throw new Error(`this browser cannot encode H.264 video at ${width} × ${height}`);
  const muxer = new Muxer({
    target: new ArrayBufferTarget(),
    video: { codec: "avc", width, height, frameRate: plan.fps },
    fastStart: "in-memory",
  });
  const encoder = new CanvasVideoEncoder(spec, codec.codec, muxer);
  return {
    description: "MP4, H.264",
    add: (canvas, k) => encoder.add(canvas, k),
    async finish() {
      await encoder.flush();
      muxer.finalize();
      return new Blob([muxer.target.buffer], { type: "video/mp4" });
    },
    cancel: () => encoder.cancel(),
  };
}
