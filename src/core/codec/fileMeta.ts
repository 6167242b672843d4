// What an exported picture, video or table carries to lead back to its loop, as the writers
// (core/export/metadata.ts, the recorder) and the reader (fromFile.ts) share it: the names, XML
// text escaped and read back strictly, and a share link read as a loop. Pure; never throws.

import { LIMITS } from "../params/params.ts";
import { linkQuery, parseQuery } from "./query.ts";
import type { ParsedJSON } from "./fromJSON.ts";

/** What a file carries: the share link and the loop's JSON (toJSON's document). */
export interface FileMetadata {
  /**
   * The share link: an address with its query, or the query alone ("?seed=…") when no address
   * was given; null when the loop cannot be a link (more than 1 000 edited via points).
   */
  link: string | null;
  /** toJSON's document. */
  json: string;
}

/** The PNG text chunks' keyword, the GIF comment's and the CSV comment's first word. */
export const META_KEYWORD = "quintic-loops";
/** The namespace of the SVG metadata's elements (prefix `ql`). */
export const META_NAMESPACE = "urn:quintic-loops:metadata:1";
/** The SVG metadata's elements: `<ql:link>` and `<ql:json>`. */
export const SVG_LINK = "ql:link";
export const SVG_JSON = "ql:json";
/** A CSV's (or a GIF comment's) first line when it carries the link: `# quintic-loops: <link>`. */
export const COMMENT_PREFIX = `# ${META_KEYWORD}: `;

/**
 * Longest link read, in characters: a link with 1 000 via points of full-length numbers is
 * about 150 000 characters.
 */
export const MAX_LINK_LENGTH = 256 * 1024;

const XML_ESCAPES: Record<string, string> = { "&": "&amp;", "<": "&lt;", ">": "&gt;" };

/**
 * Text as the content of an XML element: `&`, `<`, `>` escaped. U+FFFE and U+FFFF (not XML
 * characters) can only stand inside a JSON string or a link's percent-encoding: they are written as
 * JSON's \uFFFE, \uFFFF escapes, which read back to the same string.
 */
export function escapeXmlText(text: string): string {
  return text
    .replace(/[&<>]/g, (c) => XML_ESCAPES[c])
    .replace(/[\uFFFE\uFFFF]/g, (c) => `\\u${c.charCodeAt(0).toString(16)}`);
}

const NAMED: Record<string, string> = { amp: "&", lt: "<", gt: ">", quot: '"', apos: "'" };

/**
 * XML element content back to text: the five predefined entities and character references, and
 * nothing else. Any other entity (one a DOCTYPE would define) is refused, never expanded.
 * @returns the text, or an Error saying why not
 */
export function readXmlText(content: string): string | Error {
  let bad: string | null = null;
  const text = content.replace(/&([^;&]{0,12});?/g, (whole, name: string) => {
    if (!whole.endsWith(";")) bad ??= whole.slice(0, 14);
    else if (Object.hasOwn(NAMED, name)) return NAMED[name];
    else {
      const code = /^#x[0-9a-fA-F]{1,6}$/.test(name)
        ? parseInt(name.slice(2), 16)
        : /^#[0-9]{1,7}$/.test(name)
          ? parseInt(name.slice(1), 10)
          : -1;
      if (code >= 0 && code <= 0x10ffff && !(code >= 0xd800 && code <= 0xdfff)) return String.fromCodePoint(code);
      bad ??= whole;
    }
    return "";
  });
  if (bad !== null) return new Error(`it uses the entity ${JSON.stringify(bad)}, which no export writes`);
  return text;
}

/** A share link read as a loop, as the app reads its address: corrected, or refused without a seed. */
export function readLink(link: string, where: string): ParsedJSON {
  const refused = (why: string): ParsedJSON => ({ params: null, seed: null, viaPoints: null, problems: [why] });
  if (link.length > MAX_LINK_LENGTH) {
    return refused(`${where} is ${link.length} characters long, more than the ${MAX_LINK_LENGTH} a link can be`);
  }
  const query = linkQuery(link);
  const parsed = parseQuery(query);
  if (parsed.seed === null) return refused(`${where} has no seed, so it names no loop`);
  if (parsed.viaPoints !== null && parsed.viaPoints.length > LIMITS.maxLinkViaPoints) {
    return refused(`${where} holds more than ${LIMITS.maxLinkViaPoints} via points`);
  }
  const { params, seed, viaPoints, problems, track, retime } = parsed;
  return { params, seed, viaPoints, problems, track, retime };
}

/** A plotter page's stated plot time (its `<ql:plot>`): mm down and up, seconds; null without one. */
export function readPlotTime(svg: string): { penDown: number; penUp: number; seconds: number } | null {
  const tag = /<ql:plot pen-down-mm="([\d.]+)" pen-up-mm="([\d.]+)" seconds="([\d.]+)"/.exec(svg.slice(0, 4096));
  return tag === null ? null : { penDown: Number(tag[1]), penUp: Number(tag[2]), seconds: Number(tag[3]) };
}
