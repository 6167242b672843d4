// The compact layout's two toggles (phones, landscape phones, small tablets: COMPACT_QUERY). The
// panel is a drawer behind the "Controls" button and the plots fold behind "Plots"; both start
// closed, so the loop gets the screen. Each toggle only flips a data attribute on the root that
// the stylesheet reads inside its compact media query: at desktop sizes nothing changes, and
// opening or closing either touches neither the view nor the animation.

import { COMPACT_QUERY } from "./layout.ts";

export interface DrawerElements {
  /** Where the state is written: data-drawer, data-plots ("open" or absent). */
  root: HTMLElement;
  controlsButton: HTMLButtonElement;
  plotsButton: HTMLButtonElement;
}

type Part = "drawer" | "plots";

export class CompactToggles {
  private readonly onControls = () => this.toggle("drawer");
  private readonly onPlots = () => this.toggle("plots");
  private readonly onKey = (event: KeyboardEvent) => {
    if (event.key !== "Escape" || !this.isOpen("drawer")) return;
    const inside = this.el.root.ownerDocument.getElementById("gui-host")?.contains(event.target as Node) ?? false;
    this.set("drawer", false);
    if (inside) this.el.controlsButton.focus();
  };

  constructor(private readonly el: DrawerElements) {
    el.controlsButton.addEventListener("click", this.onControls);
    el.plotsButton.addEventListener("click", this.onPlots);
    // Capture: lil-gui keeps keys from leaving its panel.
    window.addEventListener("keydown", this.onKey, true);
    this.set("drawer", false);
    this.set("plots", false);
  }

  isOpen(part: Part): boolean {
    return this.el.root.dataset[part] === "open";
  }

  /** Opens or closes one; the two share the bottom of a phone screen, so opening one closes the other. */
  set(part: Part, open: boolean): void {
    if (open) this.el.root.dataset[part] = "open";
    else delete this.el.root.dataset[part];
    this.button(part).setAttribute("aria-expanded", String(open));
    if (open) this.set(part === "drawer" ? "plots" : "drawer", false);
  }

  toggle(part: Part): void {
    this.set(part, !this.isOpen(part));
  }

  private button(part: Part): HTMLButtonElement {
    return part === "drawer" ? this.el.controlsButton : this.el.plotsButton;
  }

  dispose(): void {
    this.el.controlsButton.removeEventListener("click", this.onControls);
    this.el.plotsButton.removeEventListener("click", this.onPlots);
    window.removeEventListener("keydown", this.onKey, true);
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
