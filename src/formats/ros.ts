// ROS 2 messages as YAML, for `ros2 topic pub <topic> <type> "$(cat file.yaml)"`, RViz and
// launch files: a nav_msgs/msg/Path (a PoseStamped a row: the point, its heading as a yaw
// quaternion, its time as the stamp) and a trajectory_msgs/msg/MultiDOFJointTrajectory (one
// joint: a Transform, a Twist of velocity and a Twist of acceleration a point, time_from_start).
// Of the loop's own timing or its retimed lap (lap.ts). Floats are written so that YAML 1.1
// (PyYAML, which ros2 topic uses) and YAML 1.2 readers both read them as floats, back to the
// same double. The heading at a stall (speed 0) is the previous row's.

import type { Contour } from "../core/index.ts";
import { heading, unwrapNear, yawQuaternion } from "./angles.ts";
import { lapRows, type LapOptions, type LapRows } from "./lap.ts";
import { rosTime, yamlFloat as f } from "./numbers.ts";

/** A ROS YAML file's options: the lap's, the frame and the height. */
export interface RosOptions extends LapOptions {
  /** header.frame_id (default "map"). */
  frameId?: string;
  /** z of every point (default 0). */
  height?: number;
  /** MultiDOFJointTrajectory's joint name (default "base_link"). */
  jointName?: string;
}

/** The headings of the rows, unwrapped along the lap (a stall keeps the previous one). */
export function rowHeadings(rows: LapRows): Float64Array {
  const out = new Float64Array(rows.count);
  let last = 0;
  for (let k = 0; k < rows.count; k++) {
    if (rows.vx[k] !== 0 || rows.vy[k] !== 0) last = unwrapNear(heading(rows.vx[k], rows.vy[k]), last);
    out[k] = last;
  }
  return out;
}

function stamp(t: number, indent: string): string {
  const { sec, nanosec } = rosTime(t);
  return `${indent}sec: ${sec}\n${indent}nanosec: ${nanosec}`;
}

function checkRos(o: RosOptions) {
  const frameId = o.frameId ?? "map";
  if (typeof frameId !== "string" || frameId === "")
    throw new TypeError(`frameId must be a non-empty string, got ${JSON.stringify(o.frameId)}`);
  const height = o.height ?? 0;
  if (typeof height !== "number" || !Number.isFinite(height))
    throw new TypeError(`height must be a finite number, got ${String(o.height)}`);
  const joint = o.jointName ?? "base_link";
  if (typeof joint !== "string" || joint === "")
    throw new TypeError(`jointName must be a non-empty string, got ${JSON.stringify(o.jointName)}`);
  return { frameId: JSON.stringify(frameId), height, joint: JSON.stringify(joint) };
}

/**
 * The lap as a nav_msgs/msg/Path in YAML: header, then one PoseStamped a row (stamp = the row's
 * time, position, yaw quaternion of the heading).
 *
 * @param contour - the contour
 * @param options - count, by, limits (retimed) or duration (own timing), scale, origin, frameId, height
 * @returns the YAML document
 * @throws TypeError or RangeError naming the value and what is allowed
 */
export function toRosPathYAML(contour: Contour, options: RosOptions): string {
  const rows = lapRows(contour, options);
  const { frameId, height } = checkRos(options);
  const psi = rowHeadings(rows);
  const out = ["header:", "  stamp:", stamp(0, "    "), `  frame_id: ${frameId}`, "poses:"];
  for (let k = 0; k < rows.count; k++) {
    const o = yawQuaternion(psi[k]);
    out.push(
      "  - header:",
      "      stamp:",
      stamp(rows.t[k], "        "),
      `      frame_id: ${frameId}`,
      "    pose:",
      `      position: {x: ${f(rows.x[k])}, y: ${f(rows.y[k])}, z: ${f(height)}}`,
      `      orientation: {x: ${f(o.x)}, y: ${f(o.y)}, z: ${f(o.z)}, w: ${f(o.w)}}`,
    );
  }
  return `${out.join("\n")}\n`;
}

/**
 * The lap as a trajectory_msgs/msg/MultiDOFJointTrajectory in YAML: one joint; a point a row
 * with its transform (position, yaw quaternion), velocity (linear; angular z = dψ/dt = κ·v),
 * acceleration (linear; angular z = d²ψ/dt² in the own timing, 0 for a retimed lap, whose
 * tables hold no dκ/ds) and time_from_start.
 *
 * @param contour - the contour
 * @param options - as toRosPathYAML, and jointName
 * @returns the YAML document
 * @throws TypeError or RangeError naming the value and what is allowed
 */
export function toRosMultiDOFYAML(contour: Contour, options: RosOptions): string {
  const rows = lapRows(contour, options);
  const { frameId, height, joint } = checkRos(options);
  const psi = rowHeadings(rows);
  const out = ["header:", "  stamp:", stamp(0, "    "), `  frame_id: ${frameId}`, `joint_names: [${joint}]`, "points:"];
  const zero = f(0);
  for (let k = 0; k < rows.count; k++) {
    const o = yawQuaternion(psi[k]);
    const yawAcc = rows.yawAcceleration === null ? 0 : rows.yawAcceleration[k];
    out.push(
      "  - transforms:",
      `      - translation: {x: ${f(rows.x[k])}, y: ${f(rows.y[k])}, z: ${f(height)}}`,
      `        rotation: {x: ${f(o.x)}, y: ${f(o.y)}, z: ${f(o.z)}, w: ${f(o.w)}}`,
      "    velocities:",
      `      - linear: {x: ${f(rows.vx[k])}, y: ${f(rows.vy[k])}, z: ${zero}}`,
      `        angular: {x: ${zero}, y: ${zero}, z: ${f(rows.yawRate[k])}}`,
      "    accelerations:",
      `      - linear: {x: ${f(rows.ax[k])}, y: ${f(rows.ay[k])}, z: ${zero}}`,
      `        angular: {x: ${zero}, y: ${zero}, z: ${f(yawAcc)}}`,
      "    time_from_start:",
      stamp(rows.t[k], "      "),
    );
  }
  return `${out.join("\n")}\n`;
}
