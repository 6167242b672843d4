// The query string mirrors the document (docs/format.md keys, defaults omitted, seed always, `via`
// when the via points were set by hand). Writes are debounced: a drag would otherwise flood the
// history API. An edit with more via points than a link holds cannot be a link: the address
// bar then names no loop at all (its query cleared, never the loop before, which a reload would
// bring back in place of this one), and the app says so (linkState.ts).

import {
  parseQuery,
  randomSeedWord,
  toQuery,
  type ContourParams,
  type RetimeLimits,
  type ViaPoint,
} from "../../core/index.ts";
import type { TrackKeys } from "../../core/internal.ts";

/** docs/format.md: "A URL holds 1–1 000 tuples". */
export const MAX_LINK_VIA_POINTS = 1000;

export interface UrlState {
  params: ContourParams;
  seed: string;
  viaPoints: ViaPoint[] | null;
  /** The link's Drive limits (docs/format.md's Retiming keys); null: none. */
  retime: RetimeLimits | null;
  /** The link's track keys (the format's `track`, `gap`, `kmax`); null: not a track. */
  track: TrackKeys | null;
  problems: string[];
  /** True when the URL had no usable seed and one was drawn. */
  freshSeed: boolean;
}

interface Linkable {
  readonly params: ContourParams;
  readonly seed: string;
  readonly viaPoints: readonly Readonly<ViaPoint>[] | null;
  readonly retime?: Readonly<RetimeLimits> | null;
  readonly track?: Readonly<TrackKeys> | null;
}

export function readUrl(search: string): UrlState {
  const parsed = parseQuery(search);
  const seed = parsed.seed ?? randomSeedWord(Math.random);
  return {
    params: parsed.params,
    seed,
    viaPoints: parsed.viaPoints,
    retime: parsed.retime,
    track: parsed.track,
    problems: parsed.problems,
    freshSeed: parsed.seed === null,
  };
}

/** Whether the document fits in a link. */
export function isLinkable(doc: Linkable): boolean {
  return doc.viaPoints === null || doc.viaPoints.length <= MAX_LINK_VIA_POINTS;
}

/** The share query of a linkable document. */
export function queryOf(doc: Linkable): string {
  return toQuery(doc.params, doc.seed, doc.viaPoints ?? undefined, {
    retime: doc.retime ?? null,
    track: doc.track ?? null,
  });
}

export class UrlWriter {
  private timer: ReturnType<typeof setTimeout> | null = null;
  private pending: string | null = null;

  constructor(private readonly delayMs = 250) {}

  /** Returns false when the document cannot be a link (the query is cleared at once). */
  schedule(doc: Linkable): boolean {
    if (this.timer !== null) clearTimeout(this.timer);
    this.timer = null;
    if (!isLinkable(doc)) {
      this.pending = null;
      if (location.search !== "") history.replaceState(history.state, "", `${location.pathname}${location.hash}`);
      return false;
    }
    this.pending = queryOf(doc);
    this.timer = setTimeout(() => this.flush(), this.delayMs);
    return true;
  }

  /** Forget a pending write. */
  cancel(): void {
    if (this.timer !== null) clearTimeout(this.timer);
    this.timer = null;
    this.pending = null;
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

export function shareUrl(doc: Linkable): string {
  // Not location.origin: it is "null" for a file: page, whose link must still open.
  const url = new URL(location.href);
  url.search = queryOf(doc);
  url.hash = "";
  return url.href;
}
