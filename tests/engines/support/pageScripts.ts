// What runs inside each engine, as plain JavaScript source: the same text in every browser, and
// (the hash) in Node too, so both sides digest the JSON with the very same code.

/**
 * cyrb53 over the string's UTF-16 code units, as 14 hex digits: no secure context needed (WebKit
 * and Firefox lack crypto.subtle on some origins), and a different text differs here.
 */
export const HASH_SOURCE = `function hashText(text) {
  let h1 = 0xdeadbeef, h2 = 0x41c6ce57;
  for (let i = 0; i < text.length; i++) {
    const c = text.charCodeAt(i);
    h1 = Math.imul(h1 ^ c, 2654435761);
    h2 = Math.imul(h2 ^ c, 1597334677);
  }
  h1 = Math.imul(h1 ^ (h1 >>> 16), 2246822507) ^ Math.imul(h2 ^ (h2 >>> 13), 3266489909);
  h2 = Math.imul(h2 ^ (h2 >>> 16), 2246822507) ^ Math.imul(h1 ^ (h1 >>> 13), 3266489909);
  return (2097152 * (h2 >>> 0) + (h1 >>> 0)).toString(16).padStart(14, "0");
}`;

/** Texts up to this length come back whole, to show where a mismatch starts. */
export const FULL_TEXT_LIMIT = 200_000;

export interface Digest {
  length: number;
  hash: string;
  /** The text itself when short enough, else null. */
  text: string | null;
  /** What else the page reports (the widget's share query). */
  query?: string;
  ms: number;
}

const DIGEST = `(json, extra, started) => Object.assign({
  length: json.length,
  hash: hashText(json),
  text: json.length <= ${FULL_TEXT_LIMIT} ? json : null,
  ms: Math.round(performance.now() - started),
}, extra)`;

/** The app page's Export JSON (window.quinticLoops.json()), once the app has its loop. */
export function appScript(): string {
  return `(async () => {
  ${HASH_SOURCE}
  const started = performance.now();
  const limit = Date.now() + 60000;
  while (!(window.quinticLoops && typeof window.quinticLoops.json === "function")) {
    if (Date.now() > limit) throw new Error("window.quinticLoops never appeared");
    await new Promise((done) => setTimeout(done, 25));
  }
  // A loop heavy with random points shows its curve first and takes the points from the
  // worker: the export is the document's loop once that has arrived (as Export JSON waits).
  while (window.quinticLoops.snapshot().pending) {
    if (Date.now() > limit) throw new Error("the app's loop never arrived from its worker");
    await new Promise((done) => setTimeout(done, 25));
  }
  return (${DIGEST})(window.quinticLoops.json(), {}, started);
})()`;
}

/** A fresh <quintic-loop> with the query's keys as attributes: its first contour-change's JSON. */
export function widgetScript(query: string): string {
  return `(async () => {
  ${HASH_SOURCE}
  await customElements.whenDefined("quintic-loop");
  const started = performance.now();
  const element = document.createElement("quintic-loop");
  for (const [key, value] of new URLSearchParams(${JSON.stringify(query)})) element.setAttribute(key, value);
  element.setAttribute("autoplay", "off");
  const detail = await new Promise((done, fail) => {
    const timer = setTimeout(() => fail(new Error("no contour-change within 60 s")), 60000);
    element.addEventListener("contour-change", (event) => { clearTimeout(timer); done(event.detail); }, { once: true });
    document.body.append(element);
  });
  const json = detail.json;
  element.remove();
  return (${DIGEST})(json, { query: detail.query }, started);
})()`;
}

/** The same hash in Node. */
export const hashText = new Function(`${HASH_SOURCE}; return hashText;`)() as (text: string) => string;
