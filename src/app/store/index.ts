// The app's document store: snapshots, commands, history.

export { DocumentStore, movesTheLoop, type Change, type ChangeCause, type Listener } from "./store.ts";
export { applyCommand, type Command, type Outcome } from "./document.ts";
export { makeDocument, sameDocument, type LoopDocument } from "./snapshot.ts";
export { History } from "./history.ts";
export { VIA_FIELDS, VIA_VALUE_LIMIT, checkViaPoint, randomViaPoint, viaPointsOf, type ViaField } from "./viaEdits.ts";
