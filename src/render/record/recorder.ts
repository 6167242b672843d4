// One lap recorded: frames drawn off screen from t (never from the clock) and fed to a format's
// sink one at a time, yielding to the page every few frames (SLICE_MS) so that it stays
// responsive and the progress bar moves. Loaded on the first recording, with the sinks it needs.

import { fileMetadata } from "../../core/index.ts";
import { mediaComment } from "../../core/internal.ts";
import { lapTimes, OffscreenFrames } from "../time/frameAt.ts";
import type { Frame } from "../frame/painter.ts";
import { fitView } from "../scene/view.ts";
import { fileBase } from "../file/download.ts";
import { EXTENSIONS, framePlan, lapSeconds, recordViewport, type FramePlan, type RecordFormat } from "./plan.ts";
import type { RecordRequest } from "./request.ts";
import { openSink, type FrameSink } from "./sink.ts";

/**
 * Frames are drawn and encoded for this long (ms) before the page gets its turn: short enough
 * for input and the progress bar to stay fluid, long enough that the page's own frames (the
 * animation goes on underneath) do not take most of the time.
 */
const SLICE_MS = 24;

/** The loop's margin in a preset size's fitted view (the stage's own). */
const FIT_MARGIN = 0.05;

export interface Recording {
  blob: Blob;
  name: string;
  description: string;
  plan: FramePlan;
  width: number;
  height: number;
}

/** A task of its own, without setTimeout's clamping: the page paints and handles input between frames. */
function yieldToPage(): Promise<void> {
  return new Promise((resolve) => {
    const channel = new MessageChannel();
    channel.port1.onmessage = () => {
      channel.port1.close();
      resolve();
    };
    channel.port2.postMessage(null);
  });
}

/** The keys of the theme that are opaque colours worth keeping exact in a palette. */
function keyColours(frame: Frame): string[] {
  const t = frame.theme;
  return [
    t.background,
    t.curve,
    t.trail,
    t.tracer,
    t.viaPoint,
    t.viaLabel,
    t.randomPoint,
    t.naivePoint,
    t.velocity,
    t.acceleration,
    ...t.segmentColours,
  ];
}

/** Pixels of a few frames spread over the lap, one after another, for a palette. */
function samplePixels(frames: OffscreenFrames, frameAt: (k: number) => Frame, count: number): Uint8ClampedArray {
  const picks = [0, Math.floor(count / 3), Math.floor((2 * count) / 3), count - 1];
  const size = frames.width * frames.height * 4;
  const out = new Uint8ClampedArray(size * picks.length);
  picks.forEach((k, i) => {
    frames.draw(frameAt(k));
    out.set(frames.pixels(), i * size);
  });
  frames.reset();
  return out;
}

/**
 * Records one lap of `request` as `format`; null when `signal` aborted it (nothing is left
 * behind). `progress(done, total)` follows each frame.
 */
export async function recordLap(
  request: RecordRequest,
  format: RecordFormat,
  progress: (done: number, total: number) => void,
  signal: AbortSignal,
): Promise<Recording | null> {
  const { scene, options, theme, speed, pacing, size, fps } = request;
  const viewport = recordViewport(size, request.viewport, format);
  const view = size === "view" ? request.view : fitView(request.box, viewport, FIT_MARGIN);
  const plan = framePlan(lapSeconds(speed), fps, format);
  const profile = request.profile ?? null;
  const times = lapTimes(scene.contour, pacing, plan.count, profile);
  const frames = new OffscreenFrames(viewport);
  const frameAt = (k: number): Frame => ({ scene, view, t: times[k], options, theme, edit: null });

  progress(0, plan.count);
  // The file leads back to its loop: the share link, or the JSON of a loop no link can hold.
  const retime = profile !== null && profile.length === scene.contour.length ? profile : null;
  const comment = mediaComment(fileMetadata(scene.generated, request.linkBase, { retime }));
  const spec = { width: frames.width, height: frames.height, plan, comment };
  const sink: FrameSink = await openSink(
    format,
    format === "gif"
      ? { ...spec, sample: samplePixels(frames, frameAt, plan.count), keyColours: keyColours(frameAt(0)) }
      : spec,
  );
  try {
    let slice = performance.now();
    for (let k = 0; k < plan.count; k++) {
      if (signal.aborted) break;
      await sink.add(frames.draw(frameAt(k)), k);
      progress(k + 1, plan.count);
      if (performance.now() - slice >= SLICE_MS) {
        await yieldToPage();
        slice = performance.now();
      }
    }
    if (signal.aborted) {
      sink.cancel();
      return null;
    }
    const blob = await sink.finish();
    if (signal.aborted) return null;
    const name = `${fileBase(scene.generated.seed)}.${EXTENSIONS[format]}`;
    return { blob, name, description: sink.description, plan, width: frames.width, height: frames.height };
  } catch (error) {
    sink.cancel();
    throw error;
  }
}
