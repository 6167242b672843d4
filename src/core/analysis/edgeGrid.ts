// A uniform grid over a closed polyline's edges, for finding the pairs of edges that come within
// reach of each other without testing all N² pairs. Cells are about one mean edge long (at most
// 4 cells a vertex); each edge is entered in the cells its tube (its reach around the chord)
// passes through, column by column, so that a long diagonal edge costs its length, not its box.
// Each pair sharing a cell is visited once. Expected cost O(N + pairs) when edges are spread
// out, as a flattened loop's are.

/** Cells of a uniform grid, the edges entered in each and each edge's cells (compressed rows). */
export class EdgeGrid {
  private x0 = 0;
  private y0 = 0;
  private size = 1;
  private columns = 1;
  private rows = 1;
  private start = new Int32Array(2);
  private items = new Int32Array(0);
  private cells = new Int32Array(64);
  private stamp = new Int32Array(0);
  private edgeStart = new Int32Array(1);
  private edgeCells = new Int32Array(0);
  /** Where edge k's entry is in each of its cells' items (parallel to edgeCells). */
  private edgePlace = new Int32Array(0);
  /** partnersOf's answer. */
  partners = new Int32Array(64);

  constructor(
    private readonly x: Float64Array,
    private readonly y: Float64Array,
    private readonly M: number,
    private readonly reach: Float64Array,
  ) {
    let minX = Infinity,
      minY = Infinity,
      maxX = -Infinity,
      maxY = -Infinity,
      total = 0,
      widest = 0;
    for (let k = 0; k < M; k++) {
      const k1 = k + 1 < M ? k + 1 : 0;
      minX = Math.min(minX, x[k]);
      maxX = Math.max(maxX, x[k]);
      minY = Math.min(minY, y[k]);
      maxY = Math.max(maxY, y[k]);
      const dx = x[k1] - x[k];
      const dy = y[k1] - y[k];
      total += Math.sqrt(dx * dx + dy * dy);
      widest = Math.max(widest, reach[k]);
    }
    const width = maxX - minX + 2 * widest;
    const height = maxY - minY + 2 * widest;
    // Cells about one mean edge long, but no more than 4 a vertex.
    let size = Math.max(total / M, Math.sqrt((width * height) / (4 * M)), 1e-300);
    while ((Math.floor(width / size) + 1) * (Math.floor(height / size) + 1) > 4 * M + 16) size *= 1.5;
    this.size = size;
    this.x0 = minX - widest;
    this.y0 = minY - widest;
    this.columns = Math.floor(width / size) + 1;
    this.rows = Math.floor(height / size) + 1;
    const cellCount = this.columns * this.rows;
    // Each edge's cells, found once and kept (compressed rows) for forEachPair.
    const edgeStart = new Int32Array(M + 1);
    let edgeCells = new Int32Array(4 * M + 16);
    const start = new Int32Array(cellCount + 1);
    let filled = 0;
    for (let k = 0; k < M; k++) {
      const found = this.cellsOf(k);
      if (filled + found > edgeCells.length) {
        const bigger = new Int32Array(2 * (filled + found));
        bigger.set(edgeCells);
        edgeCells = bigger;
      }
      for (let c = 0; c < found; c++) {
        const cell = this.cells[c];
        edgeCells[filled++] = cell;
        start[cell + 1]++;
      }
      edgeStart[k + 1] = filled;
    }
    for (let c = 0; c < cellCount; c++) start[c + 1] += start[c];
    const items = new Int32Array(start[cellCount]);
    const fill = start.slice(0, cellCount);
    // A cell's items are in ascending order: the edges above k in it are those after k's place.
    const edgePlace = new Int32Array(edgeStart[M]);
    for (let k = 0; k < M; k++) {
      for (let q = edgeStart[k]; q < edgeStart[k + 1]; q++) {
        const place = fill[edgeCells[q]]++;
        items[place] = k;
        edgePlace[q] = place;
      }
    }
    this.edgePlace = edgePlace;
    this.start = start;
    this.items = items;
    this.edgeStart = edgeStart;
    this.edgeCells = edgeCells;
    this.stamp = new Int32Array(M).fill(-1);
  }

  /** The cells edge k's tube (its reach around the chord) passes through, into this.cells; returns how many. */
  private cellsOf(k: number): number {
    const { x, y, M } = this;
    const k1 = k + 1 < M ? k + 1 : 0;
    let ax = x[k],
      ay = y[k],
      bx = x[k1],
      by = y[k1];
    if (ax > bx) {
      const tx = ax,
        ty = ay;
      ax = bx;
      ay = by;
      bx = tx;
      by = ty;
    }
    const h = this.size;
    // The reach, plus a margin for the rounding of the interpolation below.
    const r = this.reach[k] + 1e-9 * h;
    const c0 = Math.max(0, Math.floor((ax - r - this.x0) / h));
    const c1 = Math.min(this.columns - 1, Math.floor((bx + r - this.x0) / h));
    const dx = bx - ax;
    let found = 0;
    for (let c = c0; c <= c1; c++) {
      let xa = this.x0 + c * h - r;
      let xb = xa + h + 2 * r;
      xa = xa < ax ? ax : xa > bx ? bx : xa;
      xb = xb < ax ? ax : xb > bx ? bx : xb;
      const ya = dx > 0 ? ay + ((xa - ax) / dx) * (by - ay) : ay;
      const yb = dx > 0 ? ay + ((xb - ax) / dx) * (by - ay) : by;
      const r0 = Math.max(0, Math.floor((Math.min(ya, yb) - r - this.y0) / h));
      const r1 = Math.min(this.rows - 1, Math.floor((Math.max(ya, yb) + r - this.y0) / h));
      if (found + (r1 - r0 + 1) > this.cells.length) {
        const bigger = new Int32Array(2 * (found + r1 - r0 + 1));
        bigger.set(this.cells);
        this.cells = bigger;
      }
      for (let row = r0; row <= r1; row++) this.cells[found++] = row * this.columns + c;
    }
    return found;
  }

  /**
   * The edges b that share a cell with edge a, each once, into this.partners (returns how many):
   * all but a, when fresh is null those above a, otherwise those not fresh or above a. Called
   * for the edges a in ascending order, each once (after reset), it yields each pair of
   * forEachPair once, in the same order.
   */
  partnersOf(a: number, fresh: Uint8Array | null): number {
    if (fresh === null) return this.partnersAbove(a);
    const { start, items, stamp, edgeStart, edgeCells } = this;
    let partners = this.partners;
    let count = 0;
    for (let c = edgeStart[a]; c < edgeStart[a + 1]; c++) {
      const cell = edgeCells[c];
      const end = start[cell + 1];
      if (count + end - start[cell] > partners.length) {
        const bigger = new Int32Array(2 * (count + end - start[cell]));
        bigger.set(partners);
        partners = this.partners = bigger;
      }
      for (let q = start[cell]; q < end; q++) {
        const b = items[q];
        // A pair of two fresh edges is visited from its lower one only.
        if (b !== a && stamp[b] !== a && (fresh === null ? b > a : fresh[b] === 0 || b > a)) {
          stamp[b] = a;
          partners[count++] = b;
        }
      }
    }
    return count;
  }

  /** partnersOf(a, null): the edges above a, each after a's own place in its cells. */
  private partnersAbove(a: number): number {
    const { start, items, stamp, edgeStart, edgeCells, edgePlace } = this;
    let partners = this.partners;
    let count = 0;
    for (let c = edgeStart[a]; c < edgeStart[a + 1]; c++) {
      const end = start[edgeCells[c] + 1];
      const from = edgePlace[c] + 1;
      if (count + end - from > partners.length) {
        const bigger = new Int32Array(2 * (count + end - from));
        bigger.set(partners);
        partners = this.partners = bigger;
      }
      for (let q = from; q < end; q++) {
        const b = items[q];
        if (stamp[b] !== a) {
          stamp[b] = a;
          partners[count++] = b;
        }
      }
    }
    return count;
  }

  /** Forgets which pairs partnersOf has yielded, for another pass. */
  reset(): void {
    this.stamp.fill(-1);
  }

  /**
   * Calls visit(a, b) once for each pair a < b of edges that share a cell and of which one at
   * least is fresh (all, when fresh is null), until a visit returns true.
   */
  forEachPair(fresh: Uint8Array | null, visit: (a: number, b: number) => boolean): void {
    this.reset();
    for (let a = 0; a < this.M; a++) {
      if (fresh !== null && fresh[a] === 0) continue;
      const count = this.partnersOf(a, fresh);
      for (let q = 0; q < count; q++) {
        const b = this.partners[q];
        if (a < b ? visit(a, b) : visit(b, a)) return;
      }
    }
  }
}
