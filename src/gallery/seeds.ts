// The gallery's seed list and its query, pure (no DOM): the same `from` gives the same seeds in
// every browser, so a gallery page is a link like any other.
//
// The list named `from` is the seed words randomSeedWord draws from the core's generator (format
// v1's ARC4, seedrandom's) seeded with `${from}/${j}` for j = 0, 1, 2, …, each word kept only the
// first time it comes (1 in 144 000 words: without this, 240 tiles would show the same loop twice
// about one time in five).

import { SEED_KEY, VIA_KEY, parseQuery, randomSeedWord, toQuery, type ContourParams } from "../core/index.ts";
import { arc4, paramsQuery, truncateSeed, writeTrackQuery, type TrackKeys } from "../core/internal.ts";

/** The list a gallery shows when its link names none. */
export const DEFAULT_FROM = "quintic";
/** Tiles per page: what the first view and each "More" add. */
export const PAGE_SIZE = 24;
/** The gallery's own keys, next to the share link's. */
export const FROM_KEY = "from";
export const START_KEY = "start";
/** The highest `start` a link may ask for: the list is walked from its beginning to get there (~0.1 s). */
export const MAX_START = 10_000;

/** The list named `from`, drawn as far as asked and remembered (each "More" goes on from there). */
export class SeedList {
  private readonly seen = new Set<string>();
  private readonly words: string[] = [];
  private next = 0;

  constructor(readonly from: string) {}

  /**
   * Seeds `start` … `start + count − 1` of the list.
   * @param start - the first position, a whole number from 0
   * @param count - how many, a whole number from 0
   */
  slice(start: number, count: number): string[] {
    if (!Number.isInteger(start) || start < 0) throw new RangeError(`start must be a whole number ≥ 0, got ${start}`);
    if (!Number.isInteger(count) || count < 0) throw new RangeError(`count must be a whole number ≥ 0, got ${count}`);
    while (this.words.length < start + count) {
      const word = randomSeedWord(arc4(`${this.from}/${this.next++}`));
      if (this.seen.has(word)) continue;
      this.seen.add(word);
      this.words.push(word);
    }
    return this.words.slice(start, start + count);
  }
}

/** Seeds `start` … `start + count − 1` of the list named `from` (see SeedList). */
export function gallerySeeds(from: string, start: number, count: number): string[] {
  return new SeedList(from).slice(start, count);
}

/** What a gallery link asks for, corrected where it had to be. */
export interface GalleryQuery {
  params: ContourParams;
  /** The link's track keys (`track`, `gap`, `kmax`): every tile is a track; null for loops. */
  track: TrackKeys | null;
  from: string;
  start: number;
  /** One sentence per key corrected or ignored, as the app's notice lists them. */
  problems: string[];
}

/** Reads `gallery.html?from=…&start=…&<the share link's parameter keys>`. Never throws. */
export function parseGalleryQuery(query: string): GalleryQuery {
  const search = new URLSearchParams(query.startsWith("?") ? query.slice(1) : query);
  const problems: string[] = [];
  let from = DEFAULT_FROM;
  let start = 0;
  const fromText = search.get(FROM_KEY);
  if (fromText !== null) {
    if (fromText === "") problems.push(`${FROM_KEY} is empty; using "${DEFAULT_FROM}"`);
    else {
      const cut = truncateSeed(fromText);
      from = cut.seed;
      if (cut.problem !== undefined) problems.push(cut.problem.replace(/^seed/, FROM_KEY));
    }
  }
  const startText = search.get(START_KEY);
  if (startText !== null) {
    const value = Number(startText.trim());
    const allowed = `allowed: a whole number from 0 to ${MAX_START}`;
    if (startText.trim() === "" || !/^[0-9]+$/.test(startText.trim()) || value > MAX_START)
      problems.push(`${START_KEY}=${JSON.stringify(startText.slice(0, 40))} is not usable; using 0 (${allowed})`);
    else start = value;
  }
  if (search.has(SEED_KEY)) problems.push(`${SEED_KEY} ignored: a gallery shows the seeds of its list (${FROM_KEY})`);
  if (search.has(VIA_KEY)) problems.push(`${VIA_KEY} ignored: each loop of a gallery has its own seed's via points`);
  for (const key of [FROM_KEY, START_KEY, SEED_KEY, VIA_KEY]) search.delete(key);
  const parsed = parseQuery(search);
  return { params: parsed.params, track: parsed.track, from, start, problems: [...parsed.problems, ...problems] };
}

/** The app on one loop, relative to the gallery (so it works from any sub-path). */
export function appHref(params: ContourParams, seed: string, track: TrackKeys | null = null): string {
  return `./?${toQuery(params, seed, null, { track })}`;
}

/** The parameters' keys and the track's, as a query without "?" ("" for the defaults and no track). */
function settingsQuery(params: ContourParams, track: TrackKeys | null): string {
  return [paramsQuery(params), writeTrackQuery(track)].filter((part) => part !== "").join("&");
}

/** The app with the gallery's parameters (and track) and a fresh seed. */
export function appHomeHref(params: ContourParams, track: TrackKeys | null = null): string {
  const query = settingsQuery(params, track);
  return query === "" ? "./" : `./?${query}`;
}

/** A gallery link for the same parameters (and track) and another list (or start). */
export function galleryHref(params: ContourParams, from: string, start = 0, track: TrackKeys | null = null): string {
  const search = new URLSearchParams(settingsQuery(params, track));
  if (from !== DEFAULT_FROM) search.set(FROM_KEY, from);
  if (start > 0) search.set(START_KEY, String(start));
  const query = search.toString();
  return query === "" ? "./gallery.html" : `./gallery.html?${query}`;
}

/** The name of the list after `from`: reproducible, so "Another list" is a link too. */
export function nextListName(from: string): string {
  return randomSeedWord(arc4(`${from}/next`));
}
