// Where the "Open in app" link points: the embedder's app-url; else, in the site's own build, the
// app that sits beside the module in dist/; else nowhere (no link). The loop's share query is
// the link's query either way.

import type { WidgetDisplay } from "./attributes.ts";

/**
 * Set to true by the site's builds (vite.config.ts, vite.widget.config.ts), where an app is
 * deployed beside the module. The npm package's builds leave it unset: a module installed from
 * npm or loaded from a CDN has no app next to it (beside it sit the host's own files, or
 * node_modules/.vite/ under a dev server), so there the link shows only with app-url.
 */
declare const __QUINTIC_APP_BESIDE_MODULE__: boolean | undefined;

/** Whether this build has the app beside the module (see above). */
export const APP_BESIDE_MODULE = typeof __QUINTIC_APP_BESIDE_MODULE__ === "boolean" && __QUINTIC_APP_BESIDE_MODULE__;

// In dist/ the module sits one directory below the app (widget/quintic-loop.js, or assets/ when
// embed.html bundles it), so the app is "../index.html" from import.meta.url on any host and
// sub-path. Kept in a variable: Vite would try to bundle a literal `new URL("…", import.meta.url)`.
const APP_FROM_MODULE = "../index.html";

/** `ref` resolved against `base` when that gives an http(s) or file address, else null. */
function webAddress(ref: string, base: string): URL | null {
  try {
    const url = new URL(ref, base);
    return url.protocol === "http:" || url.protocol === "https:" || url.protocol === "file:" ? url : null;
  } catch {
    return null;
  }
}

/**
 * The link's address for the loop with share query `query`, or null when there is no link.
 * `warn` hears once per call about an app-url that is no web address.
 */
export function appHref(
  display: Pick<WidgetDisplay, "appLink" | "appUrl">,
  query: string,
  warn: (message: string) => void,
): string | null {
  if (!display.appLink) return null;
  const given = display.appUrl;
  const chosen = given === null ? null : webAddress(given, document.baseURI);
  // A module loaded from blob:, data: or a re-bundle has no app next to it: then no link.
  const beside = APP_BESIDE_MODULE ? webAddress(APP_FROM_MODULE, import.meta.url) : null;
  const url = chosen ?? beside;
  if (given !== null && chosen === null) {
    const instead = url === null ? "hiding the Open in app link" : "using the app next to the widget";
    warn(`attribute app-url=${JSON.stringify(given)} is not a web address; ${instead}`);
  }
  if (url === null) return null;
  url.search = query;
  return url.href;
}
