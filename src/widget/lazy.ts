// What the widget loads only when a feature is first used (issue 21: the first file draws,
// animates and fits a loop without the rest). Each feature is one import(): Vite builds it into
// a chunk beside quintic-loop.js (vite.widget.config.ts) that imports what it shares with the
// first file back from it, and the npm package's lib/widget.js reaches it as a module file of
// its own. One load per page, shared by every element; a failed load is tried again next time.

import type { Generated } from "../core/index.ts";
import type { MorphConfig, MorphCycle, MorphCycleHost } from "./features/morphCycle.ts";

/** A module loaded on first use: `module` once it has arrived, `load()` to ask for it. */
export interface Lazy<M> {
  readonly name: string;
  readonly module: M | null;
  load(): Promise<M>;
}

function lazy<M>(name: string, importer: () => Promise<M>): Lazy<M> {
  let pending: Promise<M> | null = null;
  const feature: { name: string; module: M | null; load(): Promise<M> } = {
    name,
    module: null,
    load() {
      pending ??= importer().then(
        (module) => (feature.module = module),
        (error: unknown) => {
          pending = null;
          throw error;
        },
      );
      return pending;
    },
  };
  return feature;
}

/** The morph attribute's cycle (core's morph plan and interpolation). */
export const MORPH = lazy("morph", () => import("./features/morphCycle.ts"));
/** The control bar's buttons and slider, and Record's panel (the recorder itself loads on its first lap). */
export const CONTROL_BAR = lazy("controls", () => import("./features/controlBar.ts"));

/**
 * How a part of the widget asks for a feature: `then` runs (guarded by the element, so that
 * nothing throws into the host page) once the module is in; a failed load is one console error.
 */
export type Loader = <M>(feature: Lazy<M>, then: (module: M) => void) => void;

/** A track's draw and its edges (core's generateTrack, render's prepareTrack). */
export const TRACK = lazy("track", () => import("./features/track.ts"));
/** Colour by speed or curvature: the painter's colour step and the legend's figures. */
export const COLOUR = lazy("colour", () => import("./features/colour.ts"));
/** The retimed pace (core's retime). */
export const RETIME = lazy("retime", () => import("./features/retimePace.ts"));

/** The element's loader: `guard` runs what follows a load; `error` hears a load that failed. */
export function loader(guard: (run: () => void) => void, error: (message: string) => void): Loader {
  return (feature, then) => {
    feature.load().then(
      (module) => guard(() => then(module)),
      (failure: unknown) => error(`the ${feature.name} code did not load (${String(failure)})`),
    );
  };
}

/** The morph cycle behind its lazy code: nothing is loaded until a `morph` asks for it. */
export class MorphSlot {
  #cycle: MorphCycle | null = null;

  /** `retry`: the element updates again once the code is in (the cycle then starts). */
  constructor(
    private readonly host: MorphCycleHost,
    private readonly load: Loader,
    private readonly retry: () => void,
  ) {}

  get active(): boolean {
    return this.#cycle?.active === true;
  }

  /** MorphCycle.configure, once a morph time has loaded the cycle's code. */
  configure(seconds: number | null, config: MorphConfig, generated: Generated, changed: boolean): void {
    if (this.#cycle === null) {
      if (seconds === null) return;
      const code = MORPH.module;
      if (code === null) return this.load(MORPH, this.retry);
      this.#cycle = new code.MorphCycle(this.host);
    }
    this.#cycle.configure(seconds, config, generated, changed);
  }

  frame(now: number): void {
    this.#cycle?.frame(now);
  }

  resetClock(): void {
    this.#cycle?.resetClock();
  }
}
