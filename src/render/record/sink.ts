// Opening the sink of a recording format (frameSink.ts). Each format is a module of its own,
// loaded only when it is used.

import type { FrameSink, SinkSpec } from "./frameSink.ts";
import type { RecordFormat } from "./plan.ts";

export type { FrameSink, SinkSpec };

/** The sink for `format` at `spec`, or an Error saying why this browser cannot make one. */
export async function openSink(format: RecordFormat, spec: SinkSpec): Promise<FrameSink> {
  switch (format) {
    case "webm": {
      const { openWebM } = await import("./webm.ts");
      return openWebM(spec);
    }
    case "mp4": {
      const { openMP4 } = await import("./mp4.ts");
      return openMP4(spec);
    }
    case "gif": {
      const { openGIF } = await import("./gif.ts");
      return openGIF(spec);
    }
  }
}
