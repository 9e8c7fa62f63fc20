/**
 * Undo history of document snapshots. An edit is one step; a drag or a
 * slider move previews many states and becomes one step when it ends.
 */
export interface History<T> {
  /** Record that `before` was replaced by a committed edit. */
  push(before: T): void;
  /** The state to go back to from `current`, or null. */
  undo(current: T): T | null;
  /** The state to go forward to from `current`, or null. */
  redo(current: T): T | null;
  readonly canUndo: boolean;
  readonly canRedo: boolean;
  clear(): void;
}

export function createHistory<T>(limit = 200): History<T> {
  const past: T[] = [];
  const future: T[] = [];
  return {
    push(before) {
      past.push(before);
      if (past.length > limit) past.shift();
      future.length = 0;
    },
    undo(current) {
      const prev = past.pop();
      if (prev === undefined) return null;
      future.push(current);
      return prev;
    },
    redo(current) {
      const next = future.pop();
      if (next === undefined) return null;
      past.push(current);
      return next;
    },
    get canUndo() {
      return past.length > 0;
    },
    get canRedo() {
      return future.length > 0;
    },
    clear() {
      past.length = 0;
      future.length = 0;
    },
  };
}
