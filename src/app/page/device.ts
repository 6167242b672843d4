// Words that match the device: a phone or tablet is driven by touch, and its help and hints say
// tap and double-tap where a desktop's say click and double-click (and leave out Shift and Alt,
// which a touch screen has not got). One question decides it: whether the main pointer is coarse.

/** Whether the main pointer is a finger (a touch screen), not a mouse or a pen. */
export function touchFirst(): boolean {
  return typeof matchMedia === "function" && matchMedia("(pointer: coarse)").matches;
}

/** The phrases that differ between a mouse and a finger. */
export interface DeviceWords {
  /** The toast when edit mode starts. */
  readonly editMode: string;
  /** The Edit folder's hint. */
  readonly editHint: string;
  /** The end of the one line that says what the app is. */
  readonly helpPointer: string;
}

const MOUSE: DeviceWords = {
  editMode: "Edit mode: drag a via point or its arrows; double-click the curve to add one",
  editHint:
    "Drag a via point, or the squares at the ends of its v and a arrows. Shift: straight; Alt: 0.001 steps. Double-click the curve to insert a point. Values: the via-point table under the plots.",
  helpPointer: "press ? for the keys and the mouse",
};

const TOUCH: DeviceWords = {
  editMode: "Edit mode: drag a via point or its arrows with a finger; double-tap the curve to add one",
  editHint:
    "Drag a via point, or the squares at the ends of its v and a arrows, with a finger. Double-tap the curve to insert a point. Values: the via-point table under the plots.",
  helpPointer: "tap ? for the gestures",
};

export function deviceWords(): DeviceWords {
  return touchFirst() ? TOUCH : MOUSE;
}
