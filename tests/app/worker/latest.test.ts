// The generator worker's bookkeeping: one request in flight, the newest waiting, stale replies dropped.

import { describe, expect, it } from "vitest";
import { LatestWins } from "../../../src/app/worker/latest.ts";

describe("LatestWins", () => {
  it("sends at once when idle, and takes the reply", () => {
    const latest = new LatestWins<string>();
    const a = latest.submit("a")!;
    expect(latest.pending).toBe(true);
    expect(latest.settle(a.id)).toEqual({ accept: true, job: "a", send: null });
    expect(latest.pending).toBe(false);
  });

  it("while busy, a newer request replaces the waiting one; the stale reply is dropped", () => {
    const latest = new LatestWins<string>();
    const a = latest.submit("a")!;
    expect(latest.submit("b")).toBeNull();
    expect(latest.submit("c")).toBeNull();
    const first = latest.settle(a.id);
    expect(first.accept).toBe(false);
    expect(first.send?.job).toBe("c");
    expect(latest.pending).toBe(true);
    expect(latest.settle(first.send!.id)).toMatchObject({ accept: true, job: "c", send: null });
    expect(latest.settle(a.id).accept).toBe(false); // a repeated or unknown reply
  });

  it("cancel drops what is wanted; abandon hands back the wanted job", () => {
    const latest = new LatestWins<string>();
    const a = latest.submit("a")!;
    latest.cancel();
    expect(latest.pending).toBe(false);
    expect(latest.settle(a.id).accept).toBe(false);
    latest.submit("b");
    latest.submit("c");
    expect(latest.abandon()).toBe("c");
    expect(latest.pending).toBe(false);
    expect(latest.submit("d")).not.toBeNull();
  });
});
