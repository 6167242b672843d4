// The gallery's tiles and the work behind them. Only tiles near the viewport (an
// IntersectionObserver) are computed and drawn; far ones (another observer, with a wider
// margin) give their bitmaps back. The work runs
// in short tasks (a few milliseconds of tiles, then yield), so scrolling and input never wait
// on a long task; loops too big for that go to a module worker, with "computing…" on the tile.

import type { ContourParams } from "../core/index.ts";
import type { Theme } from "../render/index.ts";
import { tileLine } from "./loopLine.ts";
import { PAGE_SIZE, SeedList } from "./seeds.ts";
import { Tile } from "./tile.ts";
import type { TileReply, TileRequest } from "./tileProtocol.ts";

/** Milliseconds of tile work per task: well under the 50 ms of a long task. */
const TASK_BUDGET_MS = 6;
/** A loop whose estimated cost is above this goes to the worker. */
const MAIN_THREAD_MS = 4;
/** Requests in a worker at once: one computing, one waiting, so it never idles. */
const IN_FLIGHT_PER_WORKER = 2;
/** Workers for large loops: one core is left to the page. */
const MAX_WORKERS = 3;
/** The first page is drawn: the benchmark's mark (navigation start to the 24th tile). */
export const FIRST_PAGE_MARK = "gallery:first-page";
/** Each tile drawn. */
export const TILE_MARK = "gallery:tile";

/** Rough cost of generating one loop, from measurements: about 45 µs per via point. */
function estimatedMs(params: ContourParams): number {
  return 0.045 * params.viaPointCount + 0.002 * params.randPointCount;
}

interface WorkerSlot {
  worker: Worker;
  busy: number;
}

export interface GalleryHost {
  theme(): Theme;
  animate(): boolean;
}

export class Gallery {
  readonly tiles: Tile[] = [];
  private readonly byItem = new Map<Element, Tile>();
  private readonly queue = new Set<Tile>();
  /** Computed on the page unless heavy: a worker's start-up would delay the first view. */
  private readonly firstPage = new Set<Tile>();
  private readonly observer: IntersectionObserver;
  private readonly farObserver: IntersectionObserver;
  private readonly heavy: boolean;
  private workers: WorkerSlot[] | null | undefined;
  private readonly inFlight = new Map<number, { tile: Tile; slot: WorkerSlot }>();
  private nextId = 1;
  private scheduled = false;
  private readonly wake = new MessageChannel();
  private firstPageMarked = false;
  private readonly seeds: SeedList;

  constructor(
    private readonly list: HTMLUListElement,
    private readonly params: ContourParams,
    from: string,
    private readonly start: number,
    private readonly host: GalleryHost,
  ) {
    this.seeds = new SeedList(from);
    this.heavy = estimatedMs(params) > MAIN_THREAD_MS;
    // A viewport's height ahead and behind: tiles are ready before they scroll in.
    this.observer = new IntersectionObserver((entries) => this.observed(entries), { rootMargin: "100% 0px" });
    // Bitmaps are given back only further out, so that scrolling to and fro does not redraw.
    this.farObserver = new IntersectionObserver((entries) => this.farAway(entries), { rootMargin: "300% 0px" });
    this.wake.port1.onmessage = () => this.pump();
  }

  /** Appends the next PAGE_SIZE tiles of the list. */
  addPage(): Tile[] {
    const seeds = this.seeds.slice(this.start + this.tiles.length, PAGE_SIZE);
    const added = seeds.map((seed) => new Tile(seed, this.params, this.host));
    const fragment = document.createDocumentFragment();
    for (const tile of added) {
      fragment.append(tile.item);
      this.byItem.set(tile.item, tile);
      this.tiles.push(tile);
    }
    this.list.append(fragment);
    for (const tile of added) {
      this.observer.observe(tile.item);
      this.farObserver.observe(tile.item);
    }
    if (this.tiles.length === PAGE_SIZE) {
      for (const tile of added) this.firstPage.add(tile);
      // The first page is where the eye is: start on it now rather than after the first layout
      // (the observer's first report), which drops from the queue whatever is off-screen after all.
      for (const tile of added) {
        tile.near = true;
        this.enqueue(tile);
      }
      this.schedule();
    }
    return added;
  }

  /** Draws every near tile again (theme or size changed); far ones will when they come near. */
  repaintAll(): void {
    for (const tile of this.tiles) {
      if (!tile.painted) continue;
      tile.painted = false;
      if (tile.near) this.queue.add(tile);
      else tile.release();
    }
    this.schedule();
  }

  /** Stops every tracing point (reduced motion switched on). */
  stopTraces(): void {
    for (const tile of this.tiles) tile.stopTrace();
  }

  private observed(entries: IntersectionObserverEntry[]): void {
    for (const entry of entries) {
      const tile = this.byItem.get(entry.target);
      if (tile === undefined) continue;
      tile.near = entry.isIntersecting;
      if (tile.near) {
        if (!tile.painted && tile.state !== "failed") this.enqueue(tile);
      } else this.queue.delete(tile);
    }
    this.schedule();
  }

  private farAway(entries: IntersectionObserverEntry[]): void {
    for (const entry of entries) {
      const tile = this.byItem.get(entry.target);
      if (tile === undefined || entry.isIntersecting) continue;
      tile.release();
      if (tile.state === "drawn") tile.setState("waiting");
    }
  }

  private enqueue(tile: Tile): void {
    this.queue.add(tile);
    // A large loop waits its turn for the worker: the tile says so rather than stay blank.
    if (this.heavy && tile.line === null && tile.state === "waiting") tile.setState("waiting", "computing…");
  }

  private schedule(): void {
    if (this.scheduled || this.queue.size === 0) return;
    this.scheduled = true;
    // A message, not setTimeout: nested timeouts are clamped to 4 ms, and there may be 240 tiles.
    this.wake.port2.postMessage(null);
  }

  private pump(): void {
    this.scheduled = false;
    const deadline = performance.now() + TASK_BUDGET_MS;
    let outOfTime = false;
    for (const tile of this.queue) {
      if (performance.now() > deadline) {
        outOfTime = true;
        break;
      }
      if (!tile.near) {
        this.queue.delete(tile);
        continue;
      }
      if (tile.line === null && (this.heavy || !this.firstPage.has(tile)) && this.useWorker()) {
        if (tile.state === "computing") {
          this.queue.delete(tile); // its reply puts it back
          continue;
        }
        if (!this.workerFree()) continue;
        this.queue.delete(tile);
        this.send(tile);
        continue;
      }
      this.queue.delete(tile);
      try {
        const viewport = tile.measure();
        if (tile.line === null) tile.line = tileLine(this.params, tile.seed, viewport);
        tile.paint(viewport);
        this.drawn();
        performance.mark(TILE_MARK);
      } catch (error) {
        tile.setState("failed", error instanceof Error ? error.message : String(error));
      }
    }
    // Otherwise what is left waits for the worker, whose reply schedules the next round.
    if (outOfTime) this.schedule();
  }

  private drawn(): void {
    if (this.firstPageMarked) return;
    const first = this.tiles.slice(0, PAGE_SIZE);
    if (first.length === PAGE_SIZE && first.every((t) => t.painted)) {
      this.firstPageMarked = true;
      performance.mark(FIRST_PAGE_MARK);
      this.list.dataset.firstPage = "drawn";
    }
  }

  /** The workers, started on first need; false when none can run (the page computes instead). */
  private useWorker(): boolean {
    if (this.workers === undefined) {
      try {
        const count = Math.max(1, Math.min(MAX_WORKERS, (navigator.hardwareConcurrency || 2) - 1));
        this.workers = [];
        for (let k = 0; k < count; k++) {
          const worker = new Worker(new URL("./tile.worker.ts", import.meta.url), { type: "module" });
          worker.addEventListener("message", (event: MessageEvent<TileReply>) => this.received(event.data));
          worker.addEventListener("error", () => this.workerFailed());
          this.workers.push({ worker, busy: 0 });
        }
      } catch {
        for (const { worker } of this.workers ?? []) worker.terminate();
        this.workers = null;
      }
    }
    return this.workers !== null;
  }

  private workerFree(): boolean {
    return this.workers!.some((w) => w.busy < IN_FLIGHT_PER_WORKER);
  }

  private send(tile: Tile): void {
    const id = this.nextId++;
    const slot = this.workers!.reduce((a, b) => (b.busy < a.busy ? b : a));
    slot.busy++;
    this.inFlight.set(id, { tile, slot });
    tile.setState("computing", this.heavy ? "computing…" : "");
    const request: TileRequest = { id, params: this.params, seed: tile.seed, viewport: tile.measure() };
    slot.worker.postMessage(request);
  }

  private received(reply: TileReply): void {
    const sent = this.inFlight.get(reply.id);
    if (sent === undefined) return;
    this.inFlight.delete(reply.id);
    sent.slot.busy--;
    const tile = sent.tile;
    if (reply.ok) {
      tile.line = reply.line;
      tile.setState("waiting");
      if (tile.near) this.queue.add(tile);
    } else tile.setState("failed", reply.message);
    this.schedule();
  }

  /** No worker after all (e.g. a policy forbids it): the page computes what was sent. */
  private workerFailed(): void {
    for (const { worker } of this.workers ?? []) worker.terminate();
    this.workers = null;
    for (const { tile } of this.inFlight.values()) {
      tile.setState("waiting");
      if (tile.near) this.queue.add(tile);
    }
    this.inFlight.clear();
    this.schedule();
  }
}
