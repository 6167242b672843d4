// Whether the address bar holds the loop on screen. An edit of more than 1 000 via points
// cannot be a link: then the query is cleared (url.ts) rather than left naming the loop before,
// a marker in the status line says "Not in the link" (its button says why and what to do), and
// leaving or reloading the page asks first, since nothing but an export would bring it back.

export class LinkState {
  private readonly marker: HTMLButtonElement;
  private inLink = true;
  private readonly onBeforeUnload = (event: BeforeUnloadEvent) => {
    event.preventDefault();
    event.returnValue = ""; // older engines ask only when this is set
  };

  /** `reason`: why the loop is not in the link, in a sentence (share.ts's unlinkableReason). */
  constructor(
    status: HTMLElement | undefined,
    private readonly reason: () => string | null,
    private readonly message: (text: string) => void,
  ) {
    this.marker = document.createElement("button");
    this.marker.type = "button";
    this.marker.className = "link-state";
    this.marker.textContent = "Not in the link";
    this.marker.title = "The address bar names no loop: this one is too big for a link. Export JSON to keep it.";
    this.marker.hidden = true;
    this.marker.addEventListener("click", () => this.message(this.reason() ?? "The link holds this loop"));
    const readout = status?.querySelector("#readout");
    if (readout) readout.after(this.marker);
    else status?.append(this.marker);
  }

  /** Whether the address bar now holds the document. */
  set(linkable: boolean): void {
    if (linkable === this.inLink) return;
    this.inLink = linkable;
    this.marker.hidden = linkable;
    if (linkable) window.removeEventListener("beforeunload", this.onBeforeUnload);
    else window.addEventListener("beforeunload", this.onBeforeUnload);
  }

  dispose(): void {
    window.removeEventListener("beforeunload", this.onBeforeUnload);
    this.marker.remove();
  }
}
