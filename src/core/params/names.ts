// Option and parameter names, checked. The package has two vocabularies (viaPointCount and
// stepSize in code; n and T in links, the widget and the CLI), and in plain JavaScript a name
// from the wrong one, or a typo, would otherwise be ignored without a word and give the defaults:
// a wrong loop with no error. So every function that takes parameters or options refuses a key
// it does not know, naming it and the nearest one it does.

import { show } from "./show.ts";

/** What a message needs of a parameter (params.ts's ParamSpec has it; imported there, not here). */
interface ParamNames {
  readonly name: string;
  /** Its key in a link, the widget and the CLI. */
  readonly key: string;
  /** The original design's constant (VIA_POINT_COUNT, …). */
  readonly seedName: string;
}

/** Levenshtein distance between a and b, letters compared without case. */
function editDistance(a: string, b: string): number {
  const x = a.toLowerCase();
  const y = b.toLowerCase();
  let previous = Array.from({ length: y.length + 1 }, (_, j) => j);
  for (let i = 1; i <= x.length; i++) {
    const row = [i];
    for (let j = 1; j <= y.length; j++) {
      const substitution = previous[j - 1] + (x[i - 1] === y[j - 1] ? 0 : 1);
      row.push(Math.min(previous[j] + 1, row[j - 1] + 1, substitution));
    }
    previous = row;
  }
  return previous[y.length];
}

/**
 * The known name nearest to `key`, or null when none is near enough to be what was meant: at most
 * one edit in three letters (so "tolerence" finds tolerance, "cout" count, and "zzz" nothing).
 */
export function nearestName(key: string, known: readonly string[]): string | null {
  let best: string | null = null;
  let bestDistance = Infinity;
  for (const name of known) {
    const d = editDistance(key, name);
    if (d < bestDistance) {
      best = name;
      bestDistance = d;
    }
  }
  if (best === null) return null;
  return bestDistance <= Math.max(1, Math.floor(Math.max(key.length, best.length) / 3)) ? best : null;
}

/** A key as a message names it: bare when it is a plain name, else quoted (and cut short). */
function keyText(key: string): string {
  return /^[A-Za-z_$][\w$-]{0,39}$/.test(key) ? key : show(key);
}

/** The first own key of `value` that `known` does not hold, if any. */
function firstUnknown(value: object, known: readonly string[]): string | undefined {
  for (const key in value) {
    if (Object.prototype.hasOwnProperty.call(value, key) && !known.includes(key)) return key;
  }
  return undefined;
}

/**
 * Throws a TypeError when `options` has a key that is not one of `known`: "unknown option
 * tolerence; did you mean tolerance?", or the list of options when none is near.
 * @param name - what the object is called in messages, e.g. "options"
 */
export function checkOptionNames(options: object, known: readonly string[], name = "options"): void {
  if (Array.isArray(options)) throw new TypeError(`${name} must be an object of options, got an array`);
  const key = firstUnknown(options, known);
  if (key === undefined) return;
  const near = nearestName(key, known);
  const hint = near === null ? ` (${name}: ${known.join(", ")})` : `; did you mean ${near}?`;
  throw new TypeError(`unknown option ${keyText(key)} in ${name}${hint}`);
}

/** Keys people pass as parameters that are arguments of their own. */
const NOT_PARAMETERS: Readonly<Record<string, string>> = {
  seed: "the seed is an argument of its own: generate(params, seed)",
  viaPoints: "via points set by hand are an argument of their own: generate(params, seed, viaPoints)",
  via: "via points set by hand are an argument of their own: generate(params, seed, viaPoints)",
};

/**
 * Why `key` is not a parameter's name, naming the parameter it most likely means: a link's key
 * ("unknown parameter n; did you mean viaPointCount (n in a link)?"), the original design's
 * constant (VIA_POINT_COUNT), or a near spelling ("viaPointcount").
 */
export function unknownParamMessage(key: string, specs: readonly ParamNames[]): string {
  const names = specs.map((s) => s.name);
  const byKey = specs.find((s) => s.key === key);
  const bySeedName = specs.find((s) => s.seedName.toLowerCase() === key.toLowerCase());
  const near = nearestName(key, names);
  let hint: string;
  if (byKey !== undefined) hint = `; did you mean ${byKey.name} (${byKey.key} in a link)?`;
  else if (bySeedName !== undefined) hint = `; did you mean ${bySeedName.name} (the seed's ${bySeedName.seedName})?`;
  else if (near !== null) hint = `; did you mean ${near}?`;
  else if (Object.hasOwn(NOT_PARAMETERS, key)) hint = ` (${NOT_PARAMETERS[key]})`;
  else hint = ` (parameters: ${names.join(", ")})`;
  return `unknown parameter ${keyText(key)}${hint}`;
}

/** Throws a TypeError (unknownParamMessage's) when `params` has a key that is not a parameter's name. */
export function checkParamNames(params: object, specs: readonly ParamNames[]): void {
  const key = firstUnknown(
    params,
    specs.map((s) => s.name),
  );
  if (key !== undefined) throw new TypeError(unknownParamMessage(key, specs));
}
