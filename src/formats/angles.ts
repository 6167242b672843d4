// Headings as angles, the one place the formats use atan2, sin and cos: correct to rounding,
// not bit-identical across engines (the core's numbers are; these are computed from them).

/** The heading atan2(vy, vx) of a direction, in (−π, π]: 0 along +x, turning left positive. */
export function heading(dx: number, dy: number): number {
  return Math.atan2(dy, dx);
}

/** The quaternion (x, y, z, w) of a rotation by yaw about +z: (0, 0, sin(yaw/2), cos(yaw/2)). */
export function yawQuaternion(yaw: number): { x: number; y: number; z: number; w: number } {
  return { x: 0, y: 0, z: Math.sin(0.5 * yaw), w: Math.cos(0.5 * yaw) };
}

/** The angle a − 2πk nearest to `near` (to unwrap a heading along a lap). */
export function unwrapNear(a: number, near: number): number {
  const turns = Math.round((near - a) / (2 * Math.PI));
  return a + turns * 2 * Math.PI;
}

/**
 * TUMFTM's heading convention (trajectory_planning_helpers' calc_head_curv_an and
 * normalize_psi): psi = atan2(dy, dx) − π/2, zero pointing north (+y), in [−π, π).
 */
export function tumHeading(dx: number, dy: number): number {
  let psi = Math.atan2(dy, dx) - 0.5 * Math.PI;
  if (psi >= Math.PI) psi -= 2 * Math.PI;
  else if (psi < -Math.PI) psi += 2 * Math.PI;
  return psi;
}
