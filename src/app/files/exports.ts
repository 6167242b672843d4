// The four exports. Each reads the current Generated result; none changes state.

import {
  evenlySpacedPoints,
  fileMetadata,
  linkComment,
  toCSV,
  toJSON,
  toSVG,
  type Generated,
  type SpeedProfile,
} from "../../core/index.ts";
import { compositePNG, type LayerCanvas } from "../../render/index.ts";
import { fileBase, saveBlob, saveText } from "./download.ts";
import type { ViewSettings } from "../store/viewSettings.ts";

/** Format-sized files for huge loops: the path stays within this of the curve, in world units. */
export function svgTolerance(generated: Generated): number {
  const b = generated.contour.bounds;
  return Math.max(0.05, 1e-6 * Math.max(b.maxX - b.minX, b.maxY - b.minY));
}

export const SVG_HINT = "SVG path within max(0.05, 10⁻⁶ × the loop's size) world units of the curve";

/**
 * The share link on this page's address and the JSON: what every exported file carries (with
 * the retimed lap's limits when the Drive has one).
 */
export function metadataOf(generated: Generated, retime: SpeedProfile | null): ReturnType<typeof fileMetadata> {
  return fileMetadata(generated, location.href, { retime });
}

/** A CSV table's first line when "CSV with link" is on (else none): `# quintic-loops: <link>`. */
export function csvLinkLine(
  generated: Generated,
  settings: Pick<ViewSettings, "csvLink">,
  retime: SpeedProfile | null,
): string {
  return settings.csvLink ? (linkComment(metadataOf(generated, retime)) ?? "") : "";
}

/**
 * The stacked canvases (bottom first) as one PNG at device resolution, named after the seed,
 * with the loop's link and JSON in its text chunks.
 */
export async function exportPNG(
  layers: readonly LayerCanvas[],
  generated: Generated,
  retime: SpeedProfile | null,
): Promise<void> {
  saveBlob(`${fileBase(generated.seed)}.png`, await compositePNG(layers, metadataOf(generated, retime)));
}

export function exportSVG(
  generated: Generated,
  settings: Pick<ViewSettings, "display">,
  retime: SpeedProfile | null,
): void {
  const svg = toSVG(generated.contour, {
    tolerance: svgTolerance(generated),
    showViaPoints: settings.display.viaPoints,
    randomPoints: settings.display.randomPoints ? generated.randomPoints : undefined,
    metadata: metadataOf(generated, retime),
  });
  saveText(`${fileBase(generated.seed)}.svg`, svg, "image/svg+xml");
}

export function exportJSON(generated: Generated, retime: SpeedProfile | null): void {
  saveText(`${fileBase(generated.seed)}.json`, toJSON(generated, { retime }), "application/json");
}

export function exportCSV(
  generated: Generated,
  settings: Pick<ViewSettings, "csvKind" | "csvCount" | "csvLink">,
  retime: SpeedProfile | null,
): void {
  const even = settings.csvKind === "even";
  const points = even ? evenlySpacedPoints(generated.contour, settings.csvCount) : generated.randomPoints;
  const suffix = even ? `even-${settings.csvCount}` : "random";
  saveText(
    `${fileBase(generated.seed)}-${suffix}.csv`,
    csvLinkLine(generated, settings, retime) + toCSV(points),
    "text/csv",
  );
}
