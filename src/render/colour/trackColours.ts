// A track's colours in each theme: the road between the edges, the edges, the error colour of a
// stretch that fails a condition (the format's tracks), and the start/finish line's chequers. Kept
// beside the themes rather than in them, so that a theme a host page passes needs no track fields.

import type { Theme } from "./theme.ts";

export interface TrackColours {
  /** The band between the edges. */
  readonly road: string;
  readonly edge: string;
  /** An edge stretch where a condition fails. */
  readonly error: string;
  /** The start/finish line's two chequer colours, and its heading mark. */
  readonly chequerDark: string;
  readonly chequerLight: string;
}

const LIGHT_TRACK: TrackColours = Object.freeze({
  road: "rgba(17, 24, 39, 0.07)",
  edge: "#374151",
  error: "#e11d48",
  chequerDark: "#111827",
  chequerLight: "#f9fafb",
});

const DARK_TRACK: TrackColours = Object.freeze({
  road: "rgba(243, 244, 246, 0.08)",
  edge: "#9ca3af",
  error: "#fb7185",
  chequerDark: "#111827",
  chequerLight: "#f3f4f6",
});

/** The track colours that go with `theme`. */
export function trackColours(theme: Theme): TrackColours {
  return theme.name === "dark" ? DARK_TRACK : LIGHT_TRACK;
}
