// WebM: VP9 or VP8 through WebCodecs, muxed by Mediabunny (muxer.ts), which writes the lap's
// duration and the loop's link in its Tags; where WebCodecs cannot, the canvas recorded by
// MediaRecorder instead (mediaRecorder.ts).

import { firstSupported, WEBM_CODECS } from "./codecs.ts";
import type { FrameSink, SinkSpec } from "./frameSink.ts";
import { PacketMuxer } from "./muxer.ts";
import { CanvasVideoEncoder } from "./videoEncoding.ts";

export async function openWebM(spec: SinkSpec): Promise<FrameSink> {
  const { width, height, plan } = spec;
  const codec = await firstSupported(WEBM_CODECS, width, height, plan.fps);
  if (codec === null) {
    const { openMediaRecorder } = await import("./mediaRecorder.ts");
    return openMediaRecorder(spec);
  }
  const muxer = new PacketMuxer("webm", codec.muxerCodec, plan.fps, spec.comment);
  await muxer.start();
  const encoder = new CanvasVideoEncoder(spec, codec.codec, muxer);
  return {
    description: `WebM, ${codec.muxerCodec === "vp9" ? "VP9" : "VP8"}`,
    add: (canvas, k) => encoder.add(canvas, k),
    async finish() {
      await encoder.flush();
      return new Blob([await muxer.finish()], { type: "video/webm" });
    },
    cancel: () => {
      encoder.cancel();
      muxer.cancel();
    },
  };
}
