// The panel's Record folder: size, frame rate and the three buttons. MP4 shows only once this
// browser is known to encode H.264 (asked when the folder first opens); the folder's
// data-record-formats then lists what it offers.

import type GUI from "lil-gui";
import type { RecordActions } from "./actions.ts";
import { canRecordMP4 } from "../../render/record/codecs.ts";
import { FORMAT_LABELS, RECORD_FPS, RECORD_SIZES } from "../../render/record/plan.ts";

export function addRecordFolder(folder: GUI, actions: RecordActions): void {
  folder.add(actions.choice, "size", RECORD_SIZES).name("size");
  folder.add(actions.choice, "fps", RECORD_FPS).name("frame rate");
  const buttons = {
    webm: () => actions.record("webm"),
    mp4: () => actions.record("mp4"),
    gif: () => actions.record("gif"),
  };
  folder.add(buttons, "webm").name(FORMAT_LABELS.webm);
  const mp4 = folder.add(buttons, "mp4").name(FORMAT_LABELS.mp4).hide();
  folder.add(buttons, "gif").name(FORMAT_LABELS.gif);
  const hint = document.createElement("p");
  hint.className = "gui-hint";
  hint.textContent =
    "One lap from t = 0 at the animation's speed and pacing, as displayed, drawn frame by frame (not captured live), so it loops seamlessly. GIF: at most 640 px, 30 fps and 600 frames.";
  folder.$children.append(hint);
  const listed = (withMP4: boolean) => {
    if (withMP4) mp4.show();
    folder.domElement.dataset.recordFormats = withMP4 ? "webm mp4 gif" : "webm gif";
  };
  // Asked when the folder first opens, not at start-up: a page that never records never pokes
  // the encoder, and WebKitGTK's web process crashes on isConfigSupported for H.264 where
  // GStreamer has no such encoder (Debian's webkit2gtk, under the engine tests).
  let asked = false;
  folder.onOpenClose((changed) => {
    if (asked || changed !== folder || folder._closed) return; // _closed: lil-gui's documented state
    asked = true;
    canRecordMP4().then(listed, () => listed(false));
  });
}
