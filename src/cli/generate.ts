// `quintic-loops generate`: one loop, as the app exports it, on stdout or in a file.

import { readFileSync, statSync } from "node:fs";
import { fromFile, PARAM_SPECS, VIA_KEY } from "../core/index.ts";
import { GENERATE_OPTIONS, choice, readFlags, text, wholeNumber, type Values } from "./args.ts";
import { readContour, type ContourRequest } from "./contour.ts";
import { DRIVE_FORMATS, driveDocument, isDriveFormat } from "./drive.ts";
import { EXIT, UsageError } from "./errors.ts";
import { GENERATE_FORMATS, formatLoop, generateLoop, type Look } from "./formats.ts";
import { GENERATE_HELP } from "./help.ts";
import { AtomicFile } from "./output.ts";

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
  return { params: parsed.params, seed: parsed.seed, viaPoints: parsed.viaPoints, search: new URLSearchParams() };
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
  const format = choice(values, "format", [...GENERATE_FORMATS, ...DRIVE_FORMATS], "json");
  const look = readLook(values, format, "svg", "csv");
  const generatedOf = () => generateLoop({ ...request, look }, request.seed!);
  const out = text(values, "out");
  const file = out === undefined || out === "-" ? null : new AtomicFile(out);
  try {
    const document = isDriveFormat(format)
      ? driveDocument(generatedOf(), format, values)
      : formatLoop(generatedOf(), format, look);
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
