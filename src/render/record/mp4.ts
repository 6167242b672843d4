// MP4: H.264 through WebCodecs, muxed by Mediabunny (muxer.ts) with the index at the front (plays
// while loading) and the loop's link in its udta tags.

import { firstSupported, MP4_CODECS } from "./codecs.ts";
import type { FrameSink, SinkSpec } from "./frameSink.ts";
import { PacketMuxer } from "./muxer.ts";
import { CanvasVideoEncoder } from "./videoEncoding.ts";

export async function openMP4(spec: SinkSpec): Promise<FrameSink> {
  const { width, height, plan } = spec;
  const codec = await firstSupported(MP4_CODECS, width, height, plan.fps);
  if (codec === null) throw new Error(`this browser cannot encode H.264 video at ${width} × ${height}`);
  const muxer = new PacketMuxer("mp4", codec.muxerCodec, plan.fps, spec.comment);
  await muxer.start();
  const encoder = new CanvasVideoEncoder(spec, codec.codec, muxer);
  return {
    description: "MP4, H.264",
    add: (canvas, k) => encoder.add(canvas, k),
    async finish() {
      await encoder.flush();
      return new Blob([await muxer.finish()], { type: "video/mp4" });
    },
    cancel: () => {
      encoder.cancel();
      muxer.cancel();
    },
  };
}
