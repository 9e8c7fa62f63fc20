/**
 * What this browser keeps of a live class, so that a reload takes it up
 * again: the class a tab drives (sessionStorage, and localStorage so that
 * another tab may drive it too), and the class a student joined (its id, the
 * name given to the teacher, the student's own key; sessionStorage). A frame
 * of another site may have no storage: the class then lasts as long as the page.
 */

const KEPT = 'pipeline.class';
/** The class this browser drives, kept beyond the tab (localStorage): another tab, or one opened again, may drive it too. */
const DRIVEN = 'pipeline.class.driven';
/** A student's class (its id, the name given to the teacher, and the student's own key), kept in the tab so that a reload rejoins it. */
const JOINED = 'pipeline.class.joined';

/** A class as the server made it: its id, its code, and the secret that drives it. */
export interface Kept {
  id: string;
  code: string;
  teacherToken: string;
}

/** A student's class. */
export interface Joined {
  id: string;
  name: string;
  key: string;
}

/** Storage written where it may be. */
const stored = (write: () => void) => {
  try {
    write();
  } catch {
    // (no storage here)
  }
};

/** The class kept in the tab (`tab`) or in the browser; null when there is none, or storage is refused. */
export const keptIn = (where: 'tab' | 'browser'): Kept | null => {
  try {
    const k = JSON.parse(
      (where === 'tab' ? sessionStorage.getItem(KEPT) : localStorage.getItem(DRIVEN)) ?? 'null',
    ) as Partial<Kept> | null;
    return k && typeof k.id === 'string' && typeof k.code === 'string' && typeof k.teacherToken === 'string'
      ? (k as Kept)
      : null;
  } catch {
    return null;
  }
};
/** The class this tab drives. */
export const kept = (): Kept | null => keptIn('tab');
/** This tab drives the class (another tab of the browser may too). */
export const keep = (c: Kept) =>
  stored(() => {
    sessionStorage.setItem(KEPT, JSON.stringify(c));
    localStorage.setItem(DRIVEN, JSON.stringify(c));
  });
/** This tab drives a class the browser kept. */
export const keepInTab = (c: Kept) => stored(() => sessionStorage.setItem(KEPT, JSON.stringify(c)));
/** The class has ended (or the server no longer has it): no tab drives it. */
export const forgetKept = () =>
  stored(() => {
    if (keptIn('browser')?.id === kept()?.id) localStorage.removeItem(DRIVEN);
    sessionStorage.removeItem(KEPT);
  });

/** The class this tab joined as a student, or null. */
export function joinedClass(): Joined | null {
  try {
    const j = JSON.parse(sessionStorage.getItem(JOINED) ?? 'null') as {
      id?: unknown;
      name?: unknown;
      key?: unknown;
    } | null;
    return j && typeof j.id === 'string' && /^[\w-]{22}$/.test(j.id)
      ? { id: j.id, name: typeof j.name === 'string' ? j.name : '', key: typeof j.key === 'string' ? j.key : '' }
      : null;
  } catch {
    return null;
  }
}
export const keepJoinedClass = (j: Joined) => stored(() => sessionStorage.setItem(JOINED, JSON.stringify(j)));
export const forgetJoined = () => stored(() => sessionStorage.removeItem(JOINED));

/** A student's own key: 22 characters (128 random bits, base64url). */
export const newKey = () =>
  btoa(String.fromCharCode(...crypto.getRandomValues(new Uint8Array(16))))
    .replace(/\+/g, '-')
    .replace(/\//g, '_')
    .slice(0, 22);
