// Saving a file from the page. Blobs and file names are the renderer's (the widget saves too).

import { saveBlob } from "../../render/file/download.ts";

export { fileBase, saveBlob } from "../../render/file/download.ts";

export function saveText(name: string, text: string, type: string): void {
  saveBlob(name, new Blob([text], { type }));
}
