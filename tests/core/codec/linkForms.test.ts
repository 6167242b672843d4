// Issue 24, item 2: parseQuery takes a share link however it comes (a whole URL, a relative one,
// "?query", a bare query, the "#hash" form) and reads the same loop from each. A whole URL read as
// a bare query lost its seed, and `seed ?? "fallback"` then drew another loop without a word.

import { describe, expect, it } from "vitest";
import { generate, parseQuery, toJSON, toQuery } from "../../../src/core/index.ts";

const QUERY = toQuery({ viaPointCount: 7, stepSize: 12.5 }, "misty-heron-42");
const VIA = toQuery({}, "hand made", [
  { x: 0, y: 0, vx: 100, vy: 0, ax: 0, ay: 20 },
  { x: 300, y: 200, vx: -50, vy: 80, ax: 0, ay: 0 },
]);

describe("parseQuery reads a link in every form", () => {
  const forms = (query: string): [string, string][] => [
    ["a bare query", query],
    ["?query", `?${query}`],
    ["a whole URL", `https://example.org/loops/?${query}`],
    ["a whole URL with a fragment", `https://example.org/loops/index.html?${query}#plots`],
    ["a URL with a port and a sub-path", `http://127.0.0.1:5173/some/sub/path/?${query}`],
    ["a file: URL", `file:///home/me/loops/index.html?${query}`],
    ["a relative URL", `embed.html?${query}`],
    ["a root-relative URL", `/loops/?${query}`],
    ["the #hash form", `#${query}`],
    ["the #?hash form", `#?${query}`],
    ["a URL with the hash form", `https://example.org/loops/#${query}`],
    ["with blanks around it, as pasted", `  https://example.org/loops/?${query}\n`],
  ];

  it.each(forms(QUERY))("%s gives the same loop", (_, link) => {
    const parsed = parseQuery(link);
    expect(parsed.problems).toEqual([]);
    expect(parsed.seed).toBe("misty-heron-42");
    expect(parsed.params).toEqual(parseQuery(QUERY).params);
    expect(parsed.params.viaPointCount).toBe(7);
    expect(toJSON(generate(parsed.params, parsed.seed!))).toBe(
      toJSON(generate({ viaPointCount: 7, stepSize: 12.5 }, "misty-heron-42")),
    );
  });

  it.each(forms(VIA))("%s keeps the via points set by hand and a seed with a blank", (_, link) => {
    const parsed = parseQuery(link);
    expect(parsed.problems).toEqual([]);
    expect(parsed.seed).toBe("hand made");
    expect(parsed.viaPoints).toEqual(parseQuery(VIA).viaPoints);
    expect(parsed.viaPoints).toHaveLength(2);
  });

  it("reads the query of a URL that has both a query and a hash, and a seed's own # and ?", () => {
    expect(parseQuery("https://example.org/?seed=a&n=3#seed=b").seed).toBe("a");
    const odd = toQuery({}, "what?#now");
    expect(odd).toBe("seed=what%3F%23now");
    for (const link of [odd, `?${odd}`, `https://example.org/?${odd}`, `#${odd}`]) {
      expect(parseQuery(link).seed).toBe("what?#now");
    }
    // A "?" inside a bare query's value (typed by hand) stays part of it.
    expect(parseQuery("seed=what?&n=3")).toMatchObject({ seed: "what?", problems: [] });
  });

  it("gives no seed, and says nothing is wrong, for a URL without a query", () => {
    for (const link of ["https://example.org/loops/", "https://example.org/loops/#", "", "?", "#"]) {
      expect(parseQuery(link)).toMatchObject({ seed: null, problems: [] });
    }
  });

  it("still names an unknown key, wherever the query came from", () => {
    expect(parseQuery("https://example.org/?seed=a&colour=red").problems).toEqual(['unknown key "colour" ignored']);
    expect(parseQuery("#seed=a&colour=red").problems).toEqual(['unknown key "colour" ignored']);
  });
});
