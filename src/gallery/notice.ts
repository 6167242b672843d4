// The link's problems, shown as the app shows them (src/app/notice.ts, which the gallery may not
// import): a dismissible notice, one line per value corrected, text only (it quotes the link).

export function showNotice(root: HTMLElement, title: string, lines: readonly string[]): void {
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
  close.addEventListener("click", () => {
    root.hidden = true;
    root.replaceChildren();
  });
  root.replaceChildren(heading, list, close);
  root.hidden = false;
}
