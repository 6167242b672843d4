// The `contour-change` event's detail: what an embedder needs to save or share the loop shown.

import { toJSON, type Generated } from "../core/index.ts";

/**
 * The detail of `contour-change`, which a <quintic-loop> dispatches (bubbling, composed) after
 * each new loop it shows: `el.addEventListener("contour-change", (e) => save(e.detail.json))`.
 */
export interface ContourChangeDetail {
  /** The share query of the contour now shown (seed first, then non-default keys). */
  readonly query: string;
  /** core's toJSON of it: the same text the app's Export JSON saves. Built on first read. */
  readonly json: string;
}

/** The JSON is built only if someone reads it: most pages never do, and a big loop's is large. */
export function contourChangeDetail(generated: Generated, query: string): ContourChangeDetail {
  let json: string | null = null;
  return {
    query,
    get json() {
      json ??= toJSON(generated);
      return json;
    },
  };
}

/** Dispatches `contour-change` (bubbling, composed) from `target` for the loop now shown. */
export function dispatchContourChange(target: EventTarget, generated: Generated, query: string): void {
  const detail = contourChangeDetail(generated, query);
  target.dispatchEvent(
    new CustomEvent<ContourChangeDetail>("contour-change", { bubbles: true, composed: true, detail }),
  );
}
