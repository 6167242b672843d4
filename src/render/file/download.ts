// Saving a file from the page: an object URL on a transient link. The app and the widget both
// save this way (the widget inside its own shadow root, leaving the host page's DOM alone).

export function saveBlob(name: string, blob: Blob, parent: ParentNode = document.body): void {
  const url = URL.createObjectURL(blob);
  const link = document.createElement("a");
  link.href = url;
  link.download = name;
  link.rel = "noopener";
  parent.append(link);
  link.click();
  link.remove();
  // Revoke later: some browsers read the URL after click() returns.
  setTimeout(() => URL.revokeObjectURL(url), 10_000);
}

/** A file name from a seed, which may hold anything a link carried. */
export function fileBase(seed: string): string {
  const safe = seed
    .normalize("NFKD")
    .replace(/[^A-Za-z0-9_-]+/g, "_")
    .replace(/^_+|_+$/g, "")
    .slice(0, 48);
  return `quintic-loop-${safe || "seed"}`;
}
