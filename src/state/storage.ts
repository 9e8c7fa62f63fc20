/**
 * The last scene, kept in localStorage and restored when a page opens
 * without a scene in its link. What is stored is the link's own query, so it
 * is versioned and read by the same code, parameter by parameter: a corrupt
 * or old entry is ignored (with a notice), never a crash.
 */
import { MAX_SHADER_BYTES } from '../core/shader/source';
export const STORAGE_KEY = 'pipeline-visualizer:scene';

/** The longest stored query read back: a shader of 16 kB, each byte written as %XX at worst, and the rest of the scene. */
const MAX_STORED = 3 * MAX_SHADER_BYTES + 4096;

export interface Storage {
  getItem(key: string): string | null;
  setItem(key: string, value: string): void;
  removeItem(key: string): void;
}

/** The stored query (null when nothing usable is stored), and whether something was stored that is not one. */
export function loadStoredQuery(storage: Storage | null): { query: string | null; unreadable: boolean } {
  try {
    const s = storage?.getItem(STORAGE_KEY) ?? null;
    if (s === null) return { query: null, unreadable: false };
    const ok = s.startsWith('?') && s.length <= MAX_STORED;
    return { query: ok ? s : null, unreadable: !ok };
  } catch {
    return { query: null, unreadable: false };
  }
}

export function storeQuery(storage: Storage | null, query: string): void {
  try {
    storage?.setItem(STORAGE_KEY, query);
  } catch {
    // Full or forbidden (private mode): the scene still works, it is just not kept.
  }
}
