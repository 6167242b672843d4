// The generator off the main thread: generate (the via points, the contour with its arc-length
// table, the random points) for each request, replied with its buffers transferred, not copied.
// The page rebuilds the result with generatedFromData, bit for bit the same as generating there.

import { generate, generatedTransfer } from "../../core/index.ts";
import type { GenerateReply, GenerateRequest } from "./protocol.ts";

addEventListener("message", (event: MessageEvent<GenerateRequest>) => {
  const { id, params, seed, viaPoints } = event.data;
  let reply: GenerateReply;
  let transfer: Transferable[] = [];
  try {
    const result = generatedTransfer(generate(params, seed, viaPoints));
    reply = { id, ok: true, data: result.data };
    transfer = result.transfer;
  } catch (error) {
    reply = { id, ok: false, message: error instanceof Error ? error.message : String(error) };
  }
  postMessage(reply, { transfer });
});
