// What the page and the generator worker say to each other: a numbered request for one loop,
// and a reply with the same number carrying the result as transferable data (or the error's
// message). The page keeps the numbers; the worker only echoes them.

import type { ContourParams, GeneratedData, ViaPoint } from "../../core/index.ts";

export interface GenerateRequest {
  readonly id: number;
  readonly params: Readonly<ContourParams>;
  readonly seed: string;
  readonly viaPoints: readonly Readonly<ViaPoint>[] | null;
}

export type GenerateReply =
  | { readonly id: number; readonly ok: true; readonly data: GeneratedData }
  | { readonly id: number; readonly ok: false; readonly message: string };
