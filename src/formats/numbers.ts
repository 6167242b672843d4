// Numbers as each reader wants them: the shortest decimal that reads back to the same double
// (JavaScript's String), and for YAML a form YAML 1.1 readers (PyYAML, which `ros2 topic pub`
// uses) also take as a float: a "." in the mantissa and a signed exponent ("1.0e-07" style
// without the zero padding: "1.0e-7").

/** The shortest round-trip decimal; −0 is "-0". */
export function shortest(v: number): string {
  return Object.is(v, -0) ? "-0" : String(v);
}

/** A YAML float that YAML 1.1 and 1.2 readers both read back to the same double. */
export function yamlFloat(v: number): string {
  if (v !== v) return ".nan";
  if (v === Infinity) return ".inf";
  if (v === -Infinity) return "-.inf";
  const s = shortest(v);
  const e = s.indexOf("e");
  const mantissa = e === -1 ? s : s.slice(0, e);
  const m = mantissa.includes(".") ? mantissa : `${mantissa}.0`;
  if (e === -1) return m;
  const exponent = s.slice(e + 1);
  return `${m}e${exponent.startsWith("-") || exponent.startsWith("+") ? exponent : `+${exponent}`}`;
}

/** A ROS time (builtin_interfaces/Time or Duration) of t ≥ 0 seconds: whole seconds and nanoseconds. */
export function rosTime(t: number): { sec: number; nanosec: number } {
  let sec = Math.floor(t);
  let nanosec = Math.round((t - sec) * 1e9);
  if (nanosec >= 1e9) {
    sec += 1;
    nanosec -= 1e9;
  }
  return { sec, nanosec };
}
