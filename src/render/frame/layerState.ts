// What a painter's cached layer was drawn from (loopPainter.ts): one frame's inputs, and the
// checks that tell whether a layer still shows what the next frame asks of it.

import type { Theme } from "../colour/theme.ts";
import type { DisplayOptions } from "../scene/options.ts";
import type { Scene, ScenePolyline } from "../scene/scene.ts";
import { sameView, type View } from "../scene/view.ts";
import type { EditOverlay, LiveEdit } from "./handles.ts";

export interface Frame {
  scene: Scene;
  view: View;
  /** Global time of the tracing point. */
  t: number;
  options: DisplayOptions;
  theme: Theme;
  /** Edit mode: the selected via point's handles, drawn with the marks. */
  edit?: EditOverlay | null;
}

/**
 * What a cached layer was last drawn from: it stays while all of it is the same. Which options
 * count is OPTION_LAYERS's to say (options.ts), never a list here, so a new option cannot be
 * forgotten; a theme counts as the object it is.
 */
export interface LayerState {
  /** A copy of the options it was drawn with; null: it holds nothing usable. */
  options: DisplayOptions | null;
  theme: Theme | null;
  /** Device pixels. */
  width: number;
  height: number;
  scene: Scene | null;
  view: View | null;
  line: ScenePolyline | null;
  /** Pen mode: polyline drawn up to this index. */
  drawnTo: number;
  edit: EditOverlay | null;
  /** The drag it was drawn for (its still part only), or null: drawn whole. */
  liveId: number | null;
}

export const blank = (): LayerState => ({
  options: null,
  theme: null,
  width: 0,
  height: 0,
  scene: null,
  view: null,
  line: null,
  drawnTo: 0,
  edit: null,
  liveId: null,
});

export function sameOverlay(a: EditOverlay | null, b: EditOverlay | null): boolean {
  if (a === null || b === null) return a === b;
  return (
    a.selected === b.selected && a.velocityScale === b.velocityScale && a.accelerationScale === b.accelerationScale
  );
}

/**
 * Whether `state` shows what `frame` asks of a layer that depends on `fields` of the options.
 * `live`: a drag under way, whose still part stays the same while each frame brings a new scene.
 */
export function shows(
  state: LayerState,
  frame: Frame,
  fields: readonly (keyof DisplayOptions)[],
  width: number,
  height: number,
  live: LiveEdit | null,
): boolean {
  const drawn = state.options;
  if (drawn === null || state.theme !== frame.theme || state.liveId !== (live?.id ?? null)) return false;
  if (live === null && state.scene !== frame.scene) return false;
  if (state.width !== width || state.height !== height) return false;
  for (const name of fields) if (drawn[name] !== frame.options[name]) return false;
  return state.view !== null && sameView(state.view, frame.view);
}

export function drawnFrom(
  frame: Frame,
  width: number,
  height: number,
  line: ScenePolyline | null,
  drawnTo: number,
  live: LiveEdit | null = null,
): LayerState {
  const { scene, view, options, theme } = frame;
  const edit = frame.edit ?? null;
  return { options: { ...options }, theme, width, height, scene, view, line, drawnTo, edit, liveId: live?.id ?? null };
}
