// Whether anyone can see the element: on screen (IntersectionObserver) and the tab not hidden.
// The widget draws only while this holds, so a page of many loops costs only the visible ones.

export class Visibility {
  private onScreen = false;
  private observer: IntersectionObserver | null = null;
  private listening = false;

  constructor(
    private readonly target: Element,
    private readonly changed: (visible: boolean) => void,
  ) {}

  get visible(): boolean {
    return this.onScreen && document.visibilityState !== "hidden";
  }

  start(): void {
    if (this.observer !== null || this.listening) return;
    document.addEventListener("visibilitychange", this.tabChanged);
    this.listening = true;
    if (typeof IntersectionObserver === "undefined") {
      this.onScreen = true; // no way to know: behave as a plain animation
      this.changed(this.visible);
      return;
    }
    // The first callback arrives soon after observe() and says where the element is.
    this.observer = new IntersectionObserver((entries) => {
      const entry = entries[entries.length - 1];
      if (entry === undefined || entry.isIntersecting === this.onScreen) return;
      this.onScreen = entry.isIntersecting;
      this.changed(this.visible);
    });
    this.observer.observe(this.target);
  }

  stop(): void {
    this.observer?.disconnect();
    this.observer = null;
    if (this.listening) document.removeEventListener("visibilitychange", this.tabChanged);
    this.listening = false;
    this.onScreen = false;
  }

  private readonly tabChanged = (): void => {
    this.changed(this.visible);
  };
}

/** Whether the reader asked for less motion: the widget then starts paused. */
export function prefersReducedMotion(): boolean {
  return typeof matchMedia === "function" && matchMedia("(prefers-reduced-motion: reduce)").matches;
}
