// <quintic-loop>: one live contour in a host page. Attributes (docs/format.md's URL keys plus
// display ones) describe it; it draws with src/render like the app does, in its own shadow root,
// and only while someone can see it. Nothing it does may throw into the host page: every entry
// point (callbacks, observers, frames) goes through guard().

import { generate, randomSeedWord, type Generated } from "../core/index.ts";
import {
  ContourPainter,
  DEFAULT_DISPLAY,
  Playback,
  findLayerContexts,
  fitView,
  prepareScene,
  themeFor,
  type DisplayOptions,
  type Scene,
  type View,
  type Viewport,
} from "../render/index.ts";
import { appHref } from "./appLink.ts";
import { OBSERVED_ATTRIBUTES, queryOf, readAttributes, type WidgetConfig } from "./attributes.ts";
import { ConsoleOnce } from "./consoleOnce.ts";
import { dispatchContourChange } from "./contourChange.ts";
import { Controls, type ControlsHost } from "./controls.ts";
import { WidgetDescription } from "./describe.ts";
import { LEGEND_HEIGHT, Legend } from "./legend.ts";
import { MorphCycle } from "./morphCycle.ts";
import { installReflectedProperties, upgradeProperties, type ReflectedProperties } from "./properties.ts";
import type { WidgetLap } from "./recordLap.ts";
import { ElementBase, TAG } from "./base.ts";
import { applyStyles } from "./styles.ts";
import { Visibility, prefersReducedMotion } from "./visibility.ts";

export type { ContourChangeDetail } from "./contourChange.ts";

/**
 * `<quintic-loop>`: one live loop on any page, drawn in its own shadow root. Its contour
 * attributes are the share link's keys with the link's ranges and corrections (docs/format.md);
 * display attributes set how it plays. Every attribute is also a property (reading gives the
 * value in use, after correction). It never throws into the page: a bad value is one console
 * warning naming the attribute and the value used instead.
 *
 * @example
 * const loop = document.createElement("quintic-loop");
 * loop.seed = "misty-heron-42";
 * loop.n = 7;
 * loop.addEventListener("contour-change", (e) => console.log(e.detail.query));
 * document.body.append(loop);
 */
// eslint-disable-next-line @typescript-eslint/no-unsafe-declaration-merging -- the properties' types (end of file)
export class QuinticLoopElement extends ElementBase implements ControlsHost {
  static get observedAttributes(): readonly string[] {
    return OBSERVED_ATTRIBUTES;
  }

  // The attributes' properties (seed, n, …, morph): installed on the prototype below, typed by
  // the interface of the same name at the end.

  private readonly frameEl: HTMLDivElement;
  private readonly painter: ContourPainter | null = null;
  /** The play / new seed / speed bar and the app link (not `controls`: that is the attribute). */
  private readonly controlBar: Controls;
  private readonly legend = new Legend();
  /** The canvas's name, hidden description and live region. */
  private readonly a11y: WidgetDescription;
  private readonly visibility: Visibility;
  private resizeObserver: ResizeObserver | null = null;
  private darkQuery: MediaQueryList | null = null;
  private connected = false;
  private updatePending = false;
  private config: WidgetConfig | null = null;
  /** Query of the contour drawn; regenerate only when it changes. */
  private key = "";
  private generated: Generated | null = null;
  private scene: Scene | null = null;
  private viewport: Viewport = { width: 0, height: 0, dpr: 1 };
  private view: View = { cx: 0, cy: 0, scale: 1 };
  private display: DisplayOptions = { ...DEFAULT_DISPLAY };
  private dark = false;
  private readonly playback = new Playback();
  /** Whether to play was settled: by the first update (autoplay), or earlier by play() / pause(). */
  private playDecided = false;
  private raf = 0;
  private frames = 0;
  private randomSeed: string | null = null;
  private readonly log = new ConsoleOnce(`<${TAG}>:`);
  private readonly warn = (message: string) => this.log.warn(message);
  private readonly morphCycle = new MorphCycle({
    show: (generated, retime, query) => this.showMorphed(generated, retime, query),
    warn: (message) => this.log.warn(message),
  });

  constructor() {
    super();
    const root = this.attachShadow({ mode: "open" });
    applyStyles(root);
    this.frameEl = document.createElement("div");
    this.frameEl.className = "frame";
    const canvas = () => this.frameEl.appendChild(document.createElement("canvas"));
    // Three stacked layers, as in the app: a frame repaints only the moving point's area. The top
    // one is the image a screen reader meets; the others are hidden from it.
    const curve = canvas(),
      marks = canvas(),
      moving = canvas();
    curve.setAttribute("aria-hidden", "true");
    marks.setAttribute("aria-hidden", "true");
    this.a11y = new WidgetDescription(moving, (run) => this.guard(run));
    this.controlBar = new Controls(this, () => this.lap());
    this.frameEl.append(this.legend.element, this.controlBar.dock, this.a11y.description, this.a11y.live);
    root.append(this.frameEl);
    this.visibility = new Visibility(this, (visible) => this.guard(() => this.visibilityChanged(visible)));
    const layers = findLayerContexts(curve, marks, moving);
    if (layers !== null) this.painter = new ContourPainter(layers);
    else this.log.warn("this browser gives no 2D canvas context; nothing will be drawn");
  }

  // ---- custom element callbacks ----

  /** Custom element callback: starts drawing (while on screen) when the element joins a page. */
  connectedCallback(): void {
    this.guard(() => {
      upgradeProperties(this, [...QuinticLoopElement.propertyNames, "playing", "appUrl"]);
      this.connected = true;
      this.visibility.start();
      if (typeof ResizeObserver !== "undefined") {
        this.resizeObserver = new ResizeObserver(() => this.guard(() => this.resize()));
        this.resizeObserver.observe(this);
      }
      if (typeof matchMedia === "function") {
        this.darkQuery = matchMedia("(prefers-color-scheme: dark)");
        this.darkQuery.addEventListener("change", this.schemeChanged);
      }
      this.resize();
      this.scheduleUpdate();
    });
  }

  /** Custom element callback: releases the page's observers and frames; the state stays. */
  disconnectedCallback(): void {
    this.guard(() => {
      // Release everything the element holds on the page; state stays for a reconnection.
      this.connected = false;
      this.stopFrames();
      this.visibility.stop();
      this.resizeObserver?.disconnect();
      this.resizeObserver = null;
      this.darkQuery?.removeEventListener("change", this.schemeChanged);
      this.darkQuery = null;
      this.a11y.cancel();
    });
  }

  /** Custom element callback: attribute changes are applied together, in one update. */
  attributeChangedCallback(_name: string, before: string | null, after: string | null): void {
    if (before !== after) this.scheduleUpdate();
  }

  // ---- public API beyond the attribute properties ----

  /** Frames drawn so far (for tests and curious embedders). */
  get frameCount(): number {
    return this.frames;
  }

  /** The share link's query of the loop the attributes describe (seed first, then non-default keys). */
  get query(): string {
    return queryOf(this.read().config);
  }

  /** Whether the tracing point moves; set it to play or pause. */
  get playing(): boolean {
    return this.playback.playing;
  }

  set playing(value: boolean) {
    this.guard(() => this.setPlaying(Boolean(value)));
  }

  /** Plays (before the element is on the page too: then it does not wait for autoplay). */
  play(): void {
    this.playing = true;
  }

  /** Pauses; a paused loop is still drawn whole (in mode="pen", what the pen has drawn, or the whole loop). */
  pause(): void {
    this.playing = false;
  }

  /** Plays if paused, pauses if playing. */
  togglePlay(): void {
    this.playing = !this.playback.playing;
  }

  /** A new random loop: a new seed, and via points set by hand (`via`) dropped, as in the app. */
  newSeed(): void {
    this.removeAttribute("via");
    this.seed = randomSeedWord();
  }

  /**
   * Sets the speed attribute.
   * @param speed - laps per 12 s, 0.05 to 8
   */
  setSpeed(speed: number): void {
    this.speed = speed;
  }

  /**
   * Where "Open in app" points (its query is replaced by the loop's), the `app-url` attribute. From
   * the npm package there is no link without it; the site's own copy links to the app beside it.
   */
  get appUrl(): string | null {
    return this.getAttribute("app-url");
  }

  set appUrl(value: string | null) {
    if (value === null || value === undefined) this.removeAttribute("app-url");
    else this.setAttribute("app-url", String(value));
  }

  /** The "Open in app" link's address, or null when there is none (turned off, or no app-url from npm). */
  get appLink(): string | null {
    const { config } = this.read();
    return appHref(config.display, queryOf(config), this.warn);
  }

  // ---- internals ----

  private read() {
    return readAttributes(
      (name) => this.getAttribute(name),
      () => (this.randomSeed ??= randomSeedWord()),
    );
  }

  /** Attribute changes arrive one by one (a parser sets all of them): apply them together. */
  private scheduleUpdate(): void {
    if (this.updatePending) return;
    this.updatePending = true;
    queueMicrotask(() => {
      this.updatePending = false;
      this.guard(() => this.update());
    });
  }

  private update(): void {
    if (!this.connected) return; // connectedCallback schedules again
    const reading = this.read();
    for (const problem of reading.problems) this.log.warn(`attribute ${problem}`);
    const previous = this.config;
    const config = (this.config = reading.config);
    const d = config.display;
    if (!this.playDecided || (previous !== null && previous.display.autoplay !== d.autoplay)) {
      this.playDecided = true;
      this.playback.setPlaying(d.autoplay && !prefersReducedMotion());
    }
    this.playback.speed = d.speed;
    this.playback.pacing = d.pacing;
    this.display = { ...DEFAULT_DISPLAY, mode: d.mode, colourBy: d.colourBy };
    this.dark = d.theme === "dark" || (d.theme === "auto" && this.darkQuery !== null && this.darkQuery.matches);
    this.frameEl.classList.toggle("dark", this.dark);
    const key = queryOf(config);
    // A morph turned off leaves a passing loop on screen: the attributes' own comes back.
    const changed = key !== this.key || (this.morphCycle.active && d.morph === null);
    if (changed) this.regenerate(config, key);
    else if (
      previous !== null &&
      (previous.display.controls !== d.controls || previous.display.colourBy !== d.colourBy)
    )
      this.fit();
    if (this.generated !== null) this.morphCycle.configure(d.morph, config, this.generated, changed);
    this.controlBar.show(d.controls, this.playback.playing, d.speed);
    this.controlBar.setLink(appHref(config.display, key, this.warn));
    this.requestFrame();
    this.a11y.changed(changed ? this.generated : null, reading.problems);
    if (changed && this.generated !== null) dispatchContourChange(this, this.generated, key);
  }

  private regenerate(config: WidgetConfig, key: string): void {
    this.generated = generate(config.params, config.seed, config.viaPoints);
    this.scene = prepareScene(this.generated);
    this.key = key;
    // Same phase of the lap, as in the app: the point keeps its place when the loop changes.
    this.playback.rebase(this.scene.contour);
    this.fit();
  }

  /** A loop of the morph cycle; `query` when it is a seed's loop reached (then contour-change says so). */
  private showMorphed(generated: Generated, retime: ((t: number) => number) | null, query: string | null): void {
    const t = this.playback.t;
    this.generated = generated;
    this.scene = prepareScene(generated);
    this.playback.rebase(this.scene.contour);
    if (retime !== null) this.playback.seek(retime(t));
    this.fit();
    if (query !== null) dispatchContourChange(this, generated, query);
  }

  /** The loop as shown now, for the Record button (null before the first). */
  private lap(): WidgetLap | null {
    const { scene, viewport, display: options, playback: p } = this;
    return scene && { scene, viewport, options, theme: themeFor(this.dark), speed: p.speed, pacing: p.pacing };
  }

  private resize(): void {
    if (this.painter === null) return;
    const width = this.clientWidth,
      height = this.clientHeight,
      dpr = window.devicePixelRatio || 1;
    const was = this.viewport;
    if (was.width === width && was.height === height && was.dpr === dpr) return;
    this.viewport = { width, height, dpr };
    this.painter.resize(this.viewport);
    this.fit();
    this.requestFrame();
  }

  /** Fits the loop to the frame, clear of the legend above and the controls below; places the legend. */
  private fit(): void {
    if (this.scene === null) return;
    const { width, height } = this.viewport;
    const by = this.config?.display.colourBy ?? "none";
    this.legend.show(this.scene.contour, by, width, height);
    // Keep the loop clear of the bottom bar and link when there is room to spare.
    const bottom = height >= 160 && (this.config?.display.controls || this.config?.display.appLink) ? 30 : 0;
    const top = Legend.fits(by, width, height) ? LEGEND_HEIGHT : 0;
    this.view = fitView(this.scene.contour.bounds, this.viewport, 0.05, { top, right: 0, bottom, left: 0 });
  }

  private setPlaying(playing: boolean): void {
    // Even when nothing changes now: pause() before the first update means "do not autoplay".
    this.playDecided = true;
    if (playing === this.playback.playing) return;
    this.playback.setPlaying(playing);
    const d = this.config?.display;
    if (d) this.controlBar.show(d.controls, playing, d.speed);
    this.requestFrame();
  }

  private visibilityChanged(visible: boolean): void {
    if (visible) this.requestFrame();
    else this.stopFrames();
  }

  private readonly schemeChanged = (): void => {
    this.guard(() => {
      if (this.config?.display.theme === "auto") this.scheduleUpdate();
    });
  };

  /** One frame, when there is something to draw and someone to see it. */
  private requestFrame(): void {
    if (this.raf !== 0 || !this.connected || this.painter === null || this.scene === null) return;
    if (this.viewport.width === 0 || this.viewport.height === 0 || !this.visibility.visible) return;
    this.raf = requestAnimationFrame(this.frame);
  }

  private stopFrames(): void {
    if (this.raf !== 0) cancelAnimationFrame(this.raf);
    this.raf = 0;
    this.playback.resetClock(); // back on screen, it resumes where it was, without a jump
    this.morphCycle.resetClock();
  }

  private readonly frame = (now: number): void => {
    this.raf = 0;
    this.guard(() => {
      if (this.playback.playing) this.morphCycle.frame(now);
      const scene = this.scene;
      if (scene === null || this.painter === null) return;
      const t = this.playback.tick(now);
      // A paused pen at the lap's start has drawn nothing: show the whole loop, not an empty box.
      const blank = this.display.mode === "pen" && !this.playback.playing && t === 0;
      const options = blank ? { ...this.display, mode: "trail" as const } : this.display;
      this.painter.draw({ scene, view: this.view, t, options, theme: themeFor(this.dark) });
      this.frames++;
      if (this.playback.playing) this.requestFrame();
    });
  };

  private guard(run: () => void): void {
    try {
      run();
    } catch (error) {
      this.stopFrames();
      this.log.error(error instanceof Error ? error.message : String(error));
    }
  }

  // Installed on the prototype; the names are kept for upgradeProperties.
  private static readonly propertyNames = installReflectedProperties<QuinticLoopElement>(
    QuinticLoopElement.prototype,
    (element) => element.read().config,
  );
}

// The reflected properties' types, merged into the class: defined on its prototype at run time.
// eslint-disable-next-line @typescript-eslint/no-empty-object-type, @typescript-eslint/no-unsafe-declaration-merging -- see above
export interface QuinticLoopElement extends ReflectedProperties {}
