/**
 * Deep merge of a patch into a document. Only keys the document already has
 * are taken (so `__proto__`, `constructor` and typos cannot slip in); lists
 * and nulls replace whole values. Returns the merged copy and the unknown keys.
 */
import type { Problem } from '../core/pipeline/validate';

/** An object of fields as JSON has them: not a list, not null, not an instance of a class. */
export const isPlainObject = (x: unknown): x is Record<string, unknown> =>
  typeof x === 'object' &&
  x !== null &&
  !Array.isArray(x) &&
  (Object.getPrototypeOf(x) === Object.prototype || Object.getPrototypeOf(x) === null);

export function mergePatch<T>(base: T, patch: unknown, path = ''): { value: T; problems: Problem[] } {
  const problems: Problem[] = [];
  const value = mergeInto(base, patch, path, problems) as T;
  return { value, problems };
}

function mergeInto(base: unknown, patch: unknown, path: string, problems: Problem[]): unknown {
  if (!isPlainObject(patch) || !isPlainObject(base)) return cloneData(patch);
  const out: Record<string, unknown> = { ...base };
  for (const key of Object.keys(patch)) {
    const p = path ? `${path}.${key}` : key;
    if (!Object.hasOwn(base, key)) {
      problems.push({ path: p, message: `${p} is not a field of the state.` });
      continue;
    }
    out[key] = mergeInto(base[key], patch[key], p, problems);
  }
  return out;
}

/**
 * A copy of plain data (numbers, strings, booleans, null, arrays, plain objects); other values are kept as they are
 * for the schema to reject.
 */
function cloneData(x: unknown): unknown {
  if (Array.isArray(x)) return x.map(cloneData);
  if (isPlainObject(x)) {
    const out: Record<string, unknown> = {};
    for (const k of Object.keys(x)) if (k !== '__proto__') out[k] = cloneData(x[k]);
    return out;
  }
  return x;
}
