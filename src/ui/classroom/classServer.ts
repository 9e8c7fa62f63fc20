/**
 * The classroom server, as the page asks it (server/classroom.mjs): whether
 * it served this page, and a new class. What it refuses is said in words.
 */
import type { Kept } from './classKept';

/**
 * The classroom server marks the page it serves (`<meta name="pipeline-classroom">`), so a static host is not asked
 * for what it has not got.
 */
export const serverHere = (): boolean => document.querySelector('meta[name="pipeline-classroom"]') !== null;

export const NO_SERVER = 'A live class needs the classroom server: run npm run classroom and open the page it prints.';

/** Why the server refused to start a class, in words (server/classroom.mjs, LIMITS). */
function refusal(res: Response): string {
  const wait = Number(res.headers.get('retry-after'));
  const later = Number.isFinite(wait) && wait > 0 ? ` Try again in ${wait} s.` : '';
  if (res.status === 429) return `this address has started as many classes as it may in a minute.${later}`;
  if (res.status === 503)
    return `the classroom server holds as many classes as it may, or cannot keep another now.${later}`;
  return `the classroom server answered ${res.status}.`;
}

/** A new class from the server (`POST /classroom/new`), or the sentence that says why there is none. */
export async function newClass(): Promise<Kept | string> {
  let res: Response;
  try {
    res = await fetch('/classroom/new', { method: 'POST' });
  } catch {
    return 'The class could not be started: the classroom server did not answer.';
  }
  if (!res.ok) return `The class could not be started: ${refusal(res)}`;
  try {
    return (await res.json()) as Kept;
  } catch {
    return 'The class could not be started: the classroom server’s answer did not read.';
  }
}
