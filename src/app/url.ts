// The query string mirrors the generator state (SPEC.md keys, defaults omitted, seed always).
// Writes are debounced: dragging a number would otherwise flood the history API.

import { parseQuery, randomSeedWord, toQuery, type ContourParams } from "../core/index.ts";

export interface UrlState {
  params: ContourParams;
  seed: string;
  problems: string[];
  /** True when the URL had no usable seed and one was drawn. */
  freshSeed: boolean;
}

export function readUrl(search: string): UrlState {
  const parsed = parseQuery(search);
  const seed = parsed.seed ?? randomSeedWord(Math.random);
  return { params: parsed.params, seed, problems: parsed.problems, freshSeed: parsed.seed === null };
}

export class UrlWriter {
  private timer: ReturnType<typeof setTimeout> | null = null;
  private pending: string | null = null;

  constructor(private readonly delayMs = 250) {}

  schedule(doc: { readonly params: ContourParams; readonly seed: string }): void {
    this.pending = toQuery(doc.params, doc.seed);
    if (this.timer !== null) clearTimeout(this.timer);
    this.timer = setTimeout(() => this.flush(), this.delayMs);
  }

  /** Write now (first visit, before copying a link). */
  flush(): void {
    if (this.timer !== null) clearTimeout(this.timer);
    this.timer = null;
    if (this.pending === null) return;
    const url = `${location.pathname}?${this.pending}${location.hash}`;
    if (`${location.pathname}${location.search}${location.hash}` !== url) history.replaceState(history.state, "", url);
    this.pending = null;
  }
}

export function shareUrl(params: ContourParams, seed: string): string {
  // Not location.origin: it is "null" for a file: page, whose link must still open.
  const url = new URL(location.href);
  url.search = toQuery(params, seed);
  url.hash = "";
  return url.href;
}
