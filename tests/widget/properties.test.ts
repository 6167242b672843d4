// The element's reflected properties on a stand-in element (no DOM needed): what each setter
// writes to its attribute and what each getter reads back, for the types properties.ts promises
// (issue 24, item 8: morph and via are properties too, via as text or an array).

import { describe, expect, it } from "vitest";
import { generate, parseQuery } from "../../src/core/index.ts";
import { readAttributes } from "../../src/widget/attributes.ts";
import { installReflectedProperties, type ReflectedProperties } from "../../src/widget/properties.ts";

class Stand {
  readonly attributes = new Map<string, string>();
  getAttribute(name: string): string | null {
    return this.attributes.get(name) ?? null;
  }
  setAttribute(name: string, value: string): void {
    this.attributes.set(name, value);
  }
  removeAttribute(name: string): void {
    this.attributes.delete(name);
  }
}

installReflectedProperties(
  Stand.prototype as unknown as Element,
  (el) =>
    readAttributes(
      (name) => (el as unknown as Stand).getAttribute(name),
      () => "fresh-seed-10",
    ).config,
);
const element = () => new Stand() as Stand & ReflectedProperties;

describe("the widget's reflected properties", () => {
  it("morph takes a time, a number of seconds, true or false, and reads the time in use", () => {
    const el = element();
    expect(el.morph).toBe("off");
    el.morph = 8;
    expect(el.attributes.get("morph")).toBe("8s");
    expect(el.morph).toBe("8s");
    el.morph = "1500ms";
    expect(el.morph).toBe("1.5s");
    el.morph = false;
    expect(el.attributes.get("morph")).toBe("off");
    expect(el.morph).toBe("off");
    el.morph = true;
    expect(el.morph).toBe("8s");
    el.morph = null;
    expect(el.attributes.has("morph")).toBe(false);
  });

  it("via takes the link's text or an array of via points, and reads the text in use", () => {
    const el = element();
    expect(el.via).toBeNull();
    const points = generate({ viaPointCount: 3 }, "hand-made-1").viaPoints;
    el.via = points;
    expect(parseQuery(`via=${el.attributes.get("via")}`).viaPoints).toEqual(points);
    expect(el.via).toBe(el.attributes.get("via"));
    el.via = "0,0,1,0,0,0.5";
    expect(el.via).toBe("0,0,1,0,0,0.5");
    el.via = null;
    expect(el.via).toBeNull();
  });

  it("a contour parameter takes a number or its text and reads the value in use", () => {
    const el = element();
    el.n = 7;
    expect(el.attributes.get("n")).toBe("7");
    el.T = "2.5";
    expect(el.T).toBe(2.5);
    el.x0 = 5.6; // a whole number is wanted: the link's rule rounds it
    expect(el.x0).toBe(6);
    expect(el.seed).toBe("fresh-seed-10");
  });
});
