// The lil-gui panel. It edits AppState through the host and never generates anything itself.
// Number fields have no lil-gui min/max on purpose: lil-gui would clamp silently, while
// correctParam corrects with a sentence the user sees.

import GUI, { type Controller, type NumberController } from "lil-gui";
import { LIMITS, PARAM_SPECS, correctParam, describeRange, type ContourParams, type ParamName } from "../core/index.ts";
import { isDecimalNumber } from "../core/internal.ts";
import { SPEED_RANGE } from "../render/index.ts";
import { SVG_HINT } from "./exports.ts";
import type { AppState } from "./state.ts";

/** The panel's width in CSS pixels. */
export const PANEL_WIDTH = 300;

export interface PanelHost {
  readonly state: AppState;
  /**
   * Applies a corrected value; returns a sentence when another parameter had to move. Not
   * `finished` (mid-typing): a value out of order with its partner bound is not applied at all.
   */
  setParam(name: ParamName, value: number, finished: boolean): string | null;
  setSeed(seed: string): void;
  newSeed(): void;
  togglePlay(): void;
  scrub(t: number): void;
  displayChanged(refit: boolean): void;
  fit(): void;
  exportPNG(): void;
  exportSVG(): void;
  exportJSON(): void;
  exportCSV(): void;
  copyLink(): void;
  embed(): void;
  message(text: string): void;
}

function hint(folder: GUI, text: string): void {
  const p = document.createElement("p");
  p.className = "gui-hint";
  p.textContent = text;
  folder.$children.append(p);
}

export class Panel {
  readonly gui: GUI;
  private readonly paramControllers: Controller[] = [];
  private readonly seedField: { seed: string };
  private readonly seedController: Controller;
  private readonly playController: Controller;
  private readonly tController: Controller;
  private readonly buttons: Record<string, () => void>;
  private readonly fields: ContourParams;

  constructor(
    container: HTMLElement,
    private readonly host: PanelHost,
  ) {
    const state = host.state;
    this.fields = { ...state.params };
    // lil-gui's stylesheet comes bundled (main.ts), not injected: the app then runs under a strict CSP.
    this.gui = new GUI({ container, title: "Quintic Loops", width: PANEL_WIDTH, injectStyles: false });
    this.buttons = {
      newSeed: () => host.newSeed(),
      play: () => host.togglePlay(),
      fit: () => host.fit(),
      png: () => host.exportPNG(),
      svg: () => host.exportSVG(),
      json: () => host.exportJSON(),
      csv: () => host.exportCSV(),
      link: () => host.copyLink(),
      embed: () => host.embed(),
    };

    const contour = this.gui.addFolder("Contour (seed document's constants)");
    for (const spec of PARAM_SPECS) {
      // Bound to a copy: lil-gui writes what was typed, the state gets only corrected values.
      const c = contour.add(this.fields, spec.name).name(spec.seedName);
      c.domElement.title = `${spec.description} (URL key ${spec.key}; ${describeRange(spec)}, default ${spec.default})`;
      // Arrow keys and drags move whole numbers; "false": do not snap typed values silently.
      if (spec.integer) (c as NumberController).step(1, false);
      // Typing: apply the nearest valid value at once, keep the sentence for when typing ends.
      c.onChange((value: number) => this.applyParam(spec.name, value, false));
      c.onFinishChange((value: number) => this.applyParam(spec.name, value, true));
      const input = (c as unknown as { $input?: HTMLInputElement }).$input;
      input?.addEventListener("change", () => {
        if (!isDecimalNumber(input.value)) {
          host.message(
            `${spec.seedName}: ${JSON.stringify(input.value.slice(0, 20))} is not a number; keeping ${state.params[spec.name]}`,
          );
          c.updateDisplay();
        }
      });
      this.paramControllers.push(c);
    }

    const seed = this.gui.addFolder("Seed");
    this.seedField = { seed: state.seed };
    this.seedController = seed
      .add(this.seedField, "seed")
      .name("seed")
      .onFinishChange((value: string) => {
        // Untrimmed, as a share link and the widget take it: " x" is the loop of ?seed=%20x.
        const chars = [...value];
        if (chars.length < LIMITS.minSeedLength) {
          host.message(`The seed cannot be empty; keeping ${JSON.stringify(state.seed)}`);
          this.seedField.seed = state.seed;
          this.seedController.updateDisplay();
          return;
        }
        if (chars.length > LIMITS.maxSeedLength)
          host.message(
            `The seed is limited to ${LIMITS.maxSeedLength} characters; using the first ${LIMITS.maxSeedLength}`,
          );
        host.setSeed(chars.slice(0, LIMITS.maxSeedLength).join(""));
      });
    this.seedController.domElement.title = `any text of ${LIMITS.minSeedLength} to ${LIMITS.maxSeedLength} characters`;
    seed.add(this.buttons, "newSeed").name("New seed (N)");
    seed.add(this.buttons, "link").name("Copy link");
    seed.add(this.buttons, "embed").name("Embed");

    const anim = this.gui.addFolder("Animation");
    this.playController = anim.add(this.buttons, "play").name(state.playing ? "Pause (space)" : "Play (space)");
    anim.add(state, "speed", SPEED_RANGE.min, SPEED_RANGE.max, 0.05).name("speed (laps / 12 s)");
    this.tController = anim
      .add(state, "t", 0, 1, 0.001)
      .name("t")
      .decimals(2)
      .onChange((v: number) => host.scrub(v));
    anim
      .add(state, "pacing", { "by t (real, uneven speed)": "time", "by arc length (constant speed)": "length" })
      .name("pacing");

    const display = this.gui.addFolder("Display").close();
    const d = state.display;
    const redraw = () => host.displayChanged(false);
    display
      .add(d, "mode", { "whole curve + fading trail": "trail", "pen: draw behind the point": "pen" })
      .name("drawing")
      .onChange(redraw);
    display
      .add(state, "framing", { "whole contour": "contour", "via-point box": "viaBox" })
      .name("frame")
      .onChange(() => host.displayChanged(true));
    display.add(this.buttons, "fit").name("Fit view (F)");
    display.add(d, "viaPoints").name("via points").onChange(redraw);
    display.add(d, "viaNumbers").name("via point numbers").onChange(redraw);
    display.add(d, "viaBox").name("via-point box").onChange(redraw);
    display.add(d, "colourSegments").name("colour segments").onChange(redraw);
    display.add(d, "randomPoints").name("random points").onChange(redraw);
    display.add(d, "naivePoints").name("naive sample in t").onChange(redraw);
    display.add(d, "tracer").name("tracing point").onChange(redraw);
    display.add(d, "velocity").name("velocity arrow").onChange(redraw);
    display.add(d, "acceleration").name("acceleration arrow").onChange(redraw);
    display.add(d, "lineWidth", 0.5, 6, 0.25).name("line width").onChange(redraw);
    display.add(state, "showPlots").name("plots and coefficients").onChange(redraw);
    hint(
      display,
      "Red: random points uniform in arc length (the seed's method). Amber: the same numbers spent uniformly in t, bunched where the point moves slowly.",
    );

    const exp = this.gui.addFolder("Export");
    exp.add(this.buttons, "png").name("Export PNG");
    exp.add(this.buttons, "svg").name("Export SVG");
    exp.add(this.buttons, "json").name("Export JSON");
    exp.add(this.buttons, "csv").name("Export CSV");
    exp.add(state, "csvKind", { "random points": "random", "evenly spaced points": "even" }).name("CSV points");
    exp.add(state, "csvCount", 1, 100_000, 1).name("evenly spaced m");
    hint(
      exp,
      `PNG: the canvas at device resolution. ${SVG_HINT}. JSON: the whole state, identical for the same link. CSV: x, y, t, s.`,
    );

    this.setPeriod(1);
  }

  private applyParam(name: ParamName, value: unknown, finished: boolean): void {
    const spec = PARAM_SPECS.find((s) => s.name === name)!;
    const corrected = correctParam(name, value);
    const moved = this.host.setParam(name, corrected.value, finished);
    if (finished || moved) {
      // The field shows the value in use, and the user learns why it differs.
      this.refreshParams();
      if (corrected.problem && finished) this.host.message(`${spec.seedName}: ${corrected.problem}`);
      if (moved) this.host.message(moved);
    }
  }

  refreshParams(): void {
    Object.assign(this.fields, this.host.state.params);
    for (const c of this.paramControllers) c.updateDisplay();
    this.seedField.seed = this.host.state.seed;
    this.seedController.updateDisplay();
  }

  setPeriod(period: number): void {
    this.tController
      .min(0)
      .max(period)
      .step(period / 10_000);
    this.tController.updateDisplay();
  }

  updateTime(): void {
    this.tController.updateDisplay();
  }

  syncPlaying(): void {
    this.playController.name(this.host.state.playing ? "Pause (space)" : "Play (space)");
  }
}
