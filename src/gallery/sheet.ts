// "Export plot sheet" (issue 20): the loops of the tiles in view on one plotter page, A4
// landscape, a layer each named by its seed (core's toPlotSheet), each with its seed as a
// single-stroke label if asked. Each loop is generated again on the page, one a task, so that a
// sheet of large loops shows its progress and never freezes the page for the whole sheet.

import { generate, generateTrack, toPlotSheet, type ContourParams, type Generated } from "../core/index.ts";
import type { TrackKeys } from "../core/internal.ts";
import { fileBase, saveBlob } from "../render/file/download.ts";

/** What the sheet needs of a tile. */
export interface SheetTile {
  readonly seed: string;
  readonly state: string;
  readonly item: Element;
}

export interface SheetRequest {
  params: ContourParams;
  track: TrackKeys | null;
  /** The list's name, for the file's name. */
  from: string;
  labels: boolean;
  /** What the button's status line says as the sheet is made. */
  progress(text: string): void;
}

/** The tiles in the viewport now (measured, not the observers' last word, which may lag a scroll). */
function inView(tiles: readonly SheetTile[]): SheetTile[] {
  return tiles.filter((t) => {
    const r = t.item.getBoundingClientRect();
    return r.bottom > 0 && r.top < innerHeight && r.right > 0 && r.left < innerWidth;
  });
}

const nextTask = () => new Promise<void>((resolve) => setTimeout(resolve, 0));

/**
 * Generates the loops of `tiles` and saves their sheet; resolves with what the status line then
 * says (how many loops, and the skipped ones), rejects with the core's sentence.
 */
export async function exportSheet(tiles: readonly SheetTile[], request: SheetRequest): Promise<string> {
  const visible = inView(tiles);
  if (visible.length === 0) throw new Error("No loop in view to put on a sheet: scroll to some tiles first.");
  // Tiles whose seed has no valid track are left out (a failed tile would fail again).
  const shown = visible.filter((t) => t.state !== "no-track" && t.state !== "failed");
  let skipped = visible.length - shown.length;
  const loops: Generated[] = [];
  for (const [k, tile] of shown.entries()) {
    request.progress(`Preparing the plot sheet: loop ${k + 1} of ${shown.length}…`);
    await nextTask();
    if (request.track === null) loops.push(generate(request.params, tile.seed));
    else {
      try {
        loops.push(generateTrack(request.params, tile.seed, request.track));
      } catch (error) {
        if (!(error instanceof RangeError) || !error.message.startsWith("no valid track")) throw error;
        skipped++;
      }
    }
  }
  if (loops.length === 0) {
    throw new Error(
      request.track === null
        ? "None of the tiles in view could be drawn: there is nothing to plot."
        : "None of the tiles in view has a valid track: there is nothing to plot.",
    );
  }
  const sheet = toPlotSheet(loops, { size: "A4", orientation: "landscape", labels: request.labels });
  saveBlob(
    `${fileBase(request.from).replace(/^quintic-loop-/, "quintic-loops-sheet-")}.svg`,
    new Blob([sheet], { type: "image/svg+xml" }),
  );
  const what = `${loops.length} ${loops.length === 1 ? "loop" : "loops"}`;
  return `Plot sheet of ${what} saved${skipped > 0 ? ` (${skipped} without a ${request.track === null ? "loop" : "valid track"} left out)` : ""}.`;
}
