// Undo/redo as a list of states with a cursor: push() records the state an action ended in (dropping any redo
// entries past the cursor: a new action after undo starts a new branch), undo()/redo() move the cursor and
// return the state to restore. Pure and generic: app/ui/undo.ts fills it with the app's snapshots.
export class History<T> {
  private readonly entries: T[] = [];
  private cursor = -1;

  /** `limit`: the most entries kept (the oldest go first); at least 2 (a state and one to undo to). */
  constructor(readonly limit = 100) {
    if (!Number.isInteger(limit) || limit < 2) throw new Error(`history limit must be an integer ≥ 2, got ${String(limit)}`);
  }

  /** Forgets everything; `initial` (when given) becomes the one state there is, with nothing to undo. */
  clear(initial?: T): void {
    this.entries.length = 0;
    this.cursor = -1;
    if (initial !== undefined) this.push(initial);
  }

  /** Records a new current state; entries that could have been redone are dropped. */
  push(state: T): void {
    this.entries.length = this.cursor + 1;
    this.entries.push(state);
    if (this.entries.length > this.limit) this.entries.shift();
    this.cursor = this.entries.length - 1;
  }

  /** The current state (null when empty). */
  get current(): T | null {
    return this.cursor >= 0 ? this.entries[this.cursor] : null;
  }

  get canUndo(): boolean {
    return this.cursor > 0;
  }

  get canRedo(): boolean {
    return this.cursor < this.entries.length - 1;
  }

  /** Steps back; returns the state to restore, or null when there is nothing to undo. */
  undo(): T | null {
    if (!this.canUndo) return null;
    this.cursor--;
    return this.entries[this.cursor];
  }

  /** Steps forward again; returns the state to restore, or null when there is nothing to redo. */
  redo(): T | null {
    if (!this.canRedo) return null;
    this.cursor++;
    return this.entries[this.cursor];
  }

  /** Entries held and the cursor's index (for stats and tests). */
  get size(): number {
    return this.entries.length;
  }
  get index(): number {
    return this.cursor;
  }
}
