// The app's document store: snapshots, commands, history.

export { DocumentStore, type Change, type ChangeCause, type Listener } from "./store.ts";
export { applyCommand, makeDocument, sameDocument, type Command, type LoopDocument, type Outcome } from "./document.ts";
export { History } from "./history.ts";
