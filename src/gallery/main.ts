// gallery.html?from=<list>&start=<k>&<the share link's parameter keys>: 24 loops of the seed
// list named `from` (seeds.ts), all with the link's parameters, each a link to the app; "More"
// adds the next 24. A link's problems are shown as the app shows them.

import "../ui/palette.css";
import "./gallery.css";
import { DEFAULT_PARAMS, PARAM_SPECS } from "../core/index.ts";
import { themeFor } from "../render/index.ts";
import { Gallery } from "./grid.ts";
import { showNotice } from "../ui/notice.ts";
import { exportSheet } from "./sheet.ts";
import "../ui/notice.css";
import { DEFAULT_FROM, PAGE_SIZE, appHomeHref, galleryHref, nextListName, parseGalleryQuery } from "./seeds.ts";

performance.mark("gallery:start");

function element<T extends HTMLElement>(id: string): T {
  const found = document.getElementById(id);
  if (!found) throw new Error(`gallery.html lacks #${id}`);
  return found as T;
}

const query = parseGalleryQuery(location.search);
const { params, track, from, start } = query;

const dark = window.matchMedia("(prefers-color-scheme: dark)");
const reducedMotion = window.matchMedia("(prefers-reduced-motion: reduce)");
const applyScheme = () => {
  document.documentElement.dataset.theme = dark.matches ? "dark" : "light";
};
applyScheme();

const changed = PARAM_SPECS.filter((spec) => params[spec.name] !== DEFAULT_PARAMS[spec.name]);
const settings =
  changed.length === 0 ? "the default parameters" : changed.map((s) => `${s.key} = ${params[s.name]}`).join(", ");
const list = from === DEFAULT_FROM ? "the gallery's list" : `the list “${from}”`;
const what =
  track === null
    ? "Loops"
    : `Tracks of width ${track.width}${track.gap > 0 ? `, gap ${track.gap}` : ""}${track.kmax !== undefined ? `, κ max ${track.kmax}` : ""}`;
element("summary").textContent =
  `${what} from ${list}${start > 0 ? ` from position ${start}` : ""}, with ${settings}. ` +
  `Each opens in the app; hover or focus one to see it traced.${track === null ? "" : " A seed with no valid track says so."}`;
element<HTMLAnchorElement>("app-link").href = appHomeHref(params, track);
element<HTMLAnchorElement>("another-list").href = galleryHref(params, nextListName(from), 0, track);
if (query.problems.length > 0)
  showNotice(element("notice"), "This link had values that were corrected:", query.problems);

const gallery = new Gallery(
  element<HTMLUListElement>("tiles"),
  params,
  from,
  start,
  { theme: () => themeFor(dark.matches), animate: () => !reducedMotion.matches },
  track,
);
const heavy = element("heavy");
if (params.viaPointCount >= 1000) {
  heavy.textContent = `Loops of ${params.viaPointCount} via points take a while to compute: each tile says “computing…” until it is drawn, and only tiles near the screen are computed.`;
  heavy.hidden = false;
}

const count = element("count");
const more = element<HTMLButtonElement>("more");
const showCount = () => {
  count.textContent = `${gallery.tiles.length} loops shown.`;
};
gallery.addPage();
showCount();
more.addEventListener("click", () => {
  gallery.addPage();
  showCount();
});

const sheetButton = element<HTMLButtonElement>("plot-sheet");
const sheetStatus = element("sheet-status");
sheetButton.addEventListener("click", () => {
  sheetButton.disabled = true;
  const progress = (text: string) => {
    sheetStatus.textContent = text;
  };
  const labels = element<HTMLInputElement>("sheet-labels").checked;
  exportSheet(gallery.tiles, { params, track, from, labels, progress })
    .then(progress, (error: unknown) => progress(error instanceof Error ? error.message : String(error)))
    .finally(() => {
      sheetButton.disabled = false;
    });
});

dark.addEventListener("change", () => {
  applyScheme();
  gallery.repaintAll();
});
reducedMotion.addEventListener("change", () => {
  if (reducedMotion.matches) gallery.stopTraces();
});
let resizeTimer: ReturnType<typeof setTimeout> | null = null;
window.addEventListener("resize", () => {
  if (resizeTimer !== null) clearTimeout(resizeTimer);
  resizeTimer = setTimeout(() => gallery.repaintAll(), 200);
});

// Hooks for the browser tests and the benchmark.
(window as unknown as { quinticGallery: unknown }).quinticGallery = {
  pageSize: PAGE_SIZE,
  tiles: () =>
    gallery.tiles.map((t) => ({ seed: t.seed, state: t.state, painted: t.painted, tracing: t.tracing, by: t.by })),
};
