// The gallery's seed list and query (src/gallery/seeds.ts): reproducible, distinct, paged
// consistently; a bad link corrected with a sentence naming the value and the range.

import fc from "fast-check";
import { describe, expect, it } from "vitest";
import { DEFAULT_PARAMS, parseQuery, seedProblem } from "../../src/core/index.ts";
import { paramsQuery } from "../../src/core/internal.ts";
import {
  DEFAULT_FROM,
  MAX_START,
  PAGE_SIZE,
  SeedList,
  appHomeHref,
  appHref,
  galleryHref,
  gallerySeeds,
  nextListName,
  parseGalleryQuery,
} from "../../src/gallery/seeds.ts";

describe("gallerySeeds", () => {
  it("is the same list every time, of distinct valid seeds, and pages agree with the whole", () => {
    const whole = gallerySeeds(DEFAULT_FROM, 0, 10 * PAGE_SIZE);
    expect(whole).toHaveLength(240);
    expect(new Set(whole).size).toBe(240);
    for (const seed of whole) expect(seedProblem(seed)).toBeNull();
    expect(gallerySeeds(DEFAULT_FROM, 0, 10 * PAGE_SIZE)).toEqual(whole);
    for (let page = 0; page < 10; page++)
      expect(gallerySeeds(DEFAULT_FROM, page * PAGE_SIZE, PAGE_SIZE)).toEqual(whole.slice(page * 24, page * 24 + 24));
    expect(gallerySeeds(DEFAULT_FROM, 5, 0)).toEqual([]);
  });

  it("SeedList goes on from where it was: page after page is the list from its start", () => {
    const list = new SeedList("coral-reef");
    const pages = [list.slice(48, 24), list.slice(0, 24), list.slice(24, 24), list.slice(72, 24)];
    expect([...pages[1], ...pages[2], ...pages[0], ...pages[3]]).toEqual(gallerySeeds("coral-reef", 0, 96));
    expect(gallerySeeds("coral-reef", MAX_START, 2)).toEqual(new SeedList("coral-reef").slice(MAX_START, 2));
  });

  it("gives another list for another name", () => {
    const a = gallerySeeds("coral-reef", 0, PAGE_SIZE);
    const b = gallerySeeds(DEFAULT_FROM, 0, PAGE_SIZE);
    expect(a.filter((s) => b.includes(s)).length).toBeLessThan(3);
    expect(nextListName(DEFAULT_FROM)).toBe(nextListName(DEFAULT_FROM));
    expect(nextListName(DEFAULT_FROM)).not.toBe(DEFAULT_FROM);
  });

  it("refuses a position or count that is not a whole number ≥ 0", () => {
    expect(() => gallerySeeds("x", -1, 3)).toThrow(RangeError);
    expect(() => gallerySeeds("x", 0.5, 3)).toThrow(/start must be a whole number/);
    expect(() => gallerySeeds("x", 0, Number.NaN)).toThrow(/count must be a whole number/);
  });
});

describe("parseGalleryQuery", () => {
  it("reads the list, the start and the share link's parameters", () => {
    const q = parseGalleryQuery("?from=coral-reef&start=48&n=9&T=4");
    expect(q).toEqual({
      params: { ...DEFAULT_PARAMS, viaPointCount: 9, stepSize: 4 },
      track: null,
      from: "coral-reef",
      start: 48,
      problems: [],
    });
    expect(parseGalleryQuery("")).toEqual({
      params: DEFAULT_PARAMS,
      track: null,
      from: DEFAULT_FROM,
      start: 0,
      problems: [],
    });
  });

  it("reads the track keys as the share link does, and its links carry them", () => {
    const q = parseGalleryQuery("?n=6&track=20&gap=10&kmax=0.05&from=coral-reef");
    expect(q.track).toEqual({ width: 20, gap: 10, kmax: 0.05 });
    expect(q.problems).toEqual([]);
    expect(appHref(q.params, "s-1", q.track)).toBe("./?seed=s-1&n=6&track=20&gap=10&kmax=0.05");
    expect(appHomeHref(q.params, q.track)).toBe("./?n=6&track=20&gap=10&kmax=0.05");
    expect(galleryHref(q.params, "coral-reef", 24, q.track)).toBe(
      "./gallery.html?n=6&track=20&gap=10&kmax=0.05&from=coral-reef&start=24",
    );
    expect(appHomeHref(DEFAULT_PARAMS, { width: 5, gap: 0 })).toBe("./?track=5");
    // Bad values: the link's sentences, and no track.
    const bad = parseGalleryQuery("?track=0&gap=x");
    expect(bad.track).toBeNull();
    expect(bad.problems.join("\n")).toContain(
      "track=0 is out of range (allowed: 0 < track ≤ 100000); ignored, not a track",
    );
    expect(parseGalleryQuery("?n=101&track=20").problems).toContain(
      "a track needs n from 3 to 100, got n=101; track ignored, not a track",
    );
  });

  it("corrects a bad link as the app would, naming the value and the range", () => {
    const q = parseGalleryQuery(`n=abc&start=-2&from=&seed=s&via=1,2,3,4,5,6&zz=1`);
    expect(q.params).toEqual(DEFAULT_PARAMS);
    expect(q.from).toBe(DEFAULT_FROM);
    expect(q.start).toBe(0);
    expect(q.problems).toEqual([
      'n="abc" is not a number; using 5 (allowed: a whole number from 1 to 10000)',
      'unknown key "zz" ignored',
      'from is empty; using "quintic"',
      `start="-2" is not usable; using 0 (allowed: a whole number from 0 to ${MAX_START})`,
      "seed ignored: a gallery shows the seeds of its list (from)",
      "via ignored: each loop of a gallery has its own seed's via points",
    ]);
    expect(parseGalleryQuery(`start=${MAX_START + 1}`).start).toBe(0);
    const long = parseGalleryQuery(`from=${"é".repeat(70)}`);
    expect([...long.from]).toHaveLength(64);
    expect(long.problems).toEqual(["from is longer than 64 characters; using its first 64"]);
  });

  it("never throws, and its parameters are always valid", () => {
    fc.assert(
      fc.property(fc.string(), (text) => {
        const q = parseGalleryQuery(text);
        expect(seedProblem(q.from)).toBeNull();
        expect(Number.isInteger(q.start) && q.start >= 0 && q.start <= MAX_START).toBe(true);
        expect(parseQuery(paramsQuery(q.params)).params).toEqual(q.params);
      }),
    );
  });
});

describe("links", () => {
  const params = { ...DEFAULT_PARAMS, viaPointCount: 9, stepSize: 4 };
  it("point at the app and the gallery relative to the page, with the parameters that differ", () => {
    expect(paramsQuery(DEFAULT_PARAMS)).toBe("");
    expect(paramsQuery(params)).toBe("n=9&T=4");
    expect(appHref(params, "misty-heron-42")).toBe("./?seed=misty-heron-42&n=9&T=4");
    expect(appHref(DEFAULT_PARAMS, "a&b")).toBe("./?seed=a%26b");
    expect(appHomeHref(DEFAULT_PARAMS)).toBe("./");
    expect(appHomeHref(params)).toBe("./?n=9&T=4");
    expect(galleryHref(DEFAULT_PARAMS, DEFAULT_FROM)).toBe("./gallery.html");
    expect(galleryHref(params, "coral-reef", 24)).toBe("./gallery.html?n=9&T=4&from=coral-reef&start=24");
  });
});
