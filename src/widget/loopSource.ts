// The loop a configuration shows, and its pace: the seed's loop at once (core's generate and
// render's prepareScene, in the first file); a track (features/track.ts) and a retimed pace
// (features/retimePace.ts) once their code has loaded (lazy.ts). Nothing is half-shown: a track
// whose code is still on its way shows nothing new yet, and no valid track shows only the sentence.

import { generate, type Contour, type Generated, type SpeedProfile } from "../core/index.ts";
import { prepareScene, type Scene } from "../render/index.ts";
import type { WidgetConfig } from "./attributes.ts";
import { RETIME, TRACK, type Loader } from "./lazy.ts";

/** A loop to show (with the sentence to say about it, if any), or only the sentence: nothing to show. */
export type Built =
  | { readonly generated: Generated; readonly scene: Scene; readonly problem: string | null }
  | { readonly generated: null; readonly scene: null; readonly problem: string };

export class LoopSource {
  /** `retry`: the element updates again (the code a configuration needed has arrived). */
  constructor(
    private readonly load: Loader,
    private readonly retry: () => void,
  ) {}

  /** The loop of `config`, or null while a track's code loads (retry follows). */
  build(config: WidgetConfig): Built | null {
    const keys = config.track;
    if (keys === null) {
      const generated = generate(config.params, config.seed, config.viaPoints);
      return { generated, scene: prepareScene(generated), problem: null };
    }
    const code = TRACK.module;
    if (code === null) {
      this.load(TRACK, this.retry);
      return null;
    }
    const built = code.trackLoop({ ...config, track: keys });
    if (built.generated === null) return { generated: null, scene: null, problem: built.problem };
    const scene = prepareScene(built.generated, undefined, [], built.track);
    return { generated: built.generated, scene, problem: built.problem };
  }

  /**
   * The retimed lap `contour` is paced by (pacing "retimed"), given to `use` now or once its code
   * has loaded: null without limits or another pacing; `warn` hears why a loop has none.
   */
  pace(
    config: WidgetConfig,
    contour: Contour,
    use: (profile: SpeedProfile | null) => void,
    warn: (message: string) => void,
  ): void {
    const limits = config.retime;
    if (limits === null || config.display.pacing !== "retimed") return use(null);
    const code = RETIME.module;
    if (code === null) {
      use(null); // the loop's own pace until the profile is in
      this.load(RETIME, () => this.pace(config, contour, use, warn));
      return;
    }
    const { profile, problem } = code.retimedPace(contour, limits);
    if (problem !== null) warn(problem);
    use(profile);
  }
}
