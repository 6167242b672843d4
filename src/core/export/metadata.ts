// What each exported file carries to lead back to its loop (fromFile reads it): the share link
// and the loop's JSON. An SVG holds both in <metadata>; a PNG holds them in iTXt chunks (the JSON
// only up to PNG_JSON_LIMIT); a table holds the link in a first `#` line, when asked.

import type { Generated } from "../build/generate.ts";
import { show } from "../params/show.ts";
import { trackPartOf } from "./trackPart.ts";
import {
  COMMENT_PREFIX,
  META_KEYWORD,
  META_NAMESPACE,
  SVG_JSON,
  SVG_LINK,
  escapeXmlText,
  type FileMetadata,
} from "../codec/fileMeta.ts";
import { withPNGText } from "../codec/pngText.ts";
import { isLinkable, loopQuery, toJSON, type FileOptions } from "./json.ts";
import { AXIDRAW_DEFAULTS, type PlotTime } from "./plotTime.ts";
import { roundedNumber } from "./exactNumber.ts";

export type { FileMetadata };

/**
 * Largest JSON a PNG carries, in bytes: a loop of about 400 edited via points. Past it a PNG
 * carries the link alone (which holds edits up to 1 000 via points).
 */
export const PNG_JSON_LIMIT = 256 * 1024;

/**
 * The share link and the JSON of a loop, for the file writers.
 * @param result - the result of generate
 * @param baseUrl - the app's address (e.g. location.href); without it the link is the query
 *   alone, "?seed=…", which any of the app's addresses completes
 * @param options - optional: `retime`, the loop's retimed lap (its limits go in the link and the JSON)
 * @returns the link (null when the loop cannot be one: more than 1 000 edited via points) and
 *   toJSON's document
 * @example
 * const metadata = fileMetadata(generate({}, "misty-heron-42"), "https://example.org/loops/");
 * metadata.link; // "https://example.org/loops/?seed=misty-heron-42"
 * const svg = toSVG(result.contour, { metadata }); // fromFile(svg) gives the loop back
 */
export function fileMetadata(result: Generated, baseUrl?: string, options: FileOptions = {}): FileMetadata {
  const json = toJSON(result, options);
  if (!isLinkable(result)) return { link: null, json };
  const query = loopQuery(result, trackPartOf(result), options?.retime?.limits ?? null);
  if (baseUrl === undefined) return { link: `?${query}`, json };
  if (typeof baseUrl !== "string" || !URL.canParse(baseUrl)) {
    throw new TypeError(`baseUrl must be an absolute address such as location.href, got ${show(baseUrl)}`);
  }
  const url = new URL(baseUrl);
  url.search = query;
  url.hash = "";
  return { link: url.href, json };
}

function checkMetadata(metadata: FileMetadata): void {
  if (
    metadata === null ||
    typeof metadata !== "object" ||
    typeof metadata.json !== "string" ||
    (metadata.link !== null && typeof metadata.link !== "string")
  ) {
    throw new TypeError(`metadata must be fileMetadata's { link, json }, got ${show(metadata)}`);
  }
}

/**
 * The SVG's <metadata> element: the link and the JSON as XML text, in the ql namespace; for a
 * plotter page, its plot time too (`<ql:plot>`: pen-down and pen-up mm, seconds at the AxiDraw's
 * defaults).
 */
export function svgMetadata(metadata: FileMetadata, plot?: PlotTime): string {
  checkMetadata(metadata);
  const link = metadata.link === null ? "" : `<${SVG_LINK}>${escapeXmlText(metadata.link)}</${SVG_LINK}>\n`;
  const d = AXIDRAW_DEFAULTS;
  const time =
    plot === undefined
      ? ""
      : `<ql:plot pen-down-mm="${roundedNumber(plot.penDown, 3)}" pen-up-mm="${roundedNumber(plot.penUp, 3)}" seconds="${roundedNumber(plot.seconds, 1)}" speeds="AxiDraw defaults: pen down ${d.penDownSpeed} mm/s, pen up ${d.penUpSpeed} mm/s, ${d.acceleration} mm/s²"/>\n`;
  return `<metadata xmlns:ql="${META_NAMESPACE}">\n${link}${time}<${SVG_JSON}>${escapeXmlText(metadata.json)}</${SVG_JSON}>\n</metadata>`;
}

/**
 * The PNG with the loop in iTXt chunks (keyword "quintic-loops") after IHDR: the link, and the
 * JSON when it is at most PNG_JSON_LIMIT bytes (or when there is no link); the image's bytes as
 * they were.
 * @param png - a PNG's bytes (a canvas's, say)
 * @param metadata - fileMetadata's link and JSON
 * @returns the PNG's bytes with the chunks added
 * @throws TypeError when the bytes are not a PNG
 */
export function withPNGMetadata(png: Uint8Array, metadata: FileMetadata): Uint8Array<ArrayBuffer> {
  checkMetadata(metadata);
  const entries = [];
  if (metadata.link !== null) entries.push({ keyword: META_KEYWORD, label: "share link", text: metadata.link });
  if (metadata.link === null || new TextEncoder().encode(metadata.json).length <= PNG_JSON_LIMIT) {
    entries.push({ keyword: META_KEYWORD, label: "loop JSON", text: metadata.json });
  }
  return withPNGText(png, entries);
}

/**
 * A table's first line when it carries the link: `# quintic-loops: <link>` (for readers that
 * skip comments, such as TUM's, pandas' `comment="#"`).
 * @param metadata - fileMetadata's link and JSON
 * @returns the line, ending in a newline, or null when the loop has no link
 */
export function linkComment(metadata: FileMetadata): string | null {
  checkMetadata(metadata);
  return metadata.link === null ? null : `${COMMENT_PREFIX}${metadata.link}\n`;
}

/**
 * What a video or GIF carries in its comment: the link, or the JSON when the loop has none
 * (ASCII: JSON's \u escapes for any other character, as a GIF comment asks).
 */
export function mediaComment(metadata: FileMetadata): string {
  checkMetadata(metadata);
  if (metadata.link !== null) return metadata.link;
  return metadata.json.replace(/[^\x20-\x7e\n]/g, (c) => `\\u${c.charCodeAt(0).toString(16).padStart(4, "0")}`);
}
