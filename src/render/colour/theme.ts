// Colours for the canvas and plots. The app picks one from prefers-color-scheme; the widget can
// pass its own.

export interface Theme {
  readonly name: "light" | "dark";
  readonly background: string;
  readonly curve: string;
  readonly curveFaint: string;
  readonly trail: string;
  readonly viaPoint: string;
  readonly viaLabel: string;
  readonly viaBox: string;
  readonly randomPoint: string;
  readonly naivePoint: string;
  readonly tracer: string;
  readonly velocity: string;
  readonly acceleration: string;
  readonly grid: string;
  readonly text: string;
  readonly plotX: string;
  readonly plotY: string;
  /** Cycled by segment index when segments are coloured. */
  readonly segmentColours: readonly string[];
}

export const LIGHT: Theme = {
  name: "light",
  background: "#fbfbf8",
  curve: "#1d4ed8",
  curveFaint: "rgba(29, 78, 216, 0.28)",
  trail: "#1d4ed8",
  viaPoint: "#111827",
  viaLabel: "#374151",
  viaBox: "rgba(17, 24, 39, 0.35)",
  randomPoint: "#dc2626",
  naivePoint: "#d97706",
  tracer: "#111827",
  velocity: "#059669",
  acceleration: "#c026d3",
  grid: "rgba(17, 24, 39, 0.12)",
  text: "#374151",
  plotX: "#1d4ed8",
  plotY: "#059669",
  segmentColours: ["#1d4ed8", "#059669", "#d97706", "#7c3aed", "#0891b2", "#db2777"],
};

export const DARK: Theme = {
  name: "dark",
  background: "#0f1115",
  curve: "#7aa2ff",
  curveFaint: "rgba(122, 162, 255, 0.3)",
  trail: "#a5c0ff",
  viaPoint: "#f3f4f6",
  viaLabel: "#d1d5db",
  viaBox: "rgba(243, 244, 246, 0.35)",
  randomPoint: "#f87171",
  naivePoint: "#fbbf24",
  tracer: "#ffffff",
  velocity: "#34d399",
  acceleration: "#f472b6",
  grid: "rgba(243, 244, 246, 0.12)",
  text: "#d1d5db",
  plotX: "#7aa2ff",
  plotY: "#34d399",
  segmentColours: ["#7aa2ff", "#34d399", "#fbbf24", "#c4b5fd", "#67e8f9", "#f9a8d4"],
};

export function themeFor(dark: boolean): Theme {
  return dark ? DARK : LIGHT;
}
