// Edit mode put together: the mode (selection, actions), its pointer tool and the via-point
// table, fed from the stores and the stage. The app owns one and tells it when the loop or the
// settings change.

import { TOLERANCE_PX, type EditOverlay, type Scene } from "../../render/index.ts";
import type { Stage } from "../stage/stage.ts";
import type { ViewSettings } from "../store/viewSettings.ts";
import { viaPointsOf, type DocumentStore, type LoopDocument } from "../store/index.ts";
import type { Settings } from "../store/settings.ts";
import { DragTool } from "./dragTool.ts";
import { EditMode } from "./editMode.ts";
import { ViaTable } from "./viaTable.ts";

export interface EditingHost {
  readonly store: DocumentStore;
  readonly settings: Settings<ViewSettings>;
  readonly stage: Stage;
  /** The canvas that takes input: it shows a crosshair in edit mode. */
  readonly canvas: HTMLElement;
  /** Where the via-point table goes (inside a <details>). */
  readonly tableRoot: HTMLElement;
  scene(): Scene;
  message(text: string): void;
}

export class Editing {
  readonly mode: EditMode;
  readonly tool: DragTool;
  private readonly table: ViaTable;

  constructor(private readonly host: EditingHost) {
    const { store, settings, stage } = host;
    this.mode = new EditMode({
      store,
      settings,
      scene: host.scene,
      view: () => stage.getView(),
      message: host.message,
    });
    this.tool = new DragTool({
      edit: this.mode,
      view: () => stage.getView(),
      viewport: () => stage.getViewport(),
      viaPoints: () => host.scene().contour.viaPoints,
      polyline: () => host.scene().polyline(TOLERANCE_PX / stage.getView().scale),
      holdView: (hold) => stage.holdView(hold),
    });
    this.table = new ViaTable(host.tableRoot, {
      viaPoints: () => host.scene().contour.viaPoints,
      selected: () => settings.current.selected,
      select: (index) => this.mode.select(index),
      setPoint: (index, point) => {
        this.mode.setPoint(index, point, true);
        return viaPointsOf(store.document)[index] ?? null; // the value in use: the document's, not the scene's yet
      },
      message: host.message,
    });
    host.tableRoot.closest("details")?.addEventListener("toggle", () => this.table.update(this.edited()));
  }

  private edited(): boolean {
    return this.host.store.document.viaPoints !== null;
  }

  overlay(): EditOverlay | null {
    return this.mode.overlay();
  }

  documentChanged(doc: LoopDocument): void {
    this.mode.clampSelection(doc.params.viaPointCount);
  }

  sceneChanged(): void {
    this.table.update(this.edited());
  }

  settingsChanged(next: Readonly<ViewSettings>, previous: Readonly<ViewSettings>): void {
    this.host.canvas.classList.toggle("editing", next.editing);
    if (next.selected !== previous.selected) this.table.reveal();
  }
}
