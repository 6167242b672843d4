// The app's document store: snapshots, commands, history.

export { DocumentStore, movesTheLoop, type Change, type ChangeCause, type Listener } from "./store.ts";
export { applyCommand, type Command } from "./commands.ts";
export { makeDocument, sameContour, sameDocument, sameLimits, type LoopDocument, type Outcome } from "./document.ts";
export { History } from "./history.ts";
export { randomViaPoint, viaPointsOf } from "./viaEdits.ts";
export { rememberTrackDraw, trackViaPoints } from "./trackEdits.ts";
