// The formats' facade: the files robots load, written from a loop or its retimed lap.

export {
  toCrazyflieCSV,
  CRAZYFLIE_HEADER,
  CRAZYFLIE_PIECES,
  type CrazyflieOptions,
  type CrazyflieExport,
} from "./crazyflie.ts";
export {
  toRetimedCrazyflieCSV,
  type RetimedCrazyflieOptions,
  type RetimedCrazyflieExport,
} from "./crazyflieRetimed.ts";
export { toRosPathYAML, toRosMultiDOFYAML, type RosOptions } from "./ros.ts";
export { toTumRaceline, TUM_HEADER } from "./tumRaceline.ts";
export { lapRows, type LapOptions, type LapRows, type Placement } from "./lap.ts";
