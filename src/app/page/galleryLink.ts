// The header's "Gallery" link: the gallery of many seeds with the loop's parameters (no seed,
// no via points: each tile has its own).

import type { ContourParams } from "../../core/index.ts";
import { paramsQuery } from "../../core/internal.ts";

export function galleryHref(params: ContourParams): string {
  const query = paramsQuery(params);
  return query === "" ? "./gallery.html" : `./gallery.html?${query}`;
}

/** Points #gallery-link (if the page has one) at the gallery for `params`. */
export function updateGalleryLink(params: ContourParams): void {
  const link = document.getElementById("gallery-link");
  if (link instanceof HTMLAnchorElement) link.href = galleryHref(params);
}
