// <quintic-loop> tracks (issue 17, section 3) and retimed pacing (issue 18), in the built widget:
// the `track`, `gap`, `kmax` attributes draw core's generateTrack with its edges and start line;
// `vmax` … `grip` pace the tracing point by core's retime profile; bad values warn with the value
// and its range and leave a valid state; no valid track shows the sentence and nothing else. Each
// of these loads its code on first use (issue 21): a plain loop fetches none of it.

import type { Browser, Request } from "playwright-core";
import { afterAll, beforeAll, describe, expect, inject, it } from "vitest";
import { generate, generateTrack, retime, toJSON } from "../../src/core/index.ts";
import { writeVia } from "../../src/core/internal.ts";
import { launchChromium } from "./support/browser.ts";
import { counters, openWidgetPage, widgetImage, type WidgetPage } from "./support/widget.ts";

const base = inject("baseURL");
let browser: Browser;

beforeAll(async () => {
  browser = await launchChromium();
});
afterAll(async () => {
  await browser?.close();
});

/** A widget page, and every widget chunk it fetched (file names under widget/). */
async function open(body: string): Promise<WidgetPage & { chunks: string[] }> {
  const chunks: string[] = [];
  const page = await openWidgetPage(browser, base, body);
  const seen = (request: Request) => {
    const name = /\/widget\/(quintic-loop-[^/]+\.js)$/.exec(new URL(request.url()).pathname)?.[1];
    if (name !== undefined) chunks.push(name);
  };
  page.page.on("request", seen);
  return { ...page, chunks };
}

const drawn = (page: WidgetPage, id: string) =>
  page.page.waitForFunction(
    (id) => (document.getElementById(id) as unknown as { frameCount: number }).frameCount > 0,
    id,
  );

interface TrackProps {
  track: number | null;
  gap: number | null;
  kmax: number | null;
  n: number;
  query: string;
  notice: string | null;
}

const props = (page: WidgetPage, id: string): Promise<TrackProps> =>
  page.page.$eval(`#${id}`, (el) => {
    const loop = el as unknown as TrackProps;
    const notice = el.shadowRoot!.querySelector<HTMLElement>(".notice")!;
    return {
      track: loop.track,
      gap: loop.gap,
      kmax: loop.kmax,
      n: loop.n,
      query: loop.query,
      notice: notice.hidden ? null : notice.textContent,
    };
  });

describe("<quintic-loop track>", () => {
  it("draws core's track with its edges, reflects track/gap/kmax, and loads the track code only then", async () => {
    const expected = generateTrack({ viaPointCount: 6 }, "track-seed-1", { width: 20, gap: 10 });
    // The same centre line with no track: the picture differs by the road, its edges and the start line.
    const via = writeVia(expected.contour.viaPoints);
    const page = await open(
      `<quintic-loop id="plain" seed="track-seed-1" n="6" autoplay="off" via="${via}" style="width: 480px; height: 360px"></quintic-loop>`,
    );
    try {
      await drawn(page, "plain");
      expect(page.chunks.filter((c) => c.includes("track"))).toEqual([]);
      await page.page.evaluate(() => {
        document.body.insertAdjacentHTML(
          "beforeend",
          `<quintic-loop id="t" seed="track-seed-1" n="6" track="20" gap="10" autoplay="off" style="width: 480px; height: 360px"></quintic-loop>`,
        );
      });
      await drawn(page, "t");
      expect(page.chunks.some((c) => c.startsWith("quintic-loop-track-"))).toBe(true);
      expect(await props(page, "t")).toEqual({
        track: 20,
        gap: 10,
        kmax: null,
        n: 6,
        query: "seed=track-seed-1&n=6&track=20&gap=10",
        notice: null,
      });
      const change = (await counters(page.page)).changes.find((c) => c.id === "t")!;
      expect(change.query).toBe("seed=track-seed-1&n=6&track=20&gap=10");
      expect(change.json).toBe(toJSON(expected));
      const [track, plain] = await Promise.all([widgetImage(page.page, "#t"), widgetImage(page.page, "#plain")]);
      expect(track.url).not.toBe(plain.url);
      expect(track.colours).toBeGreaterThan(plain.colours);
      // Properties set the attributes: kmax added, the same rules.
      await page.page.$eval("#t", (el) => Object.assign(el, { kmax: 0.5 }));
      await expect.poll(async () => (await props(page, "t")).kmax).toBe(0.5);
      expect(await page.page.$eval("#t", (el) => el.getAttribute("kmax"))).toBe("0.5");
      expect(page.errors).toEqual([]);
    } finally {
      await page.close();
    }
  });

  it("bad values: one warning naming the value and its range, and a valid state (no half-applied track)", async () => {
    const page = await open(
      `<quintic-loop id="neg" seed="track-seed-2" n="6" track="-5" autoplay="off"></quintic-loop>
       <quintic-loop id="gap" seed="track-seed-2" n="6" track="20" gap="wide" autoplay="off"></quintic-loop>
       <quintic-loop id="few" seed="track-seed-2" n="2" track="20" autoplay="off"></quintic-loop>
       <quintic-loop id="lone" seed="track-seed-2" n="6" kmax="0.1" autoplay="off"></quintic-loop>`,
    );
    try {
      for (const id of ["neg", "gap", "few", "lone"]) await drawn(page, id);
      const warned = (text: string) => page.warnings.filter((w) => w.includes(text));
      expect(warned("track=-5")).toEqual([
        "<quintic-loop>: attribute track=-5 is out of range (allowed: 0 < track ≤ 100000); ignored, not a track",
      ]);
      expect(warned("gap=")).toEqual([
        '<quintic-loop>: attribute gap="wide" is not a number (allowed: 0 ≤ gap ≤ 100000); ignored, using gap=0',
      ]);
      expect(warned("n=2")).toEqual([
        "<quintic-loop>: attribute a track needs n from 3 to 100, got n=2; track ignored, not a track",
      ]);
      expect(warned("kmax ignored")).toHaveLength(1);
      // A bad width or n: the seed's own loop, no track; a bad gap: the track with gap 0.
      expect(await props(page, "neg")).toMatchObject({ track: null, gap: null, query: "seed=track-seed-2&n=6" });
      expect(await props(page, "few")).toMatchObject({ track: null, n: 2 });
      expect(await props(page, "lone")).toMatchObject({ track: null, kmax: null });
      expect(await props(page, "gap")).toMatchObject({ track: 20, gap: 0, query: "seed=track-seed-2&n=6&track=20" });
      const changes = (await counters(page.page)).changes;
      expect(changes.find((c) => c.id === "neg")!.json).toBe(toJSON(generate({ viaPointCount: 6 }, "track-seed-2")));
      expect(changes.find((c) => c.id === "gap")!.json).toBe(
        toJSON(generateTrack({ viaPointCount: 6 }, "track-seed-2", { width: 20 })),
      );
      expect(page.errors).toEqual([]);
    } finally {
      await page.close();
    }
  });

  it("no valid track in 1 000 draws: the core's sentence shown and warned, nothing drawn, no contour-change", async () => {
    let sentence = "";
    try {
      generateTrack({ viaPointCount: 10, maxX: 100, maxY: 100 }, "no-room-1", { width: 60 });
    } catch (error) {
      sentence = (error as Error).message;
    }
    expect(sentence).toMatch(/^no valid track for seed "no-room-1" in 1000 attempts/);
    const page = await open(
      `<quintic-loop id="ok" seed="no-room-1" n="10" x1="100" y1="100" autoplay="off"></quintic-loop>`,
    );
    try {
      await drawn(page, "ok");
      const before = await widgetImage(page.page, "#ok");
      expect(before.colours).toBeGreaterThan(3);
      await page.page.$eval("#ok", (el) => el.setAttribute("track", "60"));
      await expect.poll(async () => (await props(page, "ok")).notice, { timeout: 30_000 }).toBe(sentence);
      expect(page.warnings).toContain(`<quintic-loop>: ${sentence}`);
      const after = await widgetImage(page.page, "#ok");
      expect(after.colours).toBe(1); // blank layers: not the old loop, not a half-made track
      expect((await counters(page.page)).changes.filter((c) => c.id === "ok")).toHaveLength(1);
      // A width that fits again: a track is drawn and the sentence goes.
      await page.page.$eval("#ok", (el) => {
        el.setAttribute("n", "4");
        el.setAttribute("track", "8");
      });
      await expect.poll(async () => (await props(page, "ok")).notice).toBeNull();
      await expect.poll(async () => (await counters(page.page)).changes.filter((c) => c.id === "ok").length).toBe(2);
      expect(page.errors).toEqual([]);
    } finally {
      await page.close();
    }
  });
});

interface Paced {
  vmax: number | null;
  alat: number | null;
  along: number | null;
  adec: number | null;
  grip: string | null;
  pacing: string;
  lapTime: number | null;
}

const paced = (page: WidgetPage, id: string): Promise<Paced> =>
  page.page.$eval(`#${id}`, (el) => {
    const loop = el as unknown as Paced & { playback: { profile: { lapTime: number } | null } };
    const { vmax, alat, along, adec, grip, pacing } = loop;
    return { vmax, alat, along, adec, grip, pacing, lapTime: loop.playback.profile?.lapTime ?? null };
  });

describe("<quintic-loop vmax>: retimed pacing", () => {
  it("paces the tracing point by core's retime profile; the limits reflect; the code loads only then", async () => {
    const lapTime = retime(generate({}, "misty-heron-42").contour, { vmax: 30, alat: 9.81 }).lapTime;
    const page = await open(`<quintic-loop id="own" seed="misty-heron-42"></quintic-loop>`);
    try {
      await drawn(page, "own");
      expect(await paced(page, "own")).toMatchObject({ vmax: null, pacing: "time", lapTime: null });
      expect(page.chunks.filter((c) => c.includes("retime"))).toEqual([]);
      await page.page.$eval("#own", (el) => Object.assign(el, { vmax: 30, alat: "9.81" }));
      await expect.poll(async () => (await paced(page, "own")).lapTime).toBe(lapTime);
      expect(await paced(page, "own")).toEqual({
        vmax: 30,
        alat: 9.81,
        along: null,
        adec: null,
        grip: "box",
        pacing: "retimed",
        lapTime,
      });
      expect(page.chunks.some((c) => c.startsWith("quintic-loop-retimePace-"))).toBe(true);
      expect(await page.page.$eval("#own", (el) => (el as unknown as { query: string }).query)).toBe(
        "seed=misty-heron-42&vmax=30&alat=9.81",
      );
      // pacing="length" keeps the limits in the link but glides at constant speed.
      await page.page.$eval("#own", (el) => el.setAttribute("pacing", "length"));
      await expect.poll(async () => (await paced(page, "own")).pacing).toBe("length");
      expect((await paced(page, "own")).lapTime).toBeNull();
      expect(page.errors).toEqual([]);
    } finally {
      await page.close();
    }
  });

  it("bad limits warn with the value and what is allowed, and the loop keeps its own timing", async () => {
    const page = await open(
      `<quintic-loop id="zero" seed="misty-heron-42" vmax="0" autoplay="off"></quintic-loop>
       <quintic-loop id="ellipse" seed="misty-heron-42" vmax="30" grip="ellipse" alat="9.81" autoplay="off"></quintic-loop>
       <quintic-loop id="lonely" seed="misty-heron-42" pacing="retimed" autoplay="off"></quintic-loop>`,
    );
    try {
      for (const id of ["zero", "ellipse", "lonely"]) await drawn(page, id);
      expect(await paced(page, "zero")).toMatchObject({ vmax: null, pacing: "time", lapTime: null });
      expect(page.warnings.filter((w) => w.includes("attribute vmax"))).toEqual([
        "<quintic-loop>: attribute vmax (top speed) must be a number from 1e-9 to 1000000000, got 0; ignored, the loop keeps its own timing",
      ]);
      expect(await paced(page, "ellipse")).toMatchObject({ vmax: 30, grip: "box", pacing: "retimed" });
      expect(page.warnings.filter((w) => w.includes("grip"))).toEqual([
        "<quintic-loop>: attribute grip=ellipse needs both alat and along (the ellipse's axes); along missing: give it or use grip=box; using grip=box",
      ]);
      expect(await paced(page, "lonely")).toMatchObject({ pacing: "time", lapTime: null });
      expect(page.warnings).toContain(
        '<quintic-loop>: attribute pacing="retimed" needs the limits of a retimed lap (a top speed vmax); using time',
      );
      expect(page.errors).toEqual([]);
    } finally {
      await page.close();
    }
  });
});

describe("<quintic-loop controls>: a recording's link", () => {
  it("carries the full address Open in app has (issue 20), not the query alone", async () => {
    const page = await open(`<quintic-loop id="r" seed="record-link-1" n="4" controls autoplay="off"></quintic-loop>`);
    try {
      await drawn(page, "r");
      const { link, linkBase } = await page.page.$eval("#r", (el) => {
        const loop = el as unknown as { appLink: string | null; lap(): { linkBase?: string } | null };
        return { link: loop.appLink, linkBase: loop.lap()?.linkBase ?? null };
      });
      expect(link).toBe(`${base}index.html?seed=record-link-1&n=4`);
      expect(linkBase).toBe(link);
    } finally {
      await page.close();
    }
  });
});
