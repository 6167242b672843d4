// The architecture as data: the layers of src/, what each may import, and each layer's rooms
// (folders) in order. A room may import the rooms before it in its layer, never those after it,
// and never its layer's root files (the facade or composition root that sits above every room).
// eslint.config.js turns this into import rules; tests/architecture.test.ts checks the tree
// against it (no circles, no unlisted room, file and folder sizes). ARCHITECTURE.md explains it.

/** @type {Record<string, { uses: string[]; rooms: string[] }>} */
export const LAYERS = {
  core: {
    uses: [],
    rooms: [
      "math",
      "params",
      "spline",
      "arcLength",
      "contour",
      "sampling",
      "analysis",
      "retime",
      "build",
      "track",
      "codec",
      "export",
      "trackFiles",
    ],
  },
  render: { uses: ["core"], rooms: ["colour", "scene", "frame", "plots", "time", "file", "record"] },
  ui: { uses: [], rooms: [] },
  app: {
    uses: ["core", "render", "ui", "formats"],
    rooms: [
      "store",
      "worker",
      "pointer",
      "files",
      "page",
      "stage",
      "record",
      "morph",
      "edit",
      "drive",
      "track",
      "panel",
    ],
  },
  widget: { uses: ["core", "render"], rooms: ["features"] },
  embed: { uses: ["core", "render", "widget"], rooms: [] },
  gallery: { uses: ["core", "render", "ui"], rooms: [] },
  // Files robots load whose headings need atan2, sin and cos (correct to rounding, not bit-identical).
  formats: { uses: ["core"], rooms: [] },
  cli: { uses: ["core", "formats"], rooms: [] },
};

/** Packages a layer may not import although npm has them (the GUI library is the app's alone). */
export const LAYER_PACKAGES = { app: ["lil-gui"] };
