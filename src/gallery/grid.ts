// The gallery's tiles and the work behind them. Only tiles near the viewport (an
// IntersectionObserver) are computed and drawn, those in view first (a third observer); far
// ones (another observer, with a wider margin) give their bitmaps back. The work runs in short
// tasks (a few milliseconds of tiles, then yield), so scrolling and input never wait on a long
// task; loops too big for that go to module workers, with "computing…" on the tile.
//
// With cores to spare (4 or more), the first page is shared between the page and workers started
// at once: once a worker says it is ready, the page computes from the first tile on and the worker
// from the last tile back, until they meet; when the page has nothing else left it takes back
// what the worker has not answered yet, so a slow worker (cold, or its core busy) never holds
// the page up. Both run tileLine: a tile is the same pixels whoever computed it. The first page
// is painted once all its loops are there, in a few longer tasks, since each frame in between
// would rasterise and composite the page again for one more tile.

import type { ContourParams } from "../core/index.ts";
import type { Theme } from "../render/index.ts";
import type { TrackKeys } from "../core/internal.ts";
import { NoTrackError, tileLine } from "./loopLine.ts";
import { PAGE_SIZE, SeedList } from "./seeds.ts";
import { Tile } from "./tile.ts";
import type { TileReply, TileRequest, TileWorkerReady } from "./tileProtocol.ts";

/** Milliseconds of tile work per task: well under the 50 ms of a long task. */
const TASK_BUDGET_MS = 6;
/** The same for the first page, before anything can be scrolled or hovered: fewer, longer tasks. */
const FIRST_PAGE_BUDGET_MS = 30;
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
function estimatedMs(params: ContourParams, track: TrackKeys | null): number {
  // A track takes a few draws as a rule, but up to 1 000 for a seed that has none: a worker's.
  if (track !== null) return Infinity;
  return 0.045 * params.viaPointCount + 0.002 * params.randPointCount;
}

/**
 * Whether workers share the first page: only with cores to spare beside the page's and the
 * compositor's. On a 2-core machine, measured with bench/gallery.ts under load, sharing cost more
 * CPU than it saved (the worker's start-up and its own cold JIT) and the first page came no sooner.
 */
function sharesFirstPage(): boolean {
  return (navigator.hardwareConcurrency || 2) >= 4;
}

/** A tile with nothing to draw: it failed, or its seed has no valid track. */
function settled(tile: Tile): boolean {
  return tile.state === "failed" || tile.state === "no-track";
}

interface WorkerSlot {
  worker: Worker;
  busy: number;
  /** Its module has loaded: a worker still starting would only hold first-page tiles up. */
  ready: boolean;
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
  private readonly viewObserver: IntersectionObserver;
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
    private readonly track: TrackKeys | null = null,
  ) {
    this.seeds = new SeedList(from);
    this.heavy = estimatedMs(params, track) > MAIN_THREAD_MS;
    // A viewport's height ahead and behind: tiles are ready before they scroll in.
    this.observer = new IntersectionObserver((entries) => this.observed(entries), { rootMargin: "100% 0px" });
    // Bitmaps are given back only further out, so that scrolling to and fro does not redraw.
    this.farObserver = new IntersectionObserver((entries) => this.farAway(entries), { rootMargin: "300% 0px" });
    this.viewObserver = new IntersectionObserver((entries) => this.inView(entries));
    this.wake.port1.onmessage = () => this.pump();
  }

  /** Appends the next PAGE_SIZE tiles of the list. */
  addPage(): Tile[] {
    const seeds = this.seeds.slice(this.start + this.tiles.length, PAGE_SIZE);
    const added = seeds.map((seed) => new Tile(seed, this.params, this.host, this.track));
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
      this.viewObserver.observe(tile.item);
    }
    if (this.tiles.length === PAGE_SIZE) {
      for (const tile of added) this.firstPage.add(tile);
      // Started now, so that its start-up overlaps the page's first tiles.
      if (sharesFirstPage()) this.useWorker();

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
        if (!tile.painted && tile.state !== "failed" && tile.state !== "no-track") this.enqueue(tile);
      } else this.queue.delete(tile);
    }
    this.schedule();
  }

  private inView(entries: IntersectionObserverEntry[]): void {
    for (const entry of entries) {
      const tile = this.byItem.get(entry.target);
      if (tile !== undefined) tile.visible = entry.isIntersecting;
    }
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

  /** The queue, tiles in view first, each group in page order. */
  private ordered(): Tile[] {
    const queued = [...this.queue];
    return [...queued.filter((t) => t.visible), ...queued.filter((t) => !t.visible)];
  }

  /** Whether the page itself computes this tile's loop (else a worker does). */
  private onPage(tile: Tile): boolean {
    return !this.heavy && this.firstPage.has(tile);
  }

  /** Hands first-page tiles to free workers, from the end of the queue back. */
  private shareFirstPage(order: Tile[]): void {
    if (this.heavy || !sharesFirstPage() || this.workers === null || this.workers === undefined) return;
    if (!this.workers.some((w) => w.ready)) return;
    for (let k = order.length - 1; k >= 0 && this.workerFree(true); k--) {
      const tile = order[k];
      if (!this.onPage(tile) || tile.line !== null || tile.state !== "waiting" || !tile.near) continue;
      // The page is about to reach it: the last few stay with the page.
      if (k < 2) break;
      this.send(tile, true);
    }
  }

  private pump(): void {
    this.scheduled = false;
    const deadline = performance.now() + (this.firstPageMarked ? TASK_BUDGET_MS : FIRST_PAGE_BUDGET_MS);
    let outOfTime = false;
    const order = this.ordered();
    this.shareFirstPage(order);
    // First-page tiles a worker has.
    let lent = 0;
    for (const tile of order) {
      if (performance.now() > deadline) {
        outOfTime = true;
        break;
      }
      if (!tile.near) {
        this.queue.delete(tile);
        continue;
      }
      if (tile.line === null && tile.state === "computing" && this.onPage(tile)) {
        lent++;
        continue;
      }
      if (tile.line === null && !this.onPage(tile) && this.useWorker()) {
        if (tile.state === "computing") {
          this.queue.delete(tile); // its reply puts it back
          continue;
        }
        if (!this.workerFree()) continue;
        this.queue.delete(tile);
        this.send(tile);
        continue;
      }
      this.compute(tile);
    }
    // Nothing else left: the page takes the lent tiles back, front first, rather than wait on a
    // worker that may be slower than the page (it is still cold, or its core is busy). What the
    // worker then sends for them is dropped.
    if (!outOfTime && lent > 0) {
      for (const tile of order) {
        if (performance.now() > deadline) {
          outOfTime = true;
          break;
        }
        if (this.queue.has(tile) && tile.line === null && tile.state === "computing") this.compute(tile);
      }
    }
    // Otherwise what is left waits for the worker, whose reply schedules the next round.
    if (outOfTime || order.some((t) => this.queue.has(t) && t.line !== null && !this.holdPaint(t))) this.schedule();
  }

  /** Computes (unless done) and draws one tile on the page. */
  private compute(tile: Tile): void {
    try {
      if (tile.line === null) {
        tile.line = tileLine(this.params, tile.seed, tile.measure(), this.track);
        tile.by = "page";
      }
      if (this.holdPaint(tile)) return; // stays queued
      this.queue.delete(tile);
      tile.paint(tile.measure());
      this.drawn();
      performance.mark(TILE_MARK);
    } catch (error) {
      this.queue.delete(tile);
      const message = error instanceof Error ? error.message : String(error);
      tile.setState(error instanceof NoTrackError ? "no-track" : "failed", message);
      this.drawn();
    }
  }

  /** Whether to wait with this tile's paint: the first page is painted once all its loops are there. */
  private holdPaint(tile: Tile): boolean {
    // Heavy loops take seconds: each is drawn as it comes.
    if (this.heavy || this.firstPageMarked || !this.firstPage.has(tile)) return false;
    for (const t of this.firstPage) if (t.line === null && !settled(t) && t.near) return true;
    return false;
  }

  private drawn(): void {
    if (this.firstPageMarked) return;
    const first = this.tiles.slice(0, PAGE_SIZE);
    if (first.length === PAGE_SIZE && first.every((t) => t.painted || settled(t))) {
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
          const slot: WorkerSlot = { worker, busy: 0, ready: false };
          worker.addEventListener("message", (event: MessageEvent<TileReply | TileWorkerReady>) => {
            if ("ready" in event.data) {
              slot.ready = true;
              this.schedule();
            } else this.received(event.data);
          });
          worker.addEventListener("error", () => this.workerFailed());
          this.workers.push(slot);
        }
      } catch {
        for (const { worker } of this.workers ?? []) worker.terminate();
        this.workers = null;
      }
    }
    return this.workers !== null;
  }

  private workerFree(ready = false): boolean {
    return this.workers!.some((w) => w.busy < IN_FLIGHT_PER_WORKER && (w.ready || !ready));
  }

  private send(tile: Tile, ready = false): void {
    const id = this.nextId++;
    const slots = this.workers!.filter((w) => w.ready || !ready);
    const slot = slots.reduce((a, b) => (b.busy < a.busy ? b : a));
    slot.busy++;
    this.inFlight.set(id, { tile, slot });
    tile.setState("computing", this.heavy ? "computing…" : "");
    const request: TileRequest = {
      id,
      params: this.params,
      seed: tile.seed,
      viewport: tile.measure(),
      track: this.track,
    };
    slot.worker.postMessage(request);
  }

  private received(reply: TileReply): void {
    const sent = this.inFlight.get(reply.id);
    if (sent === undefined) return;
    this.inFlight.delete(reply.id);
    sent.slot.busy--;
    const tile = sent.tile;
    if (tile.line !== null) {
      // The page computed it meanwhile: the same line, already drawn or about to be.
    } else if (reply.ok) {
      tile.line = reply.line;
      tile.by = "worker";
      tile.setState("waiting");
      if (tile.near) this.queue.add(tile);
    } else {
      tile.setState(reply.noTrack ? "no-track" : "failed", reply.message);
      this.drawn();
    }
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
