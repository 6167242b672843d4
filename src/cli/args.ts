// The command line's flags, read by node:util's parseArgs (strict: an unknown flag, a missing
// value or a flag given twice is a usage error, in a sentence of ours). The contour flags are the
// share link's keys (docs/format.md).

import { parseArgs, type ParseArgsConfig } from "node:util";
import { LIMITS, PARAM_SPECS, describeRange } from "../core/index.ts";
import { nearestName } from "../core/internal.ts";
import { DRIVE_OPTIONS } from "./drive.ts";
import { quote, UsageError } from "./errors.ts";
import { TRACK_OPTIONS } from "./trackFormats.ts";

type Options = NonNullable<ParseArgsConfig["options"]>;

/** --n, --r, --T, --x0, --x1, --y0, --y1, --v, --a, --via, --seed and --query. */
export const CONTOUR_OPTIONS: Options = {
  ...Object.fromEntries(PARAM_SPECS.map((spec) => [spec.key, { type: "string" as const }])),
  via: { type: "string" },
  query: { type: "string" },
};

const COMMON: Options = {
  format: { type: "string", short: "f" },
  out: { type: "string", short: "o" },
  help: { type: "boolean", short: "h" },
};

const SVG_OPTIONS: Options = { plain: { type: "boolean" } };

export const GENERATE_OPTIONS: Options = {
  ...CONTOUR_OPTIONS,
  ...COMMON,
  ...SVG_OPTIONS,
  seed: { type: "string", short: "s" },
  even: { type: "string" },
  from: { type: "string" },
  comment: { type: "boolean" },
  ...DRIVE_OPTIONS,
  ...TRACK_OPTIONS,
};

export const BATCH_OPTIONS: Options = {
  ...CONTOUR_OPTIONS,
  ...COMMON,
  ...SVG_OPTIONS,
  count: { type: "string", short: "c" },
  "seed-prefix": { type: "string", short: "p" },
  start: { type: "string" },
  jobs: { type: "string", short: "j" },
  quiet: { type: "boolean", short: "q" },
  even: { type: "string" },
  seeds: { type: "string" },
  "skip-invalid": { type: "boolean" },
  labels: { type: "boolean" },
  "label-height": { type: "string" },
  margin: { type: "string" },
  gutter: { type: "string" },
  ...DRIVE_OPTIONS,
  ...TRACK_OPTIONS,
};

export type Values = Record<string, string | boolean | undefined>;

/** The flags of one command, or a UsageError in one line. */
export function readFlags(command: string, args: readonly string[], options: Options): Values {
  let parsed: ReturnType<typeof parseArgs>;
  try {
    parsed = parseArgs({ args: [...args], options, strict: true, allowPositionals: false, tokens: true });
  } catch (error) {
    throw new UsageError(`${command}: ${flagMessage(error, options)}`);
  }
  // parseArgs keeps the last of a repeated flag; a command line that says two things is refused.
  const seen = new Map<string, string>();
  for (const token of parsed.tokens ?? []) {
    if (token.kind !== "option") continue;
    const first = seen.get(token.name);
    if (first !== undefined) {
      const as = first === token.rawName ? "" : ` (as ${first} and ${token.rawName})`;
      throw new UsageError(`${command}: --${token.name} is given twice${as}; give each flag once`);
    }
    seen.set(token.name, token.rawName);
  }
  return parsed.values as Values;
}

/** What a flag's value may be, for "needs a value": the contour flags' ranges, the seed's length. */
function allowedValue(name: string): string | null {
  const spec = PARAM_SPECS.find((s) => s.key === name);
  if (spec !== undefined) return describeRange(spec);
  if (name === "seed") return `1 to ${LIMITS.maxSeedLength} characters`;
  if (name === "via") return "x,y,vx,vy,ax,ay;… (one tuple a via point)";
  if (name === "query") return "a share link or its query";
  return null;
}

/** Why a flag is unknown, with the flag most likely meant. */
function unknownFlag(flag: string, options: Options): string {
  const name = flag.replace(/^-+/, "");
  if (name === "seed" || name === "s") {
    if (Object.hasOwn(options, "seed-prefix"))
      return `unknown flag ${flag}: batch draws its seeds as P-0 … P-(N-1); set P with --seed-prefix (-p)`;
  }
  const long = Object.keys(options);
  const near = flag.startsWith("--") ? nearestName(name, long) : null;
  return near === null ? `unknown flag ${flag}` : `unknown flag ${flag}; did you mean --${near}?`;
}

/** parseArgs' error as a sentence of ours: the flag, and what to write instead. */
function flagMessage(error: unknown, options: Options): string {
  const code = (error as { code?: string }).code;
  const message = error instanceof Error ? error.message : String(error);
  const unknown = /^Unknown option '([^']+)'/.exec(message);
  if (code === "ERR_PARSE_ARGS_UNKNOWN_OPTION" && unknown !== null) return unknownFlag(unknown[1], options);
  const positional = /^Unexpected argument '([^']*)'/.exec(message);
  if (code === "ERR_PARSE_ARGS_UNEXPECTED_POSITIONAL" && positional !== null)
    return `unexpected argument ${JSON.stringify(positional[1])} (every value follows its flag)`;
  const ambiguous = /^Option '([^' ]+)[^']*' argument is ambiguous/.exec(message);
  if (ambiguous !== null) return `${ambiguous[1]} needs a value; write a negative one as ${ambiguous[1]}=-100`;
  const missing = /^Option '(?:-\w, )?(--[^' ]+) <value>' argument missing/.exec(message);
  if (missing !== null) {
    const allowed = allowedValue(missing[1].slice(2));
    return `${missing[1]} needs a value${allowed === null ? "" : ` (allowed: ${allowed})`}`;
  }
  const noValue = /^Option '(?:-\w, )?(--[^' ]+)' does not take an argument/.exec(message);
  if (noValue !== null) return `${noValue[1]} takes no value (it is on when given)`;
  return message.split(/\.\s/)[0].replace(/\.$/, "");
}

/** A flag's text, or undefined when it was not given. */
export function text(values: Values, name: string): string | undefined {
  const value = values[name];
  return typeof value === "string" ? value : undefined;
}

/**
 * A whole number flag within [min, max], or `fallback` when absent.
 * @throws UsageError naming the flag, the value and the allowed range
 */
export function wholeNumber(values: Values, name: string, min: number, max: number, fallback: number): number {
  const raw = text(values, name);
  if (raw === undefined) return fallback;
  const trimmed = raw.trim();
  const value = /^[+]?\d+$/.test(trimmed) ? Number(trimmed) : Number.NaN;
  if (!Number.isSafeInteger(value) || value < min || value > max) {
    throw new UsageError(`--${name} ${quote(raw)} is not allowed (allowed: a whole number from ${min} to ${max})`);
  }
  return value;
}

/** One of `allowed`, or `fallback` when absent. */
export function choice<T extends string>(values: Values, name: string, allowed: readonly T[], fallback: T): T {
  const raw = text(values, name);
  if (raw === undefined) return fallback;
  if (!(allowed as readonly string[]).includes(raw)) {
    throw new UsageError(`--${name} ${quote(raw)} is not allowed (allowed: ${allowed.join(", ")})`);
  }
  return raw as T;
}
