// The two ways to put the current loop on another page, as text to paste: the <quintic-loop>
// module with attributes, and an iframe of embed.html. Pure (no DOM), so the app's Embed button and the
// tests share it. Everything inserted into markup is escaped: a seed may hold any characters.

import { PARAM_SPECS } from "../params/params.ts";
import { show } from "../params/show.ts";
import { parseQuery, toQuery } from "./query.ts";
import { VIA_KEY, writeVia } from "./viaQuery.ts";
import { writeRetimeQuery } from "./retimeQuery.ts";
import { writeTrackQuery } from "./trackQuery.ts";

/** Markup to paste into another page: the element with its module, or an iframe. */
export interface EmbedSnippets {
  script: string;
  iframe: string;
}

const ENTITIES: Record<string, string> = { "&": "&amp;", "<": "&lt;", ">": "&gt;", '"': "&quot;", "'": "&#39;" };

export function escapeAttribute(value: string): string {
  return value.replace(/[&<>"']/g, (c) => ENTITIES[c]);
}

/**
 * The two ways to show a loop on another page. The query is read with the share link's rules,
 * so the snippets describe the loop the app shows, with only non-default attributes.
 * @param query - the app's share query (with or without "?")
 * @param baseUrl - the app's address (any page of the deployment, e.g. location.href)
 * @returns the script-and-element snippet and the iframe snippet, every value escaped
 */
export function embedSnippets(query: string, baseUrl: string): EmbedSnippets {
  if (typeof query !== "string") throw new TypeError(`query must be a share query string, got ${show(query)}`);
  if (typeof baseUrl !== "string" || !URL.canParse(baseUrl)) {
    throw new TypeError(`baseUrl must be an absolute address such as location.href, got ${show(baseUrl)}`);
  }
  const parsed = parseQuery(query);
  const attributes: string[] = [];
  if (parsed.seed !== null) attributes.push(`seed="${escapeAttribute(parsed.seed)}"`);
  for (const spec of PARAM_SPECS) {
    const value = parsed.params[spec.name];
    if (value !== spec.default) attributes.push(`${spec.key}="${escapeAttribute(String(value))}"`);
  }
  // An edited loop's via points go along, or the page would show the seed's draw instead.
  if (parsed.viaPoints !== null) attributes.push(`${VIA_KEY}="${escapeAttribute(writeVia(parsed.viaPoints))}"`);
  // A track's keys and the driving limits are the widget's attributes of the same names.
  for (const part of [writeTrackQuery(parsed.track), writeRetimeQuery(parsed.retime)].join("&").split("&")) {
    const at = part.indexOf("=");
    if (at > 0) attributes.push(`${part.slice(0, at)}="${escapeAttribute(decodeURIComponent(part.slice(at + 1)))}"`);
  }
  const extras = { track: parsed.track, retime: parsed.retime };
  const canonical = parsed.seed === null ? "" : toQuery(parsed.params, parsed.seed, parsed.viaPoints, extras);
  const module = new URL("widget/quintic-loop.js", baseUrl).href;
  const frame = new URL("embed.html", baseUrl);
  frame.search = canonical;
  const script = [
    `<script type="module" src="${escapeAttribute(module)}"></script>`,
    `<quintic-loop ${attributes.join(" ")}></quintic-loop>`.replace(" >", ">"),
  ].join("\n");
  const iframe = `<iframe src="${escapeAttribute(frame.href)}" title="Quintic loop" width="480" height="360" loading="lazy"></iframe>`;
  return { script, iframe };
}
