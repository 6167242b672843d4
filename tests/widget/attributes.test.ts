// The widget's pure parts in Node: attribute reading follows the share link's rules, and the
// embed snippets are escaped and point at the deployment's files.

import { describe, expect, it } from "vitest";
import { DEFAULT_PARAMS, parseQuery } from "../../src/core/index.ts";
import { readAttributes } from "../../src/widget/attributes.ts";
import { embedSnippets } from "../../src/core/index.ts";
import { escapeAttribute } from "../../src/core/internal.ts";

const read = (attributes: Record<string, string>) =>
  readAttributes(
    (name) => attributes[name] ?? null,
    () => "fresh-seed-10",
  );

describe("readAttributes", () => {
  it("replaces a seed that no link can carry (half a surrogate pair) with a fresh one, saying why", () => {
    const { config, problems } = read({ seed: "a\ud800" });
    expect(config.seed).toBe("fresh-seed-10");
    expect(problems).toEqual([expect.stringMatching(/well-formed text.*using the random seed "fresh-seed-10"/)]);
  });

  it("gives the defaults, a fresh seed and no problems for a bare element", () => {
    const { config, problems } = read({});
    expect(config.params).toEqual(DEFAULT_PARAMS);
    expect(config.seed).toBe("fresh-seed-10");
    expect(config.display).toMatchObject({
      autoplay: true,
      speed: 1,
      pacing: "time",
      controls: false,
      theme: "auto",
      mode: "trail",
      colourBy: "none",
      appLink: true,
      appUrl: null,
    });
    expect(problems).toEqual([]);
  });

  it("reads the same values as a share query with the same keys (T arrives lower-cased)", () => {
    const { config, problems } = read({ seed: "s", n: "7", t: "2.5", x0: "900", x1: "100", a: "3" });
    const parsed = parseQuery("seed=s&n=7&T=2.5&x0=900&x1=100&a=3");
    expect(config.params).toEqual(parsed.params);
    expect(problems).toHaveLength(1); // x0 > x1: swapped, as the link reader does
  });

  it("replaces each bad value with one sentence naming the attribute and the value used", () => {
    const { config, problems } = read({
      n: "lots",
      t: "-3",
      seed: "",
      autoplay: "maybe",
      controls: "",
      "no-app-link": "",
      speed: "99",
      pacing: "fast",
    });
    expect(config.params.viaPointCount).toBe(5);
    expect(config.params.stepSize).toBe(0.001);
    expect(config.seed).toBe("fresh-seed-10");
    expect(config.display).toMatchObject({ autoplay: true, controls: true, appLink: false, speed: 8, pacing: "time" });
    expect(problems).toEqual([
      'n="lots" is not a number; using 5 (allowed: a whole number from 1 to 10000)',
      'T="-3" is out of range; using 0.001 (allowed: a number from 0.001 to 10000)',
      'seed is empty; using the random seed "fresh-seed-10"',
      'autoplay="maybe" is not on or off; using on',
      'speed="99" is out of range; using 8 (allowed: a number from 0.05 to 8)',
      'pacing="fast" is not one of time, length, retimed; using time',
    ]);
  });

  it("reads color-by as colour-by, and says which wins when both are given and disagree", () => {
    expect(read({ "color-by": "speed" })).toMatchObject({ config: { display: { colourBy: "speed" } }, problems: [] });
    expect(read({ "color-by": "rainbow" }).problems).toEqual([
      'color-by="rainbow" is not one of none, speed, curvature; using none',
    ]);
    expect(read({ "colour-by": "speed", "color-by": "Speed" })).toMatchObject({
      config: { display: { colourBy: "speed" } },
      problems: [],
    });
    const both = read({ "colour-by": "curvature", "color-by": "speed" });
    expect(both.config.display.colourBy).toBe("curvature");
    expect(both.problems).toEqual([
      'color-by="speed" and colour-by="curvature" disagree; using colour-by\'s curvature',
    ]);
  });

  it("reads colour-by (none, speed, curvature; any case), and warns about anything else, using none", () => {
    expect(read({ "colour-by": "speed" }).config.display.colourBy).toBe("speed");
    expect(read({ "colour-by": " Curvature " }).config.display.colourBy).toBe("curvature");
    expect(read({ "colour-by": "none" })).toMatchObject({ config: { display: { colourBy: "none" } }, problems: [] });
    const bad = read({ "colour-by": "rainbow" });
    expect(bad.config.display.colourBy).toBe("none");
    expect(bad.problems).toEqual(['colour-by="rainbow" is not one of none, speed, curvature; using none']);
    expect(read({ "colour-by": "" }).problems).toHaveLength(1);
  });

  it("keeps a seed with markup as text, truncates long seeds like the link reader", () => {
    expect(read({ seed: "<b>x</b>" }).config.seed).toBe("<b>x</b>");
    expect(read({ seed: "<b>x</b>" }).problems[0]).toContain("contains markup");
    const long = "é".repeat(70);
    expect(read({ seed: long }).config.seed).toBe(parseQuery(`seed=${encodeURIComponent(long)}`).seed);
  });
});

describe("embedSnippets", () => {
  it("names a bad base address instead of failing inside URL", () => {
    expect(() => embedSnippets("seed=x", "not a url")).toThrow(
      /baseUrl must be an absolute address such as location.href, got "not a url"/,
    );
    expect(() => embedSnippets(5 as never, "https://example.org/")).toThrow(TypeError);
  });

  it("writes the module tag with non-default attributes and the iframe of embed.html", () => {
    const { script, iframe } = embedSnippets(
      "?seed=misty-heron-42&n=7&T=2.5",
      "https://example.org/loops/index.html?seed=old",
    );
    expect(script).toBe(
      '<script type="module" src="https://example.org/loops/widget/quintic-loop.js"></script>\n' +
        '<quintic-loop seed="misty-heron-42" n="7" T="2.5"></quintic-loop>',
    );
    expect(iframe).toBe(
      '<iframe src="https://example.org/loops/embed.html?seed=misty-heron-42&amp;n=7&amp;T=2.5" title="Quintic loop" width="480" height="360" loading="lazy"></iframe>',
    );
  });

  it("escapes whatever the seed holds", () => {
    const { script, iframe } = embedSnippets(
      `seed=${encodeURIComponent('"><script>alert(1)</script>')}`,
      "https://example.org/",
    );
    expect(script).toContain('seed="&quot;&gt;&lt;script&gt;alert(1)&lt;/script&gt;"');
    expect(script.match(/<script/g)).toHaveLength(1);
    expect(iframe).not.toMatch(/[<>"]script/);
    expect(escapeAttribute(`&<>"'`)).toBe("&amp;&lt;&gt;&quot;&#39;");
  });

  it("leaves the seed out when the query has none (the widget draws a fresh one)", () => {
    expect(embedSnippets("", "https://example.org/").script).toContain("<quintic-loop></quintic-loop>");
  });
});
