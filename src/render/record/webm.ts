// WebM: VP9 or VP8 through WebCodecs, muxed by webm-muxer; where WebCodecs cannot, the canvas
// recorded by MediaRecorder instead (mediaRecorder.ts).

import { ArrayBufferTarget, Muxer } from "webm-muxer";
import { firstSupported, WEBM_CODECS } from "./codecs.ts";
import type { FrameSink, SinkSpec } from "./frameSink.ts";
import { CanvasVideoEncoder } from "./videoEncoding.ts";
import { setWebMDuration } from "./webmDuration.ts";

export async function openWebM(spec: SinkSpec): Promise<FrameSink> {
  const { width, height, plan } = spec;
  const codec = await firstSupported(WEBM_CODECS, width, height, plan.fps);
  if (codec === null) {
    const { openMediaRecorder } = await import("./mediaRecorder.ts");
    return openMediaRecorder(spec);
  }
  const muxer = new Muxer({
    target: new ArrayBufferTarget(),
    video: { codec: codec.muxerCodec, width, height, frameRate: plan.fps },
  });
  const encoder = new CanvasVideoEncoder(spec, codec.codec, muxer);
  return {
    description: `WebM, ${codec.muxerCodec === "V_VP9" ? "VP9" : "VP8"}`,
    add: (canvas, k) => encoder.add(canvas, k),
    async finish() {
      await encoder.flush();
      muxer.finalize();
      const bytes = new Uint8Array(muxer.target.buffer);
      // The muxer counts the lap up to the last frame's start; the file lasts to its end.
      setWebMDuration(bytes, plan.seconds * 1000);
      return new Blob([bytes], { type: "video/webm" });
    },
    cancel: () => encoder.cancel(),
  };
}
