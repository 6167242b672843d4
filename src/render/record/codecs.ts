// Which video codecs this browser can encode through WebCodecs, for a given picture size. Small
// and loaded with the panel: the MP4 button shows only where H.264 encoding exists.

export interface VideoCodec {
  /** WebCodecs codec string. */
  codec: string;
  /** The muxer's (Mediabunny's) name for it. */
  muxerCodec: "vp9" | "vp8" | "avc";
}

/** VP9 (profile 0, 8 bit), then VP8. */
export const WEBM_CODECS: readonly VideoCodec[] = [
  { codec: "vp09.00.40.08", muxerCodec: "vp9" },
  { codec: "vp8", muxerCodec: "vp8" },
];

/** H.264 High then Baseline, level 4.0 (up to 1080p at 30 fps; 5.1 for more). */
export const MP4_CODECS: readonly VideoCodec[] = [
  { codec: "avc1.640033", muxerCodec: "avc" },
  { codec: "avc1.640028", muxerCodec: "avc" },
  { codec: "avc1.42E028", muxerCodec: "avc" },
];

/** Bits per second for crisp thin lines: about 0.12 bit per pixel per frame, 1–40 Mbit/s. */
export function bitrateFor(width: number, height: number, fps: number): number {
  return Math.round(Math.min(40e6, Math.max(1e6, width * height * fps * 0.12)));
}

export function videoConfig(codec: string, width: number, height: number, fps: number): VideoEncoderConfig {
  return {
    codec,
    width,
    height,
    framerate: fps,
    bitrate: bitrateFor(width, height, fps),
    ...(codec.startsWith("avc1") ? { avc: { format: "avc" as const } } : {}),
  };
}

/** The first of `codecs` this browser encodes at this size, or null (no WebCodecs, or none). */
export async function firstSupported(
  codecs: readonly VideoCodec[],
  width: number,
  height: number,
  fps: number,
): Promise<VideoCodec | null> {
  if (typeof VideoEncoder === "undefined") return null;
  for (const candidate of codecs) {
    try {
      const { supported } = await VideoEncoder.isConfigSupported(videoConfig(candidate.codec, width, height, fps));
      if (supported) return candidate;
    } catch {
      // A codec string this browser does not parse: not supported.
    }
  }
  return null;
}

/** Whether MP4 can be recorded at all here (checked at 720p, 30 fps). */
export function canRecordMP4(): Promise<boolean> {
  return firstSupported(MP4_CODECS, 1280, 720, 30).then((codec) => codec !== null);
}
