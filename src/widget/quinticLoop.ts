// <quintic-loop>: one live contour in a host page. Attributes (SPEC.md's URL keys plus display
// ones) describe it; it draws with src/render like the app does, in its own shadow root, and
// only while someone can see it. Nothing it does may throw into the host page: every entry
// point (callbacks, observers, frames) goes through guard().

import { generate, randomSeedWord, toJSON, toQuery, PARAM_SPECS, type Generated } from "../core/index.ts";
import {
  ContourPainter,
  DEFAULT_DISPLAY,
  advanceTime,
  fitView,
  prepareScene,
  themeFor,
  wrapTime,
  type DisplayOptions,
  type DrawMode,
  type Pacing,
  type Scene,
  type View,
  type Viewport,
} from "../render/index.ts";
import {
  OBSERVED_ATTRIBUTES,
  attributeName,
  parseSwitch,
  readAttributes,
  type ThemeChoice,
  type WidgetConfig,
} from "./attributes.ts";
import { Controls, type ControlsHost } from "./controls.ts";
import { applyStyles } from "./styles.ts";
import { Visibility } from "./visibility.ts";

export const TAG = "quintic-loop";
const WARN = `<${TAG}>:`;

// In dist/ the module sits one directory below the app (widget/quintic-loop.js, or assets/ when
// embed.html bundles it), so the app is "../index.html" from import.meta.url on any host and
// sub-path. Kept in a variable: Vite would try to bundle a literal `new URL("…", import.meta.url)`.
const APP_FROM_MODULE = "../index.html";

// A host that keeps setting new bad values must not grow the set of warnings said forever.
const MAX_WARNED = 100;

/** `ref` resolved against `base` when that gives an http(s) or file address, else null. */
function webAddress(ref: string, base: string): URL | null {
  try {
    const url = new URL(ref, base);
    return url.protocol === "http:" || url.protocol === "https:" || url.protocol === "file:" ? url : null;
  } catch {
    return null;
  }
}

export interface ContourChangeDetail {
  /** The share query of the contour now shown (seed first, then non-default keys). */
  readonly query: string;
  /** core's toJSON of it: the same text the app's Export JSON saves. Built on first read. */
  readonly json: string;
}

function lazyDetail(generated: Generated, query: string): ContourChangeDetail {
  let json: string | null = null;
  return {
    query,
    get json() {
      json ??= toJSON(generated);
      return json;
    },
  };
}

function prefersReducedMotion(): boolean {
  return typeof matchMedia === "function" && matchMedia("(prefers-reduced-motion: reduce)").matches;
}

export class QuinticLoopElement extends HTMLElement implements ControlsHost {
  static get observedAttributes(): readonly string[] {
    return OBSERVED_ATTRIBUTES;
  }

  // Reflecting properties, installed on the prototype below: reading gives the value in use.
  declare seed: string;
  declare n: number;
  declare r: number;
  declare T: number;
  declare x0: number;
  declare x1: number;
  declare y0: number;
  declare y1: number;
  declare v: number;
  declare a: number;
  declare autoplay: boolean;
  declare speed: number;
  declare pacing: Pacing;
  declare controls: boolean;
  declare theme: ThemeChoice;
  declare mode: DrawMode;

  private readonly frameEl: HTMLDivElement;
  private readonly painter: ContourPainter | null = null;
  private readonly panel: Controls;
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
  private t = 0;
  private isPlaying = false;
  private playDecided = false;
  private lastTime: number | null = null;
  private raf = 0;
  private frames = 0;
  private randomSeed: string | null = null;
  private readonly warned = new Set<string>();

  constructor() {
    super();
    const root = this.attachShadow({ mode: "open" });
    applyStyles(root);
    this.frameEl = document.createElement("div");
    this.frameEl.className = "frame";
    const canvas = (label?: string) => {
      const c = document.createElement("canvas");
      if (label === undefined) c.setAttribute("aria-hidden", "true");
      else {
        c.setAttribute("role", "img");
        c.setAttribute("aria-label", label);
      }
      this.frameEl.append(c);
      return c;
    };
    // Three stacked layers, as in the app: a frame repaints only the moving point's area.
    const curve = canvas(),
      marks = canvas(),
      moving = canvas("A closed quintic loop, traced by a moving point");
    this.panel = new Controls(this);
    this.frameEl.append(this.panel.bar, this.panel.link);
    root.append(this.frameEl);
    this.visibility = new Visibility(this, (visible) => this.guard(() => this.visibilityChanged(visible)));
    const c = curve.getContext("2d", { alpha: false }),
      m = marks.getContext("2d"),
      p = moving.getContext("2d");
    if (c && m && p) this.painter = new ContourPainter({ curve: c, marks: m, moving: p });
    else this.warnOnce("this browser gives no 2D canvas context; nothing will be drawn");
  }

  // ---- custom element callbacks ----

  connectedCallback(): void {
    this.guard(() => {
      this.upgradeProperties();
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
    });
  }

  attributeChangedCallback(_name: string, before: string | null, after: string | null): void {
    if (before !== after) this.scheduleUpdate();
  }

  // ---- public API beyond the attribute properties ----

  /** Frames drawn so far (for tests and curious embedders). */
  get frameCount(): number {
    return this.frames;
  }

  /** Share query of the state the attributes describe. */
  get query(): string {
    const { params, seed } = this.read().config;
    return toQuery(params, seed);
  }

  get playing(): boolean {
    return this.isPlaying;
  }

  set playing(value: boolean) {
    this.guard(() => this.setPlaying(Boolean(value)));
  }

  play(): void {
    this.playing = true;
  }

  pause(): void {
    this.playing = false;
  }

  togglePlay(): void {
    this.playing = !this.isPlaying;
  }

  newSeed(): void {
    this.seed = randomSeedWord(Math.random);
  }

  setSpeed(speed: number): void {
    this.speed = speed;
  }

  /** Where "Open in app" points (its query is replaced by the state's); null: next to the module. */
  get appUrl(): string | null {
    return this.getAttribute("app-url");
  }

  set appUrl(value: string | null) {
    if (value === null || value === undefined) this.removeAttribute("app-url");
    else this.setAttribute("app-url", String(value));
  }

  /** The "Open in app" link's address, or null when it is turned off. */
  get appLink(): string | null {
    const { config } = this.read();
    return this.appHref(config, toQuery(config.params, config.seed));
  }

  // ---- internals ----

  private read() {
    return readAttributes(
      (name) => this.getAttribute(name),
      () => (this.randomSeed ??= randomSeedWord(Math.random)),
    );
  }

  /** Properties set before the element was defined shadow the accessors: move them to attributes. */
  private upgradeProperties(): void {
    for (const name of [...QuinticLoopElement.propertyNames, "playing", "appUrl"]) {
      if (Object.prototype.hasOwnProperty.call(this, name)) {
        const value = (this as unknown as Record<string, unknown>)[name];
        delete (this as unknown as Record<string, unknown>)[name];
        (this as unknown as Record<string, unknown>)[name] = value;
      }
    }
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
    for (const problem of reading.problems) this.warnOnce(`attribute ${problem}`);
    const previous = this.config;
    const config = (this.config = reading.config);
    const d = config.display;
    if (!this.playDecided) {
      this.playDecided = true;
      this.isPlaying = d.autoplay && !prefersReducedMotion();
    } else if (previous !== null && previous.display.autoplay !== d.autoplay) {
      this.isPlaying = d.autoplay && !prefersReducedMotion();
    }
    this.display = { ...DEFAULT_DISPLAY, mode: d.mode };
    this.dark = d.theme === "dark" || (d.theme === "auto" && this.darkQuery !== null && this.darkQuery.matches);
    this.frameEl.classList.toggle("dark", this.dark);
    const key = toQuery(config.params, config.seed);
    const changed = key !== this.key;
    if (changed) this.regenerate(config, key);
    else if (previous !== null && previous.display.controls !== d.controls) this.fit();
    this.panel.show(d.controls, this.isPlaying, d.speed);
    this.panel.setLink(this.appHref(config, key));
    this.requestFrame();
    if (changed && this.generated !== null) {
      const detail = lazyDetail(this.generated, key);
      this.dispatchEvent(
        new CustomEvent<ContourChangeDetail>("contour-change", { bubbles: true, composed: true, detail }),
      );
    }
  }

  private regenerate(config: WidgetConfig, key: string): void {
    const old = this.scene?.contour;
    const phase = old && old.period > 0 ? this.t / old.period : 0;
    this.generated = generate(config.params, config.seed);
    this.scene = prepareScene(this.generated);
    this.key = key;
    // Same phase of the lap, as in the app: the point keeps its place when the loop changes.
    this.t = wrapTime(phase * this.scene.contour.period, this.scene.contour.period);
    this.fit();
  }

  private appHref(config: WidgetConfig, key: string): string | null {
    if (!config.display.appLink) return null;
    const given = config.display.appUrl;
    const chosen = given === null ? null : webAddress(given, document.baseURI);
    // A module loaded from blob:, data: or a re-bundle has no app next to it: then no link.
    const url = chosen ?? webAddress(APP_FROM_MODULE, import.meta.url);
    if (given !== null && chosen === null) {
      const instead = url === null ? "hiding the Open in app link" : "using the app next to the widget";
      this.warnOnce(`attribute app-url=${JSON.stringify(given)} is not a web address; ${instead}`);
    }
    if (url === null) return null;
    url.search = key;
    return url.href;
  }

  private resize(): void {
    if (this.painter === null) return;
    const width = this.clientWidth,
      height = this.clientHeight,
      dpr = window.devicePixelRatio || 1;
    const vp = this.viewport;
    if (vp.width === width && vp.height === height && vp.dpr === dpr) return;
    this.viewport = { width, height, dpr };
    this.painter.resize(this.viewport);
    this.fit();
    this.requestFrame();
  }

  private fit(): void {
    if (this.scene === null) return;
    const { height } = this.viewport;
    // Keep the loop clear of the bottom bar and link when there is room to spare.
    const bottom = height >= 160 && (this.config?.display.controls || this.config?.display.appLink) ? 30 : 0;
    this.view = fitView(this.scene.contour.bounds, this.viewport, 0.05, { top: 0, right: 0, bottom, left: 0 });
  }

  private setPlaying(playing: boolean): void {
    // Even when nothing changes now: pause() before the first update means "do not autoplay".
    this.playDecided = true;
    if (playing === this.isPlaying) return;
    this.isPlaying = playing;
    this.lastTime = null;
    const d = this.config?.display;
    if (d) this.panel.show(d.controls, playing, d.speed);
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
    this.lastTime = null;
  }

  private readonly frame = (now: number): void => {
    this.raf = 0;
    this.guard(() => {
      const scene = this.scene;
      if (scene === null || this.painter === null) return;
      const speed = this.config?.display.speed ?? 1;
      if (this.isPlaying) {
        // After a pause or an off-screen spell, resume from where it was, not with a jump.
        const dt = this.lastTime === null ? 0 : Math.min(0.1, (now - this.lastTime) / 1000);
        this.t = advanceTime(scene.contour, this.t, dt, speed, this.config?.display.pacing ?? "time");
        this.lastTime = now;
      } else {
        this.lastTime = null;
      }
      this.painter.draw({ scene, view: this.view, t: this.t, options: this.display, theme: themeFor(this.dark) });
      this.frames++;
      if (this.isPlaying) this.requestFrame();
    });
  };

  /** True the first time `text` is seen (within the last MAX_WARNED distinct ones). */
  private firstTime(text: string): boolean {
    if (this.warned.has(text)) return false;
    if (this.warned.size >= MAX_WARNED) this.warned.clear();
    this.warned.add(text);
    return true;
  }

  private warnOnce(message: string): void {
    if (this.firstTime(message)) console.warn(`${WARN} ${message}`);
  }

  private guard(run: () => void): void {
    try {
      run();
    } catch (error) {
      this.stopFrames();
      const text = `${WARN} ${error instanceof Error ? error.message : String(error)}`;
      if (this.firstTime(text)) console.error(text);
    }
  }

  // ---- reflecting properties: element.n = 7 is <quintic-loop n="7"> ----

  private static readonly propertyNames: string[] = [];

  static {
    const asText = (value: unknown) => String(value);
    // Not truthiness: el.autoplay = "off" must mean off. Text goes by the attribute's own rules;
    // text that is neither stays as given, so the attribute reader warns about it.
    const toSwitch = (name: string, on: string, off: string | null) => (value: unknown) => {
      const parsed = typeof value === "boolean" ? value : parseSwitch(String(value), name);
      return parsed === null ? String(value) : parsed ? on : off;
    };
    const reflect = (
      property: string,
      attribute: string,
      get: (c: WidgetConfig) => unknown,
      toAttribute: (value: unknown) => string | null,
    ) => {
      QuinticLoopElement.propertyNames.push(property);
      Object.defineProperty(QuinticLoopElement.prototype, property, {
        configurable: true,
        enumerable: true,
        get(this: QuinticLoopElement) {
          return get(this.read().config);
        },
        set(this: QuinticLoopElement, value: unknown) {
          const text = value === null || value === undefined ? null : toAttribute(value);
          if (text === null) this.removeAttribute(attribute);
          else this.setAttribute(attribute, text);
        },
      });
    };
    reflect("seed", "seed", (c) => c.seed, asText);
    for (const spec of PARAM_SPECS) reflect(spec.key, attributeName(spec), (c) => c.params[spec.name], asText);
    reflect("autoplay", "autoplay", (c) => c.display.autoplay, toSwitch("autoplay", "on", "off"));
    reflect("speed", "speed", (c) => c.display.speed, asText);
    reflect("pacing", "pacing", (c) => c.display.pacing, asText);
    reflect("controls", "controls", (c) => c.display.controls, toSwitch("controls", "", null));
    reflect("theme", "theme", (c) => c.display.theme, asText);
    reflect("mode", "mode", (c) => c.display.mode, asText);
  }
}
