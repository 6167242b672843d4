// Entry point: find the page's elements, read the URL, start the app.

import "lil-gui/style.css";
import "../ui/palette.css";
import "../ui/notice.css";
import "./styles.css";
import { App, type AppElements } from "./app.ts";
import { readUrl } from "./files/url.ts";

function element<T extends HTMLElement>(id: string): T {
  const found = document.getElementById(id);
  if (!found) throw new Error(`index.html lacks #${id}`);
  return found as T;
}

const elements: AppElements = {
  stage: element("stage"),
  marks: element("stage-marks"),
  moving: element("stage-moving"),
  readout: element("readout"),
  description: element("stage-description"),
  announce: element("announce"),
  colourLegend: element("colour-legend"),
  notice: element("notice"),
  toast: element("toast"),
  help: element("help"),
  helpButton: element("help-button"),
  plots: element("plots"),
  plotCanvas: element("plot-canvas"),
  analysisCanvas: element("analysis-canvas"),
  againstLength: element("against-length"),
  stats: element("stats-body"),
  unshifted: element("unshifted"),
  coefficients: element("coefficients-body"),
  guiHost: element("gui-host"),
  viaTable: element("via-body"),
  status: element("status"),
  compactBar: element("compact-bar"),
  plotsButton: element("plots-button"),
  controlsButton: element("controls-button"),
};

const dark = window.matchMedia("(prefers-color-scheme: dark)");
const reducedMotion = window.matchMedia("(prefers-reduced-motion: reduce)").matches;
const applyScheme = () => {
  document.documentElement.dataset.theme = dark.matches ? "dark" : "light";
};
applyScheme();

const app = new App(elements, readUrl(location.search), reducedMotion, dark.matches);
dark.addEventListener("change", () => {
  applyScheme();
  app.setTheme(dark.matches);
});

// Hooks for the browser tests and the render benchmark.
(window as unknown as { quinticLoops: unknown }).quinticLoops = app.probe();
