// What folds, at every window size. The plots fold behind the "Plots" toggle everywhere; on a
// phone (COMPACT_QUERY) the panel is a drawer behind "Controls", and on a wider screen it folds
// to its title bar (lil-gui's own title button). Each toggle only writes a data attribute on the
// root (data-plots, data-drawer: "open" or absent) that the stylesheet reads; the view refits to
// what is left through the covers' resize observer (layout.ts).
//
// The app chooses only what the user has not: at load and on every resize, on a phone both start
// closed; wider, both start open, and when no clear rectangle of a third of the window each way
// is left, the plots fold, then the panel. What the user opened or folded stays so.

import { COMPACT_QUERY, hasRoom, observeCovers, type CoverElements } from "./layout.ts";

/** The toggles: the plots' at every size, the panel's drawer on a phone. */
export interface FoldButtons {
  controlsButton: HTMLButtonElement;
  plotsButton: HTMLButtonElement;
}

export interface FoldElements extends CoverElements, FoldButtons {
  /** Where the state is written: data-drawer, data-plots ("open" or absent). */
  root: HTMLElement;
  /** The stage canvas: the window the room is measured in. */
  stage: HTMLElement;
}

/** The wide layouts' panel, once built: lil-gui's root as a fold. */
export interface PanelFold {
  readonly open: boolean;
  /** Folds or unfolds at once (no animation: the layout is measured right after). */
  setOpen(open: boolean): void;
  /** Its title button: what the user folds it with, and where focus goes when it folds. */
  readonly title: HTMLElement;
  readonly domElement: HTMLElement;
}

/** lil-gui's root as a fold (structurally: this room does not import the panel). */
export function panelFold(gui: {
  readonly _closed: boolean;
  open(open: boolean): unknown;
  readonly $title: HTMLElement;
  readonly domElement: HTMLElement;
}): PanelFold {
  return {
    get open() {
      return !gui._closed;
    },
    setOpen: (open) => void gui.open(open),
    title: gui.$title,
    domElement: gui.domElement,
  };
}

type Part = "drawer" | "plots";

export class Folds {
  private plotsByUser = false;
  private panelByUser = false;
  private panel: PanelFold | null = null;
  private readonly compact = matchMedia(COMPACT_QUERY);
  private readonly onControls = () => this.set("drawer", !this.isOpen("drawer"));
  private readonly onPlots = () => {
    this.plotsByUser = true;
    this.set("plots", !this.isOpen("plots"));
  };
  private readonly onPanelTitle = () => (this.panelByUser = true);
  private readonly onKey = (event: KeyboardEvent) => {
    if (event.key !== "Escape" || !this.isOpen("drawer")) return;
    const inside = this.el.root.ownerDocument.getElementById("gui-host")?.contains(event.target as Node) ?? false;
    this.set("drawer", false);
    if (inside) this.el.controlsButton.focus();
  };
  // Before or after the stage's own resize handler: either way the last refit sees both changes.
  private readonly onResize = () => {
    this.arrange();
    this.refit();
  };
  private readonly unobserve: () => void;

  /**
   * `panelBuilt`: whether the panel exists yet (before, its place is kept for it); `refit`: the
   * room for the loop has changed (a resize, a fold, a drawer, a notice, the legend).
   */
  constructor(
    private readonly el: FoldElements,
    private readonly panelBuilt: () => boolean,
    private readonly refit: () => void,
  ) {
    el.controlsButton.addEventListener("click", this.onControls);
    el.plotsButton.addEventListener("click", this.onPlots);
    // Capture: lil-gui keeps keys from leaving its panel.
    window.addEventListener("keydown", this.onKey, true);
    window.addEventListener("resize", this.onResize);
    this.unobserve = observeCovers(el, refit);
    this.set("drawer", false);
    this.arrange();
  }

  /** Whether the layout as it is now leaves the loop a third of the window each way. */
  private hasRoom(): boolean {
    const { clientWidth: width, clientHeight: height } = this.el.stage;
    return hasRoom({ width, height, dpr: 1 }, this.el, this.panelBuilt());
  }

  isOpen(part: Part): boolean {
    return this.el.root.dataset[part] === "open";
  }

  /** Opens or closes one. On a phone the two share the bottom of the screen: opening one closes the other. */
  set(part: Part, open: boolean): void {
    if (!open) this.keepFocus(part === "plots" ? this.el.plots : null, this.el.plotsButton);
    if (open) this.el.root.dataset[part] = "open";
    else delete this.el.root.dataset[part];
    this.button(part).setAttribute("aria-expanded", String(open));
    if (open && this.compact.matches) this.set(part === "drawer" ? "plots" : "drawer", false);
  }

  /** The panel is built: from now on it folds too, and the user's clicks on its title are theirs. */
  attachPanel(panel: PanelFold): void {
    this.panel = panel;
    panel.title.addEventListener("click", this.onPanelTitle);
    this.arrange();
  }

  /** At load and on a resize: what the user has not chosen, chosen by the room there is. */
  arrange(): void {
    const panel = this.panel !== null && !this.panelByUser ? this.panel : null;
    if (this.compact.matches) {
      if (!this.plotsByUser) this.set("plots", false);
      // A panel folded for a wide window opens in the drawer.
      if (panel !== null && !panel.open) panel.setOpen(true);
      return;
    }
    if (!this.plotsByUser) this.set("plots", true);
    panel?.setOpen(true);
    if (this.hasRoom()) return;
    if (!this.plotsByUser) {
      this.set("plots", false);
      if (this.hasRoom()) return;
    }
    if (panel !== null) {
      this.keepFocus(panel.domElement, panel.title);
      panel.setOpen(false);
    }
  }

  /** Focus inside what is about to fold moves to its toggle, so keyboard users keep their place. */
  private keepFocus(folding: HTMLElement | null, toggle: HTMLElement): void {
    const active = this.el.root.ownerDocument.activeElement;
    if (folding !== null && active !== null && active !== toggle && folding.contains(active)) toggle.focus();
  }

  private button(part: Part): HTMLButtonElement {
    return part === "drawer" ? this.el.controlsButton : this.el.plotsButton;
  }

  dispose(): void {
    this.el.controlsButton.removeEventListener("click", this.onControls);
    this.el.plotsButton.removeEventListener("click", this.onPlots);
    this.panel?.title.removeEventListener("click", this.onPanelTitle);
    window.removeEventListener("keydown", this.onKey, true);
    window.removeEventListener("resize", this.onResize);
    this.unobserve();
  }
}

/**
 * Runs `then` once the panel can be seen: at once at desktop sizes, else when the drawer first
 * opens or the layout stops being compact. A phone then spends nothing on a panel it has not
 * asked for (building lil-gui's controllers is the biggest task after the first frame).
 * Returns a function that stops waiting.
 */
export function whenPanelShown(root: HTMLElement, then: () => void): () => void {
  const compact = matchMedia(COMPACT_QUERY);
  const shown = () => !compact.matches || root.dataset.drawer === "open";
  if (shown()) {
    then();
    return () => {};
  }
  const observer = new MutationObserver(() => check());
  const stop = () => {
    observer.disconnect();
    compact.removeEventListener("change", check);
  };
  const check = () => {
    if (!shown()) return;
    stop();
    then();
  };
  observer.observe(root, { attributes: true, attributeFilter: ["data-drawer"] });
  compact.addEventListener("change", check);
  return stop;
}
