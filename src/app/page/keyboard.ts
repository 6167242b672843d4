// Keyboard shortcuts, from one table: the help lists it and the handler matches against it, so a
// key cannot work without being documented or be documented without working. Keys belong to the
// focused control when it needs them (see focusNeedsKey); Escape always works.

export interface KeyActions {
  togglePlay(): void;
  newSeed(): void;
  morph(): void;
  step(direction: -1 | 1, big: boolean): void;
  fit(): void;
  /** Zooms about the middle of the view by `factor` (> 1: closer). */
  zoom(factor: number): void;
  /** Moves the view by a fraction of its width and height (+x: to the right, +y: up). */
  pan(dx: number, dy: number): void;
  toggleHelp(): void;
  escape(): void;
  undo(): void;
  redo(): void;
  toggleEdit(): void;
  deletePoint(): void;
  rerandomisePoint(): void;
}

export interface KeyBinding {
  /** KeyboardEvent.key; letters match either case. */
  readonly key: string;
  /** Ctrl, or ⌘ on a Mac. */
  readonly mod?: boolean;
  /** With mod: Ctrl only (⌘Y is Safari's history, not ours). */
  readonly ctrlOnly?: boolean;
  /** Must Shift be held (true) or not (false)? Absent: either, e.g. "?" needs Shift on most layouts. */
  readonly shift?: boolean;
}

export interface Shortcut {
  /** How the help spells the keys. */
  readonly label: string;
  readonly description: string;
  readonly bindings: readonly KeyBinding[];
  readonly run: (actions: KeyActions, event: KeyState) => void;
  /** Works while a text field has focus. */
  readonly whileTyping?: boolean;
}

/** One key press: a zoom step and a pan step (a fraction of the view). */
const KEY_ZOOM = 1.25;
const KEY_PAN = 0.1;
const PAN_KEYS = { w: [0, 1], a: [-1, 0], s: [0, -1], d: [1, 0] } as const;

export const SHORTCUTS: readonly Shortcut[] = [
  { label: "Space", description: "play / pause", bindings: [{ key: " " }], run: (a) => a.togglePlay() },
  { label: "N", description: "new seed", bindings: [{ key: "n" }], run: (a) => a.newSeed() },
  { label: "M", description: "morph to the next seed", bindings: [{ key: "m" }], run: (a) => a.morph() },
  {
    label: "← / →",
    description: "step t back / forward (Shift: a whole segment)",
    bindings: [{ key: "ArrowLeft" }, { key: "ArrowRight" }],
    run: (a, e) => a.step(e.key === "ArrowLeft" ? -1 : 1, e.shiftKey),
  },
  { label: "F", description: "fit the view", bindings: [{ key: "f" }], run: (a) => a.fit() },
  {
    label: "+ / −",
    description: "zoom in / out about the middle of the view",
    bindings: [{ key: "+" }, { key: "=" }, { key: "-" }, { key: "_" }],
    run: (a, e) => a.zoom(e.key === "+" || e.key === "=" ? KEY_ZOOM : 1 / KEY_ZOOM),
  },
  {
    label: "W A S D",
    description: "pan the view up, left, down, right",
    bindings: [{ key: "w" }, { key: "a" }, { key: "s" }, { key: "d" }],
    run: (a, e) => {
      const [dx, dy] = PAN_KEYS[e.key.toLowerCase() as keyof typeof PAN_KEYS];
      a.pan(dx * KEY_PAN, dy * KEY_PAN);
    },
  },
  {
    label: "E",
    description: "edit mode: drag via points and their arrows",
    bindings: [{ key: "e" }],
    run: (a) => a.toggleEdit(),
  },
  {
    label: "Delete, Backspace",
    description: "delete the selected via point (edit mode)",
    bindings: [{ key: "Delete" }, { key: "Backspace" }],
    run: (a) => a.deletePoint(),
  },
  {
    label: "R",
    description: "re-randomise the selected via point (edit mode)",
    bindings: [{ key: "r" }],
    run: (a) => a.rerandomisePoint(),
  },
  {
    label: "Ctrl+Z (⌘Z)",
    description: "undo a change of the loop",
    bindings: [{ key: "z", mod: true, shift: false }],
    run: (a) => a.undo(),
  },
  {
    label: "Ctrl+Shift+Z, Ctrl+Y (⇧⌘Z)",
    description: "redo",
    bindings: [
      { key: "z", mod: true, shift: true },
      { key: "y", mod: true, ctrlOnly: true, shift: false },
    ],
    run: (a) => a.redo(),
  },
  { label: "? or H", description: "this help", bindings: [{ key: "?" }, { key: "h" }], run: (a) => a.toggleHelp() },
  {
    label: "Esc",
    description: "close help and notices",
    bindings: [{ key: "Escape" }],
    run: (a) => a.escape(),
    whileTyping: true,
  },
];

/** Mouse gestures, listed in the help after the keys (touch first on a touch screen: help.ts). */
export const MOUSE_HELP: readonly (readonly [string, string])[] = [
  ["Wheel, pinch", "zoom"],
  ["Drag", "pan (edit mode: on a via point or an arrow's square, move it)"],
  ["Shift / Alt while dragging", "keep it horizontal or vertical / steps of 0.001 instead of whole numbers"],
  ["Double-click", "reset the view (edit mode: on the curve, insert a via point)"],
];

/** Touch gestures. */
export const TOUCH_HELP: readonly (readonly [string, string])[] = [
  ["One finger", "pan (edit mode: on a via point or an arrow's square, move it)"],
  ["Two fingers", "pinch to zoom about their midpoint, and pan"],
  ["Double tap", "reset the view (edit mode: on the curve, insert a via point)"],
];

/** Every pointer gesture, mouse then touch. */
export const POINTER_HELP: readonly (readonly [string, string])[] = [...MOUSE_HELP, ...TOUCH_HELP];

function sameKey(a: string, b: string): boolean {
  return a.length === 1 && b.length === 1 ? a.toLowerCase() === b.toLowerCase() : a === b;
}

export interface KeyState {
  readonly key: string;
  readonly ctrlKey: boolean;
  readonly metaKey: boolean;
  readonly altKey: boolean;
  readonly shiftKey: boolean;
}

/** The shortcut an event means, or null. */
export function matchShortcut(event: KeyState, shortcuts: readonly Shortcut[] = SHORTCUTS): Shortcut | null {
  if (event.altKey) return null;
  const mod = event.ctrlKey || event.metaKey;
  for (const shortcut of shortcuts) {
    for (const b of shortcut.bindings) {
      if (!sameKey(b.key, event.key) || (b.mod ?? false) !== mod) continue;
      if (b.ctrlOnly && !event.ctrlKey) continue;
      if (b.shift !== undefined && b.shift !== event.shiftKey) continue;
      return shortcut;
    }
  }
  return null;
}

const NON_TEXT_INPUTS = new Set(["button", "checkbox", "color", "file", "image", "radio", "range", "reset", "submit"]);

/** The keys a focused panel button or checkbox acts on. */
const CONTROL_KEYS = new Set([" ", "Enter"]);

/**
 * Whether the focused element needs this key itself. A text field or a select needs every key
 * (its own Ctrl+Z included). A panel control (lil-gui's `.lil-controller`: a button, a checkbox)
 * needs Space and Enter, and so do the page's own buttons and folds; every other key is the
 * app's, so Delete or Ctrl+Z work right after clicking "Export JSON". Anywhere else (the canvas,
 * a lil-gui folder title) the shortcut wins, as it did before keys were caught on the way in.
 */
function focusNeedsKey(target: EventTarget | null, event: KeyState): boolean {
  if (!(target instanceof HTMLElement)) return false;
  const tag = target.tagName;
  const textEntry =
    target.isContentEditable ||
    tag === "TEXTAREA" ||
    tag === "SELECT" ||
    (tag === "INPUT" && !NON_TEXT_INPUTS.has((target as HTMLInputElement).type));
  if (textEntry) return true;
  if (event.ctrlKey || event.metaKey) return false;
  if (!CONTROL_KEYS.has(event.key)) return false;
  if (target.closest(".lil-controller") !== null) return true;
  // The page's own buttons and folds (Controls, Plots, a figure's button, the tables' folds):
  // Space and Enter press them, as a keyboard user expects. lil-gui's folder titles stay the
  // shortcut's, as before.
  return target.closest(".lil-gui") === null && (tag === "BUTTON" || tag === "SUMMARY" || tag === "A");
}

/** Listens for the shortcuts on `target`; returns the function that stops listening. */
export function bindKeys(actions: KeyActions, target: Window | HTMLElement = window): () => void {
  const onKey = (event: Event) => {
    const e = event as KeyboardEvent;
    const shortcut = matchShortcut(e);
    if (shortcut === null || (!shortcut.whileTyping && focusNeedsKey(e.target, e))) return;
    e.preventDefault();
    shortcut.run(actions, e);
  };
  // Capture: lil-gui stops keys from leaving its panel, and Ctrl+Z must work there too.
  target.addEventListener("keydown", onKey, true);
  return () => target.removeEventListener("keydown", onKey, true);
}
