// <quintic-loop>: one live contour in a host page. Attributes (docs/format.md's URL keys plus
// display ones) describe it; it draws with src/render like the app does, in its own shadow root,
// and only while someone can see it. Nothing it does may throw into the host page: every entry
// point (callbacks, observers, frames) goes through guard().

import { randomSeedWord, type Generated, type SpeedProfile } from "../core/index.ts";
import { DEFAULT_DISPLAY, Playback, prepareScene, themeFor, type DisplayOptions, type Scene } from "../render/index.ts";
import { appHref } from "./appLink.ts";
import { OBSERVED_ATTRIBUTES, queryOf, readAttributes, type WidgetConfig } from "./attributes.ts";
import { ConsoleOnce, ElementBase, TAG } from "./base.ts";
import { dispatchContourChange } from "./contourChange.ts";
import { Controls, type ControlsHost } from "./controls.ts";
import { WidgetDescription } from "./describe.ts";
import { MorphSlot, loader } from "./lazy.ts";
import { Legend } from "./legend.ts";
import { LoopSource } from "./loopSource.ts";
import { Stage } from "./stage.ts";
import { installReflectedProperties, upgradeProperties, type ReflectedProperties } from "./properties.ts";
import type { WidgetLap } from "./features/recordLap.ts";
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

  private readonly stage: Stage;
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
  /** Loads a feature's code (lazy.ts); what follows runs guarded, a failed load is one console error. */
  private readonly load = loader((run) => this.guard(run), this.log.error.bind(this.log));
  private readonly updateAgain = () => this.scheduleUpdate();
  private readonly colourArrived = () => (this.fit(), this.requestFrame());
  private readonly morphHost = { show: this.showMorphed.bind(this), warn: this.warn };
  private readonly morphCycle = new MorphSlot(this.morphHost, this.load, this.updateAgain);
  private readonly source = new LoopSource(this.load, this.updateAgain);
  /** What was said about the loop shown (or about there being none), for the live region too. */
  private loopProblem: string | null = null;

  constructor() {
    super();
    const root = this.attachShadow({ mode: "open" });
    applyStyles(root);
    const stage = (this.stage = new Stage(this.warn));
    this.a11y = new WidgetDescription(stage.image, (run) => this.guard(run));
    this.controlBar = new Controls(this, () => this.lap(), this.load);
    const { description, live } = this.a11y;
    stage.frameEl.append(this.legend.element, stage.notice, this.controlBar.dock, description, live);
    root.append(stage.frameEl);
    this.visibility = new Visibility(this, (visible) => this.guard(() => this.visibilityChanged(visible)));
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
    this.stage.frameEl.classList.toggle("dark", this.dark);
    const key = queryOf(config);
    // A morph turned off leaves a passing loop on screen: the attributes' own comes back.
    const changed = key !== this.key || (this.morphCycle.active && d.morph === null);
    const shown = changed && this.regenerate(config, key);
    if (shown || previous?.display.pacing !== d.pacing) this.paceShown();
    const fitAgain =
      previous !== null && (previous.display.controls !== d.controls || previous.display.colourBy !== d.colourBy);
    if (!changed && fitAgain) this.fit();
    if (this.generated !== null) this.morphCycle.configure(d.morph, config, this.generated, shown);
    this.controlBar.show(d.controls, this.playback.playing, d.speed);
    this.controlBar.setLink(appHref(config.display, key, this.warn));
    this.requestFrame();
    const said = this.loopProblem === null ? reading.problems : [...reading.problems, this.loopProblem];
    this.a11y.changed(shown ? this.generated : null, said);
    if (shown && this.generated !== null) dispatchContourChange(this, this.generated, key);
  }

  /** Shows the loop of `config`: true when a new one is drawn (false: its code loads, or there is none). */
  private regenerate(config: WidgetConfig, key: string): boolean {
    const built = this.source.build(config);
    if (built === null) return false;
    this.key = key;
    this.loopProblem = built.problem;
    if (built.problem !== null) this.log.warn(built.problem);
    this.stage.say(built.generated === null ? built.problem : null);
    if (built.generated === null) {
      // Nothing half-drawn: no loop, blank layers, the sentence.
      this.generated = this.scene = null;
      this.stopFrames();
      this.legend.show(null, "none", 0, 0);
      return false;
    }
    this.generated = built.generated;
    this.scene = built.scene;
    // Same phase of the lap, as in the app: the point keeps its place when the loop changes.
    this.playback.rebase(this.scene.contour);
    this.fit();
    return true;
  }

  /** The retimed lap the tracing point follows (pacing "retimed"), for the loop shown. */
  private paceShown(): void {
    const { config, scene } = this;
    this.playback.profile = null;
    if (config === null || scene === null) return;
    const use = (profile: SpeedProfile | null) => {
      if (this.scene?.contour === scene.contour) this.playback.profile = profile;
    };
    this.source.pace(config, scene.contour, use, this.warn);
  }

  /** A loop of the morph cycle; `query` when it is a seed's loop reached (then contour-change says so). */
  private showMorphed(generated: Generated, retime: ((t: number) => number) | null, query: string | null): void {
    const t = this.playback.t;
    this.generated = generated;
    this.scene = prepareScene(generated);
    this.playback.rebase(this.scene.contour);
    if (retime !== null) this.playback.seek(retime(t));
    // Between seeds the profile is another loop's (render then paces by time); a seed reached gets its own.
    if (query !== null) this.paceShown();
    this.fit();
    if (query !== null) dispatchContourChange(this, generated, query);
  }

  /** The loop as shown now, for the Record button (null before the first). */
  private lap(): WidgetLap | null {
    const { scene, display: options, playback: p, config } = this;
    const viewport = this.stage.viewport;
    if (scene === null) return null;
    const lap: WidgetLap = { scene, viewport, options, theme: themeFor(this.dark), speed: p.speed, pacing: p.pacing };
    // The file's link is the full address "Open in app" has (issue 20), or the query alone.
    const linkBase = config === null ? null : appHref(config.display, this.key, () => {});
    if (linkBase !== null) lap.linkBase = linkBase;
    return lap;
  }

  private resize(): void {
    if (!this.stage.resize(this.clientWidth, this.clientHeight, window.devicePixelRatio || 1)) return;
    this.fit();
    this.requestFrame();
  }

  private fit(): void {
    if (this.scene !== null) this.stage.fit(this.scene, this.legend, this.config?.display);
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
    const { viewport } = this.stage;
    if (this.raf !== 0 || !this.connected || this.scene === null) return;
    if (viewport.width === 0 || viewport.height === 0 || !this.visibility.visible) return;
    if (!this.stage.canPaint(this.display.colourBy, this.load, this.colourArrived)) return;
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
      if (scene === null || this.stage.painter === null) return;
      const t = this.playback.tick(now);
      // A paused pen at the lap's start has drawn nothing: show the whole loop, not an empty box.
      const blank = this.display.mode === "pen" && !this.playback.playing && t === 0;
      const options = blank ? { ...this.display, mode: "trail" as const } : this.display;
      this.stage.draw({ scene, t, options, theme: themeFor(this.dark) });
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
