// The shadow root's styles. A constructed stylesheet, shared by every instance: CSP's style-src
// governs <style> elements (an embedder with style-src 'self' would block one) but not
// stylesheets built through the CSSOM. A <style> element remains only as the fallback for
// browsers without adoptedStyleSheets.

// gradient.ts, not the index: the stylesheet needs one constant, not the colour map's tables.
import { VIRIDIS_GRADIENT } from "../render/colour/gradient.ts";

const CSS = `
:host {
  display: block;
  position: relative;
  aspect-ratio: 4 / 3;
  min-width: 48px;
  min-height: 36px;
  overflow: hidden;
  contain: content;
  font: 12px/1.3 system-ui, -apple-system, "Segoe UI", Roboto, sans-serif;
}
:host([hidden]) { display: none; }
.frame { position: absolute; inset: 0; container-type: size; --fg: #1f2937; --panel: rgba(255, 255, 255, 0.82);
  --border: rgba(17, 24, 39, 0.18); --control-border: #6b7280; --focus: #1d4ed8; --focus-halo: #ffffff; --panel-solid: #ffffff; }
.frame.dark { --fg: #e5e7eb; --panel: rgba(24, 26, 32, 0.82); --border: rgba(243, 244, 246, 0.2);
  --control-border: #9ca3af; --focus: #93c5fd; --focus-halo: #111827; --panel-solid: #181a20; }
canvas { position: absolute; inset: 0; width: 100%; height: 100%; display: block; }
/* The bar at the left, the link at the right; when both do not fit one row the link goes above. */
.dock { position: absolute; left: 6px; right: 6px; bottom: 6px; display: flex; flex-wrap: wrap-reverse;
  align-items: flex-end; gap: 4px; pointer-events: none; }
.dock > * { pointer-events: auto; }
.bar { display: flex; gap: 4px; align-items: center; max-width: calc(100% - 12px);
  box-sizing: border-box; padding: 3px; border-radius: 6px; background: var(--panel); border: 1px solid var(--border); color: var(--fg); }
.bar[hidden], .app-link[hidden] { display: none; }
button { font: inherit; color: inherit; background: transparent; border: 1px solid var(--control-border);
  border-radius: 4px; padding: 2px 7px; min-height: 24px; min-width: 24px; cursor: pointer; white-space: nowrap; }
button:hover { background: var(--border); }
/* A two-tone ring, visible on the panel, on the loop and on the host page alike. */
button:focus-visible, a:focus-visible, input:focus-visible { outline: 2px solid var(--focus); outline-offset: 1px;
  box-shadow: 0 0 0 4px var(--focus-halo); }
input[type="range"] { width: 72px; min-width: 0; margin: 0 2px; accent-color: #2563eb; }
.frame.dark input[type="range"] { accent-color: #93c5fd; }
.app-link { margin-left: auto; box-sizing: border-box; min-height: 24px; padding: 4px 8px;
  border-radius: 4px; background: var(--panel); color: var(--fg); text-decoration: none; border: 1px solid var(--border);
  white-space: nowrap; }
.app-link:hover { text-decoration: underline; }
/* The Record panel (recordLap.ts): in place of the bar and the link (inert meanwhile), growing upwards. */
.record { position: absolute; left: 0; right: 0; bottom: 0; display: flex; flex-direction: column; gap: 4px;
  box-sizing: border-box; padding: 5px 6px; border-radius: 6px; background: var(--panel-solid); border: 1px solid var(--border);
  color: var(--fg); }
.bar[inert], .app-link[inert] { visibility: hidden; }
.record[hidden], .record [hidden] { display: none; }
.record-title { font-weight: 600; }
.record-row { display: flex; flex-wrap: wrap; gap: 4px; align-items: center; }
.record-status { flex: 1 1 auto; font-variant-numeric: tabular-nums; }
.record-progress { display: block; width: 100%; height: 8px; margin: 0; accent-color: var(--focus); }
.visually-hidden, .record-live { position: absolute; width: 1px; height: 1px; margin: -1px; padding: 0; overflow: hidden;
  clip-path: inset(50%); white-space: nowrap; border: 0; }
.legend { position: absolute; left: 6px; top: 4px; display: flex; gap: 3px; align-items: center; max-width: calc(100% - 12px);
  box-sizing: border-box; padding: 1px 4px; border-radius: 4px; background: var(--panel); border: 1px solid var(--border);
  color: var(--fg); font-size: 12px; line-height: 16px; white-space: nowrap; pointer-events: none; }
.legend[hidden] { display: none; }
/* Instead of a loop when there is none to show (no valid track): the sentence, centred. */
.notice { position: absolute; inset: 0; margin: 0; padding: 12px; box-sizing: border-box; display: flex;
  align-items: center; justify-content: center; text-align: center; color: var(--fg); overflow: auto; }
.notice[hidden] { display: none; }
.legend-label { font-weight: 600; }
.legend-min, .legend-max { font-variant-numeric: tabular-nums; }
/* The bar gives way first, so the numbers fit a 200 px wide widget. */
.legend-bar { flex: 0 1 48px; min-width: 12px; height: 8px; border-radius: 2px; background: ${VIRIDIS_GRADIENT}; }
/* Small frames (200 × 150 and below): the link has already wrapped above the bar; then the speed
   slider goes and the bar tightens, and in a tiny frame only the loop is left. Nothing overflows. */
@container (max-width: 279px) {
  input[type="range"] { display: none; }
}
@container (max-width: 259px) {
  .dock { left: 4px; right: 4px; bottom: 4px; }
  .bar { gap: 3px; padding: 2px; }
  button { padding: 2px 5px; }
  .app-link { padding: 4px 6px; }
}
@container (max-width: 139px) or (max-height: 99px) {
  .dock { display: none; }
}
@media (prefers-contrast: more) {
  .frame { --fg: #000000; --panel: #ffffff; --border: #000000; --control-border: #000000; --focus: #0000cc; }
  .frame.dark { --fg: #ffffff; --panel: #000000; --border: #ffffff; --control-border: #ffffff; --focus: #ffff00; --focus-halo: #000000;
    --panel-solid: #000000; }
  .bar, .app-link, .legend, .record { border-width: 2px; }
  button:focus-visible, a:focus-visible, input:focus-visible { outline-width: 3px; }
  .app-link { text-decoration: underline; }
}
`;

let shared: CSSStyleSheet | null | undefined;

function constructed(): CSSStyleSheet | null {
  if (shared !== undefined) return shared;
  try {
    const sheet = new CSSStyleSheet();
    sheet.replaceSync(CSS);
    shared = sheet;
  } catch {
    shared = null;
  }
  return shared;
}

export function applyStyles(root: ShadowRoot): void {
  const sheet = "adoptedStyleSheets" in root ? constructed() : null;
  if (sheet !== null) {
    try {
      root.adoptedStyleSheets = [...root.adoptedStyleSheets, sheet];
      return;
    } catch {
      // A sheet built in another document (element moved into an iframe) cannot be adopted.
    }
  }
  const style = document.createElement("style");
  style.textContent = CSS;
  root.append(style);
}
