// A uniform bucket grid for near-linear neighbour queries (vertex merging, crossing and T-junction search).
// Items are integer ids; a segment is filed in every cell its padded footprint touches.

export class SpatialGrid {
  readonly cells = new Map<number, number[]>();
  private readonly ox: number;
  private readonly oy: number;
  private readonly inv: number;
  private readonly nx: number;
  private readonly ny: number;

  /** Covers [minX, maxX] × [minY, maxY] with square cells of side `cell` (clamped to a sane cell count). */
  constructor(minX: number, minY: number, maxX: number, maxY: number, cell: number) {
    const w = Math.max(maxX - minX, 0);
    const h = Math.max(maxY - minY, 0);
    // At most ~4M cells per axis product: keys stay exact and memory bounded even for a tiny cell.
    const minCell = Math.max(w, h) / 2048;
    const c = Math.max(cell, minCell, 1e-300);
    this.ox = minX;
    this.oy = minY;
    this.inv = 1 / c;
    this.nx = Math.max(1, Math.floor(w * this.inv) + 1);
    this.ny = Math.max(1, Math.floor(h * this.inv) + 1);
  }

  private col(x: number): number {
    const i = Math.floor((x - this.ox) * this.inv);
    return i < 0 ? 0 : i >= this.nx ? this.nx - 1 : i;
  }

  private row(y: number): number {
    const j = Math.floor((y - this.oy) * this.inv);
    return j < 0 ? 0 : j >= this.ny ? this.ny - 1 : j;
  }

  private add(key: number, id: number): void {
    const list = this.cells.get(key);
    if (list) list.push(id);
    else this.cells.set(key, [id]);
  }

  insertPoint(id: number, x: number, y: number): void {
    this.add(this.row(y) * this.nx + this.col(x), id);
  }

  /** Calls `fn` with the items of every cell overlapping the square of half-side r around (x, y). */
  forEachNear(x: number, y: number, r: number, fn: (id: number) => void): void {
    const i0 = this.col(x - r);
    const i1 = this.col(x + r);
    const j0 = this.row(y - r);
    const j1 = this.row(y + r);
    for (let j = j0; j <= j1; j++) {
      for (let i = i0; i <= i1; i++) {
        const list = this.cells.get(j * this.nx + i);
        if (list) for (let k = 0; k < list.length; k++) fn(list[k]);
      }
    }
  }

  /** Keys of the cells touched by segment ab widened by `pad`, column by column (exact, no bbox blow-up). */
  forEachSegmentCell(ax: number, ay: number, bx: number, by: number, pad: number, fn: (key: number) => void): void {
    const x0 = Math.min(ax, bx);
    const x1 = Math.max(ax, bx);
    const i0 = this.col(x0 - pad);
    const i1 = this.col(x1 + pad);
    const dx = bx - ax;
    const slope = dx !== 0 ? (by - ay) / dx : 0;
    const cell = 1 / this.inv;
    for (let i = i0; i <= i1; i++) {
      let yLo: number;
      let yHi: number;
      if (i0 === i1 || dx === 0) {
        yLo = Math.min(ay, by);
        yHi = Math.max(ay, by);
      } else {
        // The part of the segment whose x lies in this column (widened by pad), as a y-interval.
        const cx0 = Math.max(x0, this.ox + i * cell - pad);
        const cx1 = Math.min(x1, this.ox + (i + 1) * cell + pad);
        const ya = ay + (cx0 - ax) * slope;
        const yb = ay + (cx1 - ax) * slope;
        yLo = Math.min(ya, yb);
        yHi = Math.max(ya, yb);
      }
      const j0 = this.row(yLo - pad);
      const j1 = this.row(yHi + pad);
      for (let j = j0; j <= j1; j++) fn(j * this.nx + i);
    }
  }

  /**
   * Visits the cells of the row holding y, from the column holding x rightwards; `visit` gets each cell's items
   * (maybe none) and the cell's right edge, and returns true to stop.
   */
  forEachRightward(x: number, y: number, visit: (items: readonly number[] | undefined, right: number) => boolean): void {
    const j = this.row(y);
    const cell = 1 / this.inv;
    for (let i = this.col(x); i < this.nx; i++) {
      // The last column reaches to infinity: items beyond the box are clamped into it.
      const right = i === this.nx - 1 ? Infinity : this.ox + (i + 1) * cell;
      if (visit(this.cells.get(j * this.nx + i), right)) return;
    }
  }

  insertSegment(id: number, ax: number, ay: number, bx: number, by: number, pad: number): void {
    this.forEachSegmentCell(ax, ay, bx, by, pad, (key) => this.add(key, id));
  }
}

/** A cell size that gives about `perCell` items per cell for `count` items spread over the box. */
export function cellSizeFor(minX: number, minY: number, maxX: number, maxY: number, count: number, perCell = 2): number {
  const w = maxX - minX;
  const h = maxY - minY;
  const area = Math.max(w * h, Math.max(w, h) ** 2 * 1e-4, 1e-300);
  return Math.sqrt((area * perCell) / Math.max(count, 1));
}
