// What the marks on the stage are, on screen from the first visit: a one-line legend (via
// points, the via-point box, the random points, the tracing point; only the marks shown), in the
// theme's own colours. It can be put away (remembered by this browser) and brought back from the
// help. Text only (textContent); colours through the CSSOM, which a strict CSP allows where a
// style attribute would not be. It and the line that says what the app is sit under the title
// on a wide screen; on a phone the status line keeps to two lines, so they go to the bar of
// buttons at the bottom (placeGuide), which the view keeps clear like the status line.

import type { DisplayOptions, Theme } from "../../render/index.ts";
import "./guide.css";
import { COMPACT_QUERY } from "./layout.ts";

const STORAGE_KEY = "quintic-loops.marks-legend";

type Swatch = "ring" | "dot" | "box" | "square";

interface Entry {
  readonly key: string;
  readonly swatch: Swatch;
  readonly colour: (theme: Theme) => string;
  readonly text: string;
}

/** What each mark is, in a sentence: its entry's tooltip. */
const TITLES: Readonly<Record<string, string>> = {
  via: "Via points: the loop passes through each in turn, at t = 0, T, 2T, …",
  box: "The box the via points are drawn from (MIN/MAX_X_POS, MIN/MAX_Y_POS)",
  random: "Random points spread uniformly along the loop's length (the seed's method)",
  naive: "The same random numbers spent uniformly in t: they bunch where the point moves slowly",
  tracer: "The tracing point: where the loop is at time t",
  edit: "The selected via point's velocity and acceleration: drag the squares at the arrows' ends",
};

/** The entries a view shows, in reading order. */
function entries(display: Readonly<DisplayOptions>, randomPoints: number, editing: boolean): Entry[] {
  const out: Entry[] = [];
  const add = (key: string, swatch: Swatch, colour: (t: Theme) => string, text: string) =>
    out.push({ key, swatch, colour, text });
  if (display.viaPoints) add("via", "ring", (t) => t.viaPoint, "via point");
  if (display.viaBox) add("box", "box", (t) => t.viaBox, "via-point box");
  if (display.randomPoints && randomPoints > 0)
    add("random", "dot", (t) => t.randomPoint, "random point, uniform in length");
  if (display.naivePoints && randomPoints > 0) add("naive", "dot", (t) => t.naivePoint, "the same, uniformly in t");
  if (display.tracer) add("tracer", "dot", (t) => t.tracer, "tracing point at t");
  if (editing) add("edit", "square", (t) => t.velocity, "square: drag v or a");
  return out;
}

function remembered(): boolean {
  try {
    return localStorage.getItem(STORAGE_KEY) === "hidden";
  } catch {
    return false; // storage refused (private mode, a sandbox): shown, as on a first visit
  }
}

function remember(hidden: boolean): void {
  try {
    if (hidden) localStorage.setItem(STORAGE_KEY, "hidden");
    else localStorage.removeItem(STORAGE_KEY);
  } catch {
    // Not remembered: it is only a preference.
  }
}

export class MarksLegend {
  readonly root: HTMLElement;
  private readonly list: HTMLUListElement;
  private shown = "";

  constructor() {
    this.root = document.createElement("section");
    this.root.id = "marks-legend";
    this.root.setAttribute("aria-label", "What the marks are");
    this.list = document.createElement("ul");
    const hide = document.createElement("button");
    hide.type = "button";
    hide.className = "marks-legend-hide";
    hide.textContent = "×";
    hide.setAttribute("aria-label", "Hide the legend");
    hide.title = "Hide the legend (the help, ?, brings it back)";
    hide.addEventListener("click", () => this.setVisible(false));
    this.root.append(this.list, hide);
    this.root.hidden = remembered();
  }

  /** Shows or puts away the legend, and remembers it. */
  setVisible(visible: boolean): void {
    this.root.hidden = !visible;
    remember(!visible);
  }

  /** The marks shown now, in the theme's colours; does nothing when nothing changed. */
  update(display: Readonly<DisplayOptions>, randomPoints: number, editing: boolean, theme: Theme): void {
    const list = entries(display, randomPoints, editing);
    const key = `${theme.name}|${list.map((e) => e.key).join(",")}`;
    if (key === this.shown) return;
    this.shown = key;
    this.list.replaceChildren(
      ...list.map((entry) => {
        const item = document.createElement("li");
        const swatch = document.createElement("span");
        swatch.className = `mark-swatch mark-${entry.swatch}`;
        swatch.setAttribute("aria-hidden", "true");
        const colour = entry.colour(theme);
        if (entry.swatch === "ring" || entry.swatch === "box") swatch.style.borderColor = colour;
        else swatch.style.backgroundColor = colour;
        item.append(swatch, entry.text);
        item.title = TITLES[entry.key] ?? "";
        return item;
      }),
    );
  }
}

/**
 * Puts the line that says what the app is (#about) and the legend under the title on a wide
 * screen, or at the top of the bottom bar on a compact one, and again when that changes.
 * Returns the function that stops following.
 */
export function placeGuide(legend: MarksLegend, status?: HTMLElement, bar?: HTMLElement): () => void {
  const about = status?.ownerDocument.getElementById("about");
  const parts = about ? [about, legend.root] : [legend.root];
  if (typeof matchMedia !== "function") return () => {};
  const compact = matchMedia(COMPACT_QUERY);
  const place = () => {
    if (compact.matches && bar !== undefined) bar.prepend(...parts);
    else status?.append(...parts);
  };
  place();
  compact.addEventListener("change", place);
  return () => compact.removeEventListener("change", place);
}
