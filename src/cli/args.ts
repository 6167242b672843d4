// The command line's flags, read by node:util's parseArgs (strict: an unknown flag or a missing
// value is a usage error). The contour flags are the share link's keys (SPEC.md).

import { parseArgs, type ParseArgsConfig } from "node:util";
import { PARAM_SPECS } from "../core/index.ts";
import { quote, UsageError } from "./errors.ts";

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
};

export const BATCH_OPTIONS: Options = {
  ...CONTOUR_OPTIONS,
  ...COMMON,
  ...SVG_OPTIONS,
  count: { type: "string", short: "c" },
  "seed-prefix": { type: "string", short: "p" },
  jobs: { type: "string", short: "j" },
  quiet: { type: "boolean", short: "q" },
  even: { type: "string" },
};

export type Values = Record<string, string | boolean | undefined>;

/** The flags of one command, or a UsageError in one line. */
export function readFlags(command: string, args: readonly string[], options: Options): Values {
  try {
    const { values } = parseArgs({ args: [...args], options, strict: true, allowPositionals: false });
    return values as Values;
  } catch (error) {
    throw new UsageError(`${command}: ${flagMessage(error)}`);
  }
}

/** parseArgs' message, cut to its first sentence and with a hint for negative numbers. */
function flagMessage(error: unknown): string {
  const code = (error as { code?: string }).code;
  const message = error instanceof Error ? error.message : String(error);
  const unknown = /^Unknown option '([^']+)'/.exec(message);
  if (code === "ERR_PARSE_ARGS_UNKNOWN_OPTION" && unknown !== null) return `unknown flag ${unknown[1]}`;
  const positional = /^Unexpected argument '([^']*)'/.exec(message);
  if (code === "ERR_PARSE_ARGS_UNEXPECTED_POSITIONAL" && positional !== null)
    return `unexpected argument ${JSON.stringify(positional[1])} (every value follows its flag)`;
  const ambiguous = /^Option '([^' ]+)[^']*' argument is ambiguous/.exec(message);
  if (ambiguous !== null) return `${ambiguous[1]} needs a value; write a negative one as ${ambiguous[1]}=-100`;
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
