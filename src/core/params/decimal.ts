// The decimal grammar of docs/format.md's URL keys (no hex, no "Infinity", no blanks), shared by the
// parameter keys and the `via` key.

// `\d+(?:\.\d*)?`, not the same language's `\d+\.?\d*`: that form backtracks quadratically on a
// long run of digits that fails at its end (100 000 digits took 30 s).
const DECIMAL = /^[+-]?(?:\d+(?:\.\d*)?|\.\d+)(?:[eE][+-]?\d+)?$/;

/** Whether `text`, exactly as it is (no blanks around it), is a number in the grammar. */
export function isDecimal(text: string): boolean {
  return DECIMAL.test(text);
}
