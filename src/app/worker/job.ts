// One generation job, the same in the worker and in the page: a track's keys without via points
// ask for generateTrack (the format's track draw, at most 1 000 attempts, a RangeError with the format's
// sentence when none is valid); anything else is generate's loop.

import { generate, generateTrack, type Generated, type GeneratedTrack } from "../../core/index.ts";
import type { GenerateRequest } from "./protocol.ts";

export function generateJob(
  job: Omit<GenerateRequest, "id">,
  onAttempt?: (attempt: number) => void,
): Generated | GeneratedTrack {
  const { params, seed, viaPoints, track } = job;
  if (track != null && viaPoints === null) return generateTrack(params, seed, track, onAttempt);
  return generate(params, seed, viaPoints);
}
