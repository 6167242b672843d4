// Keyboard shortcuts. Keys typed into a text field belong to the field, not to us.

export interface KeyActions {
  togglePlay(): void;
  newSeed(): void;
  step(direction: -1 | 1, big: boolean): void;
  fit(): void;
  toggleHelp(): void;
  escape(): void;
}

export const SHORTCUTS: readonly [string, string][] = [
  ["Space", "play / pause"],
  ["N", "new seed"],
  ["← / →", "step t back / forward (Shift: a whole segment)"],
  ["F", "fit the view"],
  ["?", "this help"],
  ["Esc", "close help and notices"],
  ["Wheel, pinch", "zoom"],
  ["Drag", "pan"],
  ["Double-click", "reset the view"],
];

function isTyping(target: EventTarget | null): boolean {
  if (!(target instanceof HTMLElement)) return false;
  return (
    target.isContentEditable ||
    target.tagName === "INPUT" ||
    target.tagName === "TEXTAREA" ||
    target.tagName === "SELECT"
  );
}

export function bindKeys(actions: KeyActions): void {
  window.addEventListener("keydown", (event) => {
    if (event.ctrlKey || event.metaKey || event.altKey) return;
    if (event.key === "Escape") {
      actions.escape();
      return;
    }
    if (isTyping(event.target)) return;
    // A focused button would also "click" on space: the shortcut wins.
    switch (event.key) {
      case " ":
        actions.togglePlay();
        break;
      case "n":
      case "N":
        actions.newSeed();
        break;
      case "ArrowLeft":
        actions.step(-1, event.shiftKey);
        break;
      case "ArrowRight":
        actions.step(1, event.shiftKey);
        break;
      case "f":
      case "F":
        actions.fit();
        break;
      case "?":
      case "h":
      case "H":
        actions.toggleHelp();
        break;
      default:
        return;
    }
    event.preventDefault();
  });
}
