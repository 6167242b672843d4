// Opening a file the app wrote (a JSON export, an SVG, a PNG, a video, a GIF, a CSV with its
// link), from a file picker or dropped on the page. The bytes go to core's fromFile, which never
// throws, never runs or expands what the file holds, and says what it refused or corrected; the
// app applies the whole state or nothing.

import { fromFile, type ParsedJSON } from "../../core/index.ts";
import { makeDocument, type LoopDocument } from "../store/index.ts";

/** Files past this are refused unread; fromFile bounds the rest itself (an export is about 20 MB at most). */
const MAX_FILE_BYTES = 100 * 1024 * 1024;

/** A file's bytes read as an export (fromFile: its JSON, metadata, comment or link), never an exception. */
export async function readExport(file: File): Promise<ParsedJSON> {
  const refused = (why: string): ParsedJSON => ({ params: null, seed: null, viaPoints: null, problems: [why] });
  // Before reading it: a 2 GB file must not be read whole to learn that it is no export.
  if (file.size > MAX_FILE_BYTES) {
    return refused(`${file.name} is ${(file.size / 1e6).toFixed(0)} MB; an export is at most about 20 MB`);
  }
  try {
    return fromFile(new Uint8Array(await file.arrayBuffer()));
  } catch (error) {
    return refused(`${file.name} could not be read: ${(error as Error).message}`);
  }
}

/**
 * An exported file as a document, whole, or null with a notice of why (nothing half-applied).
 * `corrected`: the file had values that were corrected, and the notice says which.
 */
export async function openExport(
  file: File,
  notice: (heading: string, problems: readonly string[]) => void,
): Promise<{ document: LoopDocument; corrected: boolean } | null> {
  const parsed = await readExport(file);
  if (parsed.params === null || parsed.seed === null) {
    notice(`${file.name} was not opened:`, parsed.problems);
    return null;
  }
  const document = makeDocument(
    parsed.params,
    parsed.seed,
    parsed.viaPoints,
    parsed.retime ?? null,
    parsed.track ?? null,
  );
  if (parsed.problems.length > 0) notice(`${file.name} had values that were corrected:`, parsed.problems);
  return { document, corrected: parsed.problems.length > 0 };
}

/** Asks for a file the app writes; resolves with it, or null when the user cancels. */
export function pickFile(): Promise<File | null> {
  return new Promise((resolve) => {
    const input = document.createElement("input");
    input.type = "file";
    input.accept =
      ".json,.svg,.png,.webm,.mp4,.gif,.csv,application/json,image/svg+xml,image/png,video/webm,video/mp4,image/gif,text/csv";
    input.addEventListener("change", () => resolve(input.files?.[0] ?? null), { once: true });
    input.addEventListener("cancel", () => resolve(null), { once: true });
    input.click();
  });
}

/** Calls `open` with a file dropped anywhere on `target`; returns the function that stops it. */
export function bindDrop(target: HTMLElement, open: (file: File) => void): () => void {
  const over = (event: DragEvent) => {
    if (!event.dataTransfer?.types.includes("Files")) return;
    event.preventDefault(); // without it the browser opens the file in place of the app
    event.dataTransfer.dropEffect = "copy";
  };
  const drop = (event: DragEvent) => {
    const file = event.dataTransfer?.files[0];
    if (file === undefined) return;
    event.preventDefault();
    open(file);
  };
  target.addEventListener("dragover", over);
  target.addEventListener("drop", drop);
  return () => {
    target.removeEventListener("dragover", over);
    target.removeEventListener("drop", drop);
  };
}
