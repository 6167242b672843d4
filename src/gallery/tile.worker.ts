// Large loops off the page's thread: n = 10⁴ takes about half a second to generate, which on
// the page would be a long task blocking scrolling and input. The same idea as the app's
// generator worker (src/app/worker/), not shared with it: the gallery uses core and render only,
// and it needs only the tile's flattened polyline back, transferred rather than copied.

import { NoTrackError, tileLine, tileLineBuffers } from "./loopLine.ts";
import type { TileReply, TileRequest, TileWorkerReady } from "./tileProtocol.ts";

addEventListener("message", (event: MessageEvent<TileRequest>) => {
  const { id, params, seed, viewport, track } = event.data;
  let reply: TileReply;
  let transfer: Transferable[] = [];
  try {
    const line = tileLine(params, seed, viewport, track);
    reply = { id, ok: true, line };
    transfer = tileLineBuffers(line);
  } catch (error) {
    const message = error instanceof Error ? error.message : String(error);
    reply = { id, ok: false, message, noTrack: error instanceof NoTrackError };
  }
  postMessage(reply, { transfer });
});

postMessage({ ready: true } satisfies TileWorkerReady);
