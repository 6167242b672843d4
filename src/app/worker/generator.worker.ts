// The generator off the main thread: generate (the via points, the contour with its arc-length
// table, the random points) for each request, then flatten the loop to the tolerances the page
// is going to draw it at first (render/scene.ts's seedTolerances) and sample the analysis plots'
// table (render/analysisSeries.ts), replied with every buffer
// transferred, not copied. The page rebuilds the result with generatedFromData, bit for bit the
// same as generating there, and seeds its scene with the polylines: flattening n = 10 000 at
// two tolerances costs longer than a frame, and it would otherwise be the page's.

import { generatedTransfer, type Contour, type GeneratedTrack } from "../../core/index.ts";
import { sampleAnalysisTable } from "../../render/plots/analysisSeries.ts";
import { scenePolyline, seedTolerances } from "../../render/scene/scene.ts";
import { PROGRESS_MS, type GenerateReply, type GenerateRequest, type PolylineData } from "./protocol.ts";
import { generateJob } from "./job.ts";

/** The seeds that could be flattened (one past the point cap is left to the page), trimmed to size. */
function polylines(contour: Contour): PolylineData[] {
  const out: PolylineData[] = [];
  for (const tolerance of seedTolerances(contour)) {
    try {
      const line = scenePolyline(contour, tolerance);
      out.push({
        tolerance,
        count: line.count,
        xy: line.xy.slice(),
        t: line.t.slice(),
        segmentStart: line.segmentStart,
      });
    } catch (error) {
      if (!(error instanceof RangeError)) throw error;
    }
  }
  return out;
}

addEventListener("message", (event: MessageEvent<GenerateRequest>) => {
  const { id } = event.data;
  let reply: GenerateReply;
  let transfer: Transferable[] = [];
  try {
    let said = performance.now();
    const generated = generateJob(event.data, (attempt) => {
      const now = performance.now();
      if (now - said < PROGRESS_MS) return;
      said = now;
      postMessage({ id, progress: attempt } satisfies GenerateReply);
    });
    const lines = polylines(generated.contour);
    const analysis = sampleAnalysisTable(generated.contour);
    const result = generatedTransfer(generated);
    const track = "track" in generated ? (generated as GeneratedTrack).track : null;
    reply = { id, ok: true, data: result.data, polylines: lines, analysis: { ...analysis }, track };
    const buffers = new Set<ArrayBufferLike>(result.transfer as ArrayBufferLike[]);
    for (const line of lines) for (const a of [line.xy, line.t, line.segmentStart]) buffers.add(a.buffer);
    for (const column of Object.values(analysis)) if (column instanceof Float64Array) buffers.add(column.buffer);
    transfer = [...buffers] as Transferable[];
  } catch (error) {
    reply = { id, ok: false, message: error instanceof Error ? error.message : String(error) };
  }
  postMessage(reply, { transfer });
});
