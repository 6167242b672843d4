// A recording from the click to the download: the progress dialog, the lap, the file, and a
// message either way. Loaded lazily with the recorder.

import { saveBlob } from "../files/download.ts";
import { RecordDialog } from "./dialog.ts";
import { FORMAT_LABELS, type RecordFormat } from "../../render/record/plan.ts";
import { recordLap } from "../../render/record/recorder.ts";
import type { RecordRequest } from "../../render/record/request.ts";

/** Runs one recording; resolves once it is saved, cancelled or failed (each said in `message`). */
export async function runRecording(
  request: RecordRequest,
  format: RecordFormat,
  signal: AbortSignal,
  cancel: () => void,
  message: (text: string) => void,
): Promise<void> {
  const title = FORMAT_LABELS[format].replace("Record", "Recording");
  const dialog = new RecordDialog(`${title} (one lap)`, cancel);
  try {
    const result = await recordLap(request, format, (done, total) => dialog.progress(done, total), signal);
    if (result === null) {
      message("Recording cancelled");
      return;
    }
    saveBlob(result.name, result.blob);
    const seconds = result.plan.seconds.toFixed(2);
    message(
      `Saved ${result.name}: ${result.description}, ${result.width} × ${result.height}, ${result.plan.count} frames, ${seconds} s`,
    );
  } catch (error) {
    message(`Recording failed: ${(error as Error).message}`);
  } finally {
    dialog.close();
  }
}
