// The shadow root's styles. A constructed stylesheet, shared by every instance: CSP's style-src
// governs <style> elements (an embedder with style-src 'self' would block one) but not
// stylesheets built through the CSSOM. A <style> element remains only as the fallback for
// browsers without adoptedStyleSheets.

import { VIRIDIS_GRADIENT } from "../render/index.ts";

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
.frame { position: absolute; inset: 0; --fg: #1f2937; --panel: rgba(255, 255, 255, 0.82); --border: rgba(17, 24, 39, 0.18); }
.frame.dark { --fg: #e5e7eb; --panel: rgba(24, 26, 32, 0.82); --border: rgba(243, 244, 246, 0.2); }
canvas { position: absolute; inset: 0; width: 100%; height: 100%; display: block; }
.bar { position: absolute; left: 6px; bottom: 6px; display: flex; gap: 4px; align-items: center;
  padding: 3px; border-radius: 6px; background: var(--panel); border: 1px solid var(--border); color: var(--fg); }
.bar[hidden], .app-link[hidden] { display: none; }
button { font: inherit; color: inherit; background: transparent; border: 1px solid var(--border);
  border-radius: 4px; padding: 2px 7px; cursor: pointer; }
button:hover { background: var(--border); }
button:focus-visible, a:focus-visible, input:focus-visible { outline: 2px solid #2563eb; outline-offset: 1px; }
input[type="range"] { width: 72px; margin: 0 2px; accent-color: #2563eb; }
.app-link { position: absolute; right: 6px; bottom: 6px; padding: 5px 8px; border-radius: 4px;
  background: var(--panel); color: var(--fg); text-decoration: none; border: 1px solid var(--border); }
.app-link:hover { text-decoration: underline; }
.legend { position: absolute; left: 6px; top: 4px; display: flex; gap: 3px; align-items: center; max-width: calc(100% - 12px);
  box-sizing: border-box; padding: 1px 4px; border-radius: 4px; background: var(--panel); border: 1px solid var(--border);
  color: var(--fg); font-size: 10px; line-height: 14px; white-space: nowrap; pointer-events: none; }
.legend[hidden] { display: none; }
.legend-label { font-weight: 600; }
.legend-min, .legend-max { font-variant-numeric: tabular-nums; }
/* The bar gives way first, so the numbers fit a 200 px wide widget. */
.legend-bar { flex: 0 1 48px; min-width: 12px; height: 8px; border-radius: 2px; background: ${VIRIDIS_GRADIENT}; }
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
