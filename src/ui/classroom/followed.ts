/**
 * What a class follows: the text the teacher's page publishes (the scene, the
 * views shown, their layout, the stage and the matrices' order, the session,
 * whether every student must follow, whether the class is paused, the
 * question asked and the one answer shown, the tour's step) and
 * how a student's page reads and applies it. The theme and the panels stay
 * each device's own. Each part is checked as a link's or the API's would be:
 * what does not read is left as it is.
 */
import type { Signal } from '@preact/signals-core';
import type { Display } from '../../state/display';
import { patchDisplay } from '../../state/displayPatch';
import { getSession, setSession } from '../../state/session';
import { loadPartsSupport } from '../../state/partModels';
import { partsCheckReady } from '../../core/parts/parts';
import type { Store } from '../../state/store';
import { TOUR } from '../panel/tour';
import type { Question } from './classQuestion';
import type { Shown } from './shownAnswer';

/** What the class follows, as a student's page hears it (nothing in it is trusted). */
export type Followed = {
  doc?: unknown;
  view?: unknown;
  session?: unknown;
  locked?: unknown;
  paused?: unknown;
  question?: unknown;
  shown?: unknown;
  tour?: unknown;
};

/** The text the teacher's page publishes. */
export function followedText(
  store: Store,
  display: Display,
  extra: { locked: boolean; paused: boolean; question: Question | null; shown: Shown | null; tour: number | null },
): string {
  const { views, layout, stage, order } = display;
  return JSON.stringify({
    doc: store.doc.peek(),
    view: { views, layout, stage, order },
    session: getSession(store),
    ...extra,
  });
}

/** What the class follows, from its text (null: it does not read). */
export function parseFollowed(text: string | undefined): Followed | null {
  try {
    const s = JSON.parse(text ?? 'null') as unknown;
    return typeof s === 'object' && s !== null ? (s as Followed) : null;
  } catch {
    return null;
  }
}

/** The question asked, when it reads as one. */
export const questionOf = (q: unknown): Question | null =>
  typeof q === 'object' && q !== null && typeof (q as Question).id === 'string'
    ? { id: (q as Question).id, revealed: (q as Question).revealed === true }
    : null;

let followedCount = 0;

/** A student's page takes the scene, the views, the session and the tour's step (a whole number the tour has; anything else closes it). */
export function applyFollowed(
  store: Store,
  display: Signal<Display>,
  tour: Signal<number | null>,
  { doc, view, session, tour: step }: Followed,
): void {
  // (The teacher's scene may be one of parts, whose code and models come in a chunk of their own, loaded right after the
  // first frame: until it has come, the scene is taken once it has, unless the teacher's page has sent another meanwhile.)
  const mine = ++followedCount;
  if (!partsCheckReady()) void loadPartsSupport().then(() => mine === followedCount && store.setState(doc));
  else store.setState(doc);
  const d = patchDisplay(display.peek(), view);
  if (d.ok) display.value = d.display;
  setSession(store, session);
  tour.value = typeof step === 'number' && Number.isInteger(step) && step >= 0 && step < TOUR.length ? step : null;
}
