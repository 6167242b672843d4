import { describe, expect, it } from "vitest";
import { matchShortcut, SHORTCUTS, type KeyActions, type KeyState } from "../../../src/app/page/keyboard.ts";

const key = (k: string, mods: Partial<KeyState> = {}): KeyState => ({
  key: k,
  ctrlKey: false,
  metaKey: false,
  altKey: false,
  shiftKey: false,
  ...mods,
});

/** Runs the shortcut an event means and says which action it called. */
function actionOf(event: KeyState): string | null {
  const shortcut = matchShortcut(event);
  if (shortcut === null) return null;
  const called: string[] = [];
  const record = (name: string) => () => called.push(name);
  const actions: KeyActions = {
    togglePlay: record("togglePlay"),
    newSeed: record("newSeed"),
    morph: record("morph"),
    step: (direction, big) => called.push(`step ${direction}${big ? " big" : ""}`),
    fit: record("fit"),
    zoom: (factor) => called.push(`zoom ${factor}`),
    pan: (dx, dy) => called.push(`pan ${dx} ${dy}`),
    toggleHelp: record("toggleHelp"),
    escape: record("escape"),
    undo: record("undo"),
    redo: record("redo"),
    toggleEdit: record("toggleEdit"),
    deletePoint: record("deletePoint"),
    rerandomisePoint: record("rerandomisePoint"),
  };
  shortcut.run(actions, event);
  return called.join();
}

describe("the shortcut table", () => {
  it("maps keys to actions", () => {
    expect(actionOf(key(" "))).toBe("togglePlay");
    expect(actionOf(key("n"))).toBe("newSeed");
    expect(actionOf(key("N", { shiftKey: true }))).toBe("newSeed");
    expect(actionOf(key("m"))).toBe("morph");
    expect(actionOf(key("ArrowLeft"))).toBe("step -1");
    expect(actionOf(key("ArrowRight", { shiftKey: true }))).toBe("step 1 big");
    expect(actionOf(key("f"))).toBe("fit");
    expect(actionOf(key("?", { shiftKey: true }))).toBe("toggleHelp");
    expect(actionOf(key("Escape"))).toBe("escape");
    expect(actionOf(key("e"))).toBe("toggleEdit");
    expect(actionOf(key("Delete"))).toBe("deletePoint");
    expect(actionOf(key("Backspace"))).toBe("deletePoint");
    expect(actionOf(key("r"))).toBe("rerandomisePoint");
    // The view without a pointer: zoom about the middle, pan by a tenth of the view.
    expect(actionOf(key("+", { shiftKey: true }))).toBe("zoom 1.25");
    expect(actionOf(key("="))).toBe("zoom 1.25");
    expect(actionOf(key("-"))).toBe("zoom 0.8");
    expect(actionOf(key("w"))).toBe("pan 0 0.1");
    expect(actionOf(key("A", { shiftKey: true }))).toBe("pan -0.1 0");
    expect(actionOf(key("s"))).toBe("pan 0 -0.1");
    expect(actionOf(key("d"))).toBe("pan 0.1 0");
    expect(actionOf(key("s", { ctrlKey: true }))).toBeNull(); // Ctrl+S: the browser's save
  });

  it("has Ctrl and ⌘ shortcuts for undo and redo", () => {
    expect(actionOf(key("z", { ctrlKey: true }))).toBe("undo");
    expect(actionOf(key("z", { metaKey: true }))).toBe("undo");
    expect(actionOf(key("Z", { ctrlKey: true, shiftKey: true }))).toBe("redo");
    expect(actionOf(key("z", { metaKey: true, shiftKey: true }))).toBe("redo");
    expect(actionOf(key("y", { ctrlKey: true }))).toBe("redo");
    expect(actionOf(key("y", { metaKey: true }))).toBeNull(); // ⌘Y: Safari's history
  });

  it("leaves other combinations to the browser", () => {
    expect(actionOf(key("z"))).toBeNull();
    expect(actionOf(key("n", { ctrlKey: true }))).toBeNull(); // Ctrl+N: a new window
    expect(actionOf(key("f", { metaKey: true }))).toBeNull(); // ⌘F: find
    expect(actionOf(key("n", { altKey: true }))).toBeNull();
    expect(actionOf(key("q"))).toBeNull();
    expect(actionOf(key("r", { ctrlKey: true }))).toBeNull(); // Ctrl+R: reload
  });

  it("documents every shortcut, and no key means two things", () => {
    const seen = new Set<string>();
    for (const shortcut of SHORTCUTS) {
      expect(shortcut.label.length).toBeGreaterThan(0);
      expect(shortcut.description.length).toBeGreaterThan(0);
      expect(shortcut.bindings.length).toBeGreaterThan(0);
      for (const b of shortcut.bindings) {
        for (const shift of b.shift === undefined ? [false, true] : [b.shift]) {
          const id = `${b.key.toLowerCase()}|${b.mod ?? false}|${shift}`;
          expect(seen.has(id), id).toBe(false);
          seen.add(id);
        }
      }
    }
  });
});
