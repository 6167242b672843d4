// Messages between the gallery page and its tile worker.

import type { ContourParams } from "../core/index.ts";
import type { Viewport } from "../render/index.ts";
import type { TileLine } from "./loopLine.ts";

export interface TileRequest {
  id: number;
  params: ContourParams;
  seed: string;
  viewport: Viewport;
}

export type TileReply = { id: number; ok: true; line: TileLine } | { id: number; ok: false; message: string };
