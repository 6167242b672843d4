// Messages to the user, for every page that has them (the app, the gallery): a dismissible
// notice for problems found in the URL, and a short-lived message for corrected input. Text goes
// in through textContent only: these strings may quote whatever a link contained. Its look is
// notice.css; where the notice sits is each page's own stylesheet.

export function showNotice(root: HTMLElement, title: string, lines: readonly string[]): void {
  root.replaceChildren();
  const heading = document.createElement("strong");
  heading.textContent = title;
  const list = document.createElement("ul");
  for (const line of lines) {
    const item = document.createElement("li");
    item.textContent = line;
    list.append(item);
  }
  const close = document.createElement("button");
  close.type = "button";
  close.className = "dismiss";
  close.textContent = "Dismiss";
  close.addEventListener("click", () => hideNotice(root));
  root.append(heading, list, close);
  root.hidden = false;
}

export function hideNotice(root: HTMLElement): void {
  root.hidden = true;
  root.replaceChildren();
}

export class Toast {
  private timer: ReturnType<typeof setTimeout> | null = null;

  constructor(private readonly root: HTMLElement) {}

  show(text: string, ms = 4500): void {
    this.root.textContent = text;
    this.root.classList.add("visible");
    if (this.timer !== null) clearTimeout(this.timer);
    this.timer = setTimeout(() => this.root.classList.remove("visible"), ms);
  }
}
