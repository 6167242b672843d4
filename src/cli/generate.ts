// `quintic-loops generate`: one loop, as the app exports it, on stdout or in a file.

import { GENERATE_OPTIONS, choice, readFlags, text, wholeNumber, type Values } from "./args.ts";
import { readContour } from "./contour.ts";
import { EXIT, UsageError } from "./errors.ts";
import { GENERATE_FORMATS, formatLoop, generateLoop, type Look } from "./formats.ts";
import { GENERATE_HELP } from "./help.ts";
import { AtomicFile } from "./output.ts";

/** --plain and --even, each only with the format it changes. */
export function readLook(values: Values, format: string, svg: string, csv: string): Look {
  if (values.plain === true && format !== svg) throw new UsageError(`--plain goes with --format ${svg}`);
  if (values.even !== undefined && format !== csv) throw new UsageError(`--even goes with --format ${csv}`);
  return { plain: values.plain === true, even: wholeNumber(values, "even", 1, 1_000_000, 0) };
}

export function runGenerate(args: readonly string[], stdout: NodeJS.WritableStream = process.stdout): number {
  const values = readFlags("generate", args, GENERATE_OPTIONS);
  if (values.help === true) {
    stdout.write(GENERATE_HELP);
    return EXIT.ok;
  }
  const request = readContour(values, { seedFlag: true });
  if (request.seed === null)
    throw new UsageError("generate: --seed is required (1 to 64 characters), or seed= in --query");
  const format = choice(values, "format", GENERATE_FORMATS, "json");
  const look = readLook(values, format, "svg", "csv");
  const out = text(values, "out");
  const file = out === undefined || out === "-" ? null : new AtomicFile(out);
  try {
    const document = formatLoop(generateLoop({ ...request, look }, request.seed), format, look);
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
