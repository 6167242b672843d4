// `quintic-loops generate`: one loop, as the app exports it, on stdout or in a file.

import { readFileSync, statSync } from "node:fs";
import { basename } from "node:path";
import { fromFile, handTrack, PARAM_SPECS, VIA_KEY, type TrackLoop } from "../core/index.ts";
import { GENERATE_OPTIONS, choice, readFlags, text, wholeNumber, type Values } from "./args.ts";
import { mergeQueryFlags, readContour, type ContourRequest } from "./contour.ts";
import { DRIVE_FORMATS, driveDocument, isDriveFormat, retimeOfFlags } from "./drive.ts";
import { EXIT, UsageError } from "./errors.ts";
import { GENERATE_FORMATS, formatLoop, generateLoop, type Look } from "./formats.ts";
import { GENERATE_HELP } from "./help.ts";
import { AtomicFile } from "./output.ts";
import {
  TRACK_FORMATS,
  checkTrackFlags,
  isTrackFormat,
  mapBase,
  readTrack,
  trackFiles,
  trackOf,
  trackQuery,
} from "./trackFormats.ts";

/** --plain and --even, each only with the format it changes. */
export function readLook(values: Values, format: string, svg: string, csv: string): Look {
  if (values.plain === true && format !== svg) throw new UsageError(`--plain goes with --format ${svg}`);
  if (values.even !== undefined && format !== csv) throw new UsageError(`--even goes with --format ${csv}`);
  if (values.comment !== undefined && format !== csv) throw new UsageError(`--comment goes with --format ${csv}`);
  return {
    plain: values.plain === true,
    even: wholeNumber(values, "even", 1, 1_000_000, 0),
    comment: values.comment === true,
  };
}

/** Files past this are refused unread (fromFile reads at most this). */
const MAX_FROM_BYTES = 512 * 1024 * 1024;

/**
 * The loop a file Quintic Loops wrote holds (--from): a JSON export, an SVG, a PNG, a video, a
 * GIF, a CSV with its link line. Strict, as every flag is: a file whose values had to be
 * corrected is refused, naming the first.
 * @throws UsageError in one line
 */
export function readFromFile(values: Values, path: string): ContourRequest {
  const given = ["seed", "query", VIA_KEY, ...PARAM_SPECS.map((s) => s.key)].filter((k) => values[k] !== undefined);
  if (given.length > 0) throw new UsageError(`--from gives the whole loop; leave out --${given[0]}`);
  let bytes: Uint8Array;
  try {
    const size = statSync(path).size;
    if (size > MAX_FROM_BYTES)
      throw new UsageError(`--from ${JSON.stringify(path)} is ${size} bytes, more than the ${MAX_FROM_BYTES} read`);
    bytes = readFileSync(path);
  } catch (error) {
    if (error instanceof UsageError) throw error;
    const code = (error as NodeJS.ErrnoException).code;
    throw new UsageError(
      `--from ${JSON.stringify(path)} cannot be read (${code === "ENOENT" ? "no such file" : (code ?? String(error))})`,
    );
  }
  const parsed = fromFile(bytes);
  if (parsed.params === null || parsed.seed === null)
    throw new UsageError(`--from ${JSON.stringify(path)}: ${parsed.problems[0]}`);
  if (parsed.problems.length > 0) {
    throw new UsageError(
      `--from ${JSON.stringify(path)}: ${parsed.problems[0]} (a file written by Quintic Loops needs no correction)`,
    );
  }
  // A drawn track comes back as its keys (the rule draws it again, bit for bit); an edited one as
  // its via points, whose validity is the file's to report, and its keys for its files.
  const track = parsed.viaPoints === null ? (parsed.track ?? null) : null;
  const handTrack = parsed.viaPoints === null ? null : (parsed.track ?? null);
  // The file's retiming limits, as --query's are: flags given on the command line win.
  const queryFlags = Object.fromEntries(Object.entries(parsed.retime ?? {}).map(([k, v]) => [k, String(v)]));
  return {
    params: parsed.params,
    seed: parsed.seed,
    viaPoints: parsed.viaPoints,
    search: new URLSearchParams(),
    queryFlags,
    track,
    handTrack,
  };
}

export function runGenerate(args: readonly string[], stdout: NodeJS.WritableStream = process.stdout): number {
  const values = readFlags("generate", args, GENERATE_OPTIONS);
  if (values.help === true) {
    stdout.write(GENERATE_HELP);
    return EXIT.ok;
  }
  const from = text(values, "from");
  const request = from === undefined ? readContour(values, { seedFlag: true }) : readFromFile(values, from);
  if (request.seed === null)
    throw new UsageError("generate: --seed is required (1 to 64 characters), or seed= in --query");
  mergeQueryFlags(values, request);
  const format = choice(values, "format", [...GENERATE_FORMATS, ...DRIVE_FORMATS, ...TRACK_FORMATS], "json");
  const look = readLook(values, format, "svg", "csv");
  checkTrackFlags(values, format, request.track != null || request.handTrack != null);
  if (from !== undefined && values.track !== undefined)
    throw new UsageError("--from gives the whole loop; leave out --track");
  const track = from === undefined ? readTrack(values, request.params) : (request.track ?? null);
  if (track !== null && request.viaPoints !== null)
    throw new UsageError("--track draws its own via points (the format's rule for tracks); leave out --via");
  const seed = request.seed;
  const out = text(values, "out");
  if (format === "ros-map") {
    if (out === undefined || out === "-")
      throw new UsageError("--format ros-map writes two files: give --out NAME for NAME.png and NAME.yaml");
    return writeMap(
      track === null ? handLoop(request, look) : trackOf(request.params, seed, track),
      values,
      mapBase(out),
    );
  }
  const file = out === undefined || out === "-" ? null : new AtomicFile(out);
  try {
    const trackLoop: TrackLoop | null =
      track !== null ? trackOf(request.params, seed, track) : request.handTrack ? handLoop(request, look) : null;
    const generated = trackLoop ?? generateLoop({ ...request, look }, seed);
    let document: string | Uint8Array;
    if (isTrackFormat(format)) document = trackFiles(trackLoop!, format, values, "")[0].data;
    else if (isDriveFormat(format)) document = driveDocument(generated, format, values);
    else if (trackLoop !== null && format === "query")
      document = `${trackQuery(generated, trackLoop.track, retimeOfFlags(generated, values))}\n`;
    else document = formatLoop(generated, format, look, retimeOfFlags(generated, values));
    if (file === null) stdout.write(document);
    else {
      file.write(document);
      file.commit();
    }
  } catch (error) {
    file?.abandon();
    throw error;
  }
  return EXIT.ok;
}

/** The loop of a file's track whose via points were set by hand, with its track object (handTrack). */
function handLoop(request: ContourRequest, look: Look): TrackLoop {
  const generated = generateLoop({ ...request, track: null, look }, request.seed!);
  try {
    return handTrack(generated, request.handTrack!);
  } catch (error) {
    throw new UsageError(`--from: ${(error as Error).message}`);
  }
}

/** --format ros-map: NAME.png and NAME.yaml, both or neither (the YAML names the PNG beside it). */
function writeMap(generated: TrackLoop, values: Values, base: string): number {
  const files = trackFiles(generated, "ros-map", values, basename(base));
  const written = files.map((f) => new AtomicFile(`${base}${f.suffix}`));
  try {
    files.forEach((f, i) => written[i].write(f.data));
    for (const f of written) f.commit();
  } catch (error) {
    for (const f of written) f.abandon();
    throw error;
  }
  return EXIT.ok;
}
