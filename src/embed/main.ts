// embed.html?<the app's query>: one <quintic-loop> filling the frame. The query is read with the
// share link's rules (core's parseQuery); what it corrected goes to the console, never into the
// page. Display keys (autoplay, theme, …) that the app does not know pass to the element.

import "./embed.css";
import "../widget/index.ts";
import { PARAM_SPECS, VIA_KEY, parseQuery, randomSeedWord, toQuery } from "../core/index.ts";
import { writeVia } from "../core/internal.ts";
import { DISPLAY_ATTRIBUTES, attributeName } from "../widget/attributes.ts";

const DISPLAY = new Set<string>(DISPLAY_ATTRIBUTES.filter((name) => name !== "app-url"));

const search = new URLSearchParams(location.search);
const display: [string, string][] = [];
for (const name of DISPLAY) {
  const value = search.get(name);
  if (value !== null) display.push([name, value]);
  search.delete(name);
}

const parsed = parseQuery(search);
for (const problem of parsed.problems) console.warn(`embed.html: ${problem}`);
const seed = parsed.seed ?? randomSeedWord(Math.random);

const loop = document.createElement("quintic-loop");
loop.setAttribute("seed", seed);
for (const spec of PARAM_SPECS) {
  const value = parsed.params[spec.name];
  if (value !== spec.default) loop.setAttribute(attributeName(spec), String(value));
}
// Via points set by hand, as read (clamped where they had to be): the element reads them again.
if (parsed.viaPoints !== null) loop.setAttribute(VIA_KEY, writeVia(parsed.viaPoints));
for (const [name, value] of display) loop.setAttribute(name, value);
// The app beside this page, whatever the sub-path; the element replaces the query with its state.
loop.setAttribute(
  "app-url",
  new URL(`index.html?${toQuery(parsed.params, seed, parsed.viaPoints)}`, location.href).href,
);
document.body.append(loop);
