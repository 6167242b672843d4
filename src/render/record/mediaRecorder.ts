// WebM where WebCodecs is missing: the frames copied onto a canvas whose stream MediaRecorder
// records. The recorder timestamps by the clock, so each frame is held for its own duration:
// this takes the lap's real time, and the file's timing is only as steady as the page.

import type { FrameSink, SinkSpec } from "./frameSink.ts";

const TYPES = ["video/webm;codecs=vp9", "video/webm;codecs=vp8", "video/webm"];

export function openMediaRecorder(spec: SinkSpec): FrameSink {
  if (typeof MediaRecorder === "undefined")
    throw new Error("this browser can record neither WebCodecs nor MediaRecorder video");
  const type = TYPES.find((t) => MediaRecorder.isTypeSupported(t));
  if (type === undefined) throw new Error("this browser's MediaRecorder writes no WebM");
  const canvas = Object.assign(document.createElement("canvas"), { width: spec.width, height: spec.height });
  const ctx = canvas.getContext("2d");
  if (ctx === null) throw new Error("no 2D canvas context available");
  const stream = canvas.captureStream(0);
  const track = stream.getVideoTracks()[0] as CanvasCaptureMediaStreamTrack;
  const recorder = new MediaRecorder(stream, { mimeType: type, videoBitsPerSecond: 8e6 });
  const chunks: Blob[] = [];
  recorder.ondataavailable = (e) => {
    if (e.data.size > 0) chunks.push(e.data);
  };
  recorder.start();
  const frameMs = spec.plan.frameSeconds * 1000;
  let due = performance.now();
  const stop = () => {
    for (const t of stream.getTracks()) t.stop();
  };
  return {
    description: "WebM (MediaRecorder)",
    async add(frame) {
      ctx.drawImage(frame, 0, 0);
      track.requestFrame();
      due += frameMs;
      const wait = due - performance.now();
      if (wait > 0) await new Promise((resolve) => setTimeout(resolve, wait));
    },
    finish() {
      return new Promise<Blob>((resolve) => {
        recorder.onstop = () => {
          stop();
          resolve(new Blob(chunks, { type: "video/webm" }));
        };
        recorder.stop();
      });
    },
    cancel() {
      recorder.onstop = null;
      if (recorder.state !== "inactive") recorder.stop();
      stop();
    },
  };
}
