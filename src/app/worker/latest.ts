// Latest wins, for requests to one worker: at most one request in flight and one waiting; a
// newer request replaces the waiting one, and the reply to any request but the newest is
// dropped. Pure bookkeeping (no worker, no timers), so that it can be tested on its own.

export interface Numbered<J> {
  readonly id: number;
  readonly job: J;
}

export class LatestWins<J> {
  private nextId = 1;
  private inFlight: Numbered<J> | null = null;
  private waiting: Numbered<J> | null = null;
  /** The request whose reply is wanted; 0 when none is. */
  private wanted = 0;

  /** The request whose reply is wanted (0 when none is). */
  get newestId(): number {
    return this.wanted;
  }

  /** Whether a reply is awaited. */
  get pending(): boolean {
    return this.wanted !== 0;
  }

  /** A new request: what to send now, or null when it waits for the one in flight. */
  submit(job: J): Numbered<J> | null {
    const next = { id: this.nextId++, job };
    this.wanted = next.id;
    if (this.inFlight !== null) {
      this.waiting = next;
      return null;
    }
    this.inFlight = next;
    return next;
  }

  /** No reply is wanted any more (the answer came from elsewhere): the waiting one is dropped. */
  cancel(): void {
    this.wanted = 0;
    this.waiting = null;
  }

  /** The reply to `id` came: whether to use it, its job, and what to send next. */
  settle(id: number): { accept: boolean; job: J | null; send: Numbered<J> | null } {
    const settled = this.inFlight;
    if (settled === null || id !== settled.id) return { accept: false, job: null, send: null };
    this.inFlight = null;
    const accept = id === this.wanted;
    if (accept) this.wanted = 0;
    const send = this.waiting;
    this.waiting = null;
    this.inFlight = send;
    return { accept, job: settled.job, send };
  }

  /** The worker is gone: the job still wanted (in flight or waiting), to run elsewhere, if any. */
  abandon(): J | null {
    const all = [this.inFlight, this.waiting];
    const job = all.find((r) => r !== null && r.id === this.wanted)?.job ?? null;
    this.inFlight = null;
    this.waiting = null;
    this.wanted = 0;
    return job;
  }
}
