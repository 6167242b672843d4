// Where the loop on screen comes from: the document, generated into a contour and its random
// points, then prepared for drawing. A hand edit that keeps the count and the parameters rebuilds
// only the segments next to the via points that moved (core's withViaPoints, bit-identical to a
// full build), so a drag at n = 10 000 costs a few segments, not the loop. A full generation
// of a large loop runs in a worker (./worker/), which flattens it for drawing too: the loop shown
// stays until the new one arrives, and only the newest document's loop is taken.

import { generate, withViaPoints, type Generated, type ParamName } from "../../core/index.ts";
import { seedAnalysisTable } from "../../render/plots/analysisSeries.ts";
import { prepareScene, type Scene } from "../../render/index.ts";
import { makeDocument, rememberTrackDraw, sameContour, type LoopDocument } from "../store/index.ts";
import { GeneratorBridge, type GenerateJob, type Seeds } from "../worker/bridge.ts";
import { generateJob } from "../worker/job.ts";
import { isTrackDraw, sceneTrackOf, withoutTrack } from "./trackLoop.ts";

/** Whether `next` differs from `previous` in its via points only. */
function onlyViaPointsMoved(previous: LoopDocument, next: LoopDocument): boolean {
  if (next.viaPoints === null || previous.seed !== next.seed) return false;
  return (Object.keys(next.params) as ParamName[]).every(
    (name) => name === "viaPointCount" || next.params[name] === previous.params[name],
  );
}

/**
 * Below this much work (via points + random points / 50) a generation takes a few milliseconds:
 * it stays in the page, where it is done within the frame that asked for it.
 */
export const WORKER_MIN_WORK = 200;

function offThread(doc: LoopDocument): boolean {
  // A track's draw may take up to 1 000 attempts: never on the page's thread when a worker can run.
  if (isTrackDraw(doc)) return true;
  const n = doc.viaPoints?.length ?? doc.params.viaPointCount;
  return n + doc.params.randPointCount / 50 >= WORKER_MIN_WORK;
}

interface Job extends GenerateJob {
  readonly doc: LoopDocument;
}

export interface LoopEvents {
  /** A loop generated off the main thread is now the source's loop. */
  loop(): void;
  /** The newest document's loop could not be generated: the previous loop stays. */
  failed(message: string): void;
}

export class LoopSource {
  /** The document of the loop shown. */
  private doc: LoopDocument;
  /** The document asked for last (the one shown, or the one being generated). */
  private wanted: LoopDocument;
  private result: Generated;
  private prepared: Scene;
  private bridge: GeneratorBridge<Job> | null = null;
  private waiters: (() => void)[] = [];
  /** The loop shown is a passing frame (a morph's), not the document's: the next update rebuilds. */
  private framed = false;

  /** Without `events`, every generation is done in the page (update returns when it is done). */
  constructor(
    doc: LoopDocument,
    private readonly events?: LoopEvents,
  ) {
    // A first loop heavy with random points: the curve at once, its points from the worker. (A
    // loop heavy with via points has no cheaper stand-in: it is built here, as before.)
    // A track to draw: the seed's ordinary loop stands in while the worker draws it.
    const first =
      events !== undefined && isTrackDraw(doc)
        ? makeDocument(doc.params, doc.seed, null)
        : events !== undefined && offThread(doc) && doc.params.randPointCount > 0
          ? makeDocument({ ...doc.params, randPointCount: 0 }, doc.seed, doc.viaPoints, null, doc.track)
          : doc;
    this.doc = this.wanted = first;
    let made: Generated;
    try {
      made = generateJob(first);
    } catch {
      // No worker to ask (events absent) and no valid track: the seed's ordinary loop.
      made = generate(first.params, first.seed, first.viaPoints);
      this.doc = this.wanted = makeDocument(first.params, first.seed, first.viaPoints);
    }
    this.result = made;
    this.prepared = prepareScene(this.result, undefined, [], sceneTrackOf(this.doc, this.result));
    if (first !== doc) this.update(doc);
  }

  get generated(): Generated {
    return this.result;
  }

  get scene(): Scene {
    return this.prepared;
  }

  /** Whether a newer document's loop is being generated (the loop shown is the previous one). */
  get pending(): boolean {
    return this.bridge?.pending ?? false;
  }

  /** Runs `then` once no loop is being generated: at once when none is. */
  whenSettled(then: () => void): void {
    if (this.pending) this.waiters.push(then);
    else then();
  }

  /**
   * The loop of `doc`; returns true when the source's loop changed now, false when it is the one
   * already shown or it is being generated (events.loop says when it arrives).
   */
  update(doc: LoopDocument): boolean {
    // The Drive limits are no part of the contour: a document that differs only in them is this loop.
    if (!this.framed && sameContour(doc, this.wanted)) return false;
    this.wanted = doc;
    if (!this.framed && sameContour(doc, this.doc)) {
      this.settle();
      return false;
    }
    const framed = this.framed;
    this.framed = false;
    if (!framed && !this.pending && onlyViaPointsMoved(this.doc, doc)) {
      this.result = withViaPoints(withoutTrack(this.result), doc.viaPoints!);
      this.prepared = prepareScene(this.result, this.prepared, [], sceneTrackOf(doc, this.result));
    } else if (this.events !== undefined && offThread(doc) && this.worker() !== null) {
      const { params, seed, viaPoints, track } = doc;
      this.bridge!.request({ doc, params, seed, viaPoints, track });
      return false;
    } else {
      let made: Generated;
      try {
        made = generateJob(doc);
      } catch (error) {
        // No valid track: the loop shown stays (events.failed says why).
        this.settle();
        this.events?.failed((error as Error).message);
        return false;
      }
      this.result = made;
      this.prepared = prepareScene(this.result, undefined, [], sceneTrackOf(doc, this.result));
      rememberTrackDraw(doc, made.contour.viaPoints);
    }
    this.doc = doc;
    this.settle();
    return true;
  }

  /**
   * Shows `generated`, a loop that is no document's (a morph's frame), until the next update; a
   * document's loop still being generated is dropped (update asks for it again).
   */
  showFrame(generated: Generated, seeds: Seeds | null): void {
    this.result = generated;
    this.prepared = prepareScene(generated, undefined, seeds?.polylines);
    if (seeds?.analysis) seedAnalysisTable(this.prepared, seeds.analysis);
    this.framed = true;
    this.settle();
  }

  /** The attempt a track's draw under way has reached, as its worker last said (0: not yet). */
  get trackAttempt(): number {
    return this.drawingTrack ? (this.bridge?.attempt ?? 0) : 0;
  }

  /** Whether the loop being generated is a track's draw (up to 1 000 attempts: Cancel is offered). */
  get drawingTrack(): boolean {
    return this.pending && isTrackDraw(this.wanted);
  }

  /**
   * Stops the generation under way (the worker is ended and a fresh one made): the loop shown
   * stays. Returns whether one was under way.
   */
  abort(): boolean {
    if (!this.pending) return false;
    this.bridge?.abort();
    this.wanted = this.doc;
    this.settle();
    return true;
  }

  /** The document of the loop shown (after a failure or a Cancel, the last good one). */
  get shownDocument(): LoopDocument {
    return this.doc;
  }

  dispose(): void {
    this.bridge?.dispose();
  }

  /** The bridge, made on first use; null when no worker can run here. */
  private worker(): GeneratorBridge<Job> | null {
    this.bridge ??= new GeneratorBridge<Job>({
      result: (generated, job, seeds) => {
        this.result = generated;
        this.prepared = prepareScene(generated, undefined, seeds.polylines, sceneTrackOf(job.doc, generated));
        rememberTrackDraw(job.doc, generated.contour.viaPoints);
        if (seeds.analysis !== null) seedAnalysisTable(this.prepared, seeds.analysis);
        this.doc = job.doc;
        this.framed = false;
        this.settle();
        this.events!.loop();
      },
      failed: (message) => {
        this.settle();
        this.events!.failed(message);
      },
    });
    return this.bridge.available ? this.bridge : null;
  }

  /** What waits for the newest loop may run (a loop in the page supersedes any in the worker). */
  private settle(): void {
    this.bridge?.cancel();
    for (const then of this.waiters.splice(0)) then();
  }
}
