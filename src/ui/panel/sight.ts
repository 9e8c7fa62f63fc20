/**
 * Cards that know whether they are in sight. An IntersectionObserver on the
 * card (the viewport, and 200 px around it; a card in the panel's scrolling
 * body is clipped by it, so there only what shows counts) answers its panel
 * effects (buildWithSight): a card scrolled away, or in a closed panel,
 * updates in a task after the views' frame, so an edit's picture does not
 * wait for it. Until the observer has looked, a card counts as in sight.
 * Some cards are also filled only once they are needed (cardFilledLater).
 */
import { untracked } from '@preact/signals-core';
import { buildWithSight, whenIdle } from '../../state/deferred';

/** How far around the viewport (px) a card counts as in sight. */
const MARGIN_PX = 200;

/** Watch `card`'s sight; `seen` hears each answer. Gives what the card's effects ask. */
function watchSight(card: Element, seen: (inSight: boolean) => void = () => {}): () => boolean {
  let inSight = true;
  if (typeof IntersectionObserver === 'function')
    new IntersectionObserver(
      (entries) => {
        inSight = entries[entries.length - 1]!.isIntersecting;
        seen(inSight);
      },
      { rootMargin: `${MARGIN_PX}px` },
    ).observe(card);
  return () => inSight;
}

/** The card `build` makes, its effects following its sight. */
export function cardWithSight<T extends Element>(build: () => T): T {
  let inSight: () => boolean = () => true;
  const card = buildWithSight(() => inSight(), build);
  inSight = watchSight(card);
  return card;
}

/** The cards still to be filled (cardFilledLater), with what fills each. */
const unfilled = new Map<Element, () => void>();

/**
 * The page is idle this long (ms) at most before a card out of sight is
 * filled; without requestIdleCallback (Safari), the cards are filled this
 * long after they are made.
 */
const FILL_IDLE_MS = 1500;
const FILL_FALLBACK_MS = 200;

/**
 * A card whose content is made only when it is needed: `shell` (the card's
 * element, with what names it) is put in place at once, with aria-busy, and
 * `fill(shell)` adds the rest, once, whichever comes first:
 * - it is in sight when its panel is put in place (fillCardsInSight);
 * - it comes in sight (the observer that also answers its effects), or a
 *   scroll brings it near (fillCardsInSight's observer);
 * - something asks for it (fillNow: a tour's step, a stage chosen), or the
 *   shell is a closed `<details>` and is opened (by a script, before it is
 *   seen);
 * - the page is idle (then the rest, one per task: fillTheRest).
 * A panel's cards below the fold then cost the first frames nothing.
 */
export function cardFilledLater<T extends HTMLElement>(shell: T, fill: (shell: T) => void): T {
  const inSight = watchSight(shell, (seen) => {
    if (seen) fillNow(shell);
  });
  shell.setAttribute('aria-busy', 'true');
  // (A shell made open hears a toggle for that too, after a task: only a closed one listens.)
  if (shell instanceof HTMLDetailsElement && !shell.open) shell.addEventListener('toggle', () => fillNow(shell));
  unfilled.set(shell, () => {
    unfilled.delete(shell);
    // (Made inside whatever effect asked for it, its own reads must not become that effect's.)
    untracked(() => buildWithSight(inSight, () => fill(shell)));
    shell.removeAttribute('aria-busy');
  });
  if (unfilled.size === 1) whenIdle(fillTheRest, FILL_IDLE_MS, FILL_FALLBACK_MS);
  return shell;
}

/**
 * Fill the cards still to be filled, one per task in the page's order, so
 * that no task grows long and a key or a click between two is answered;
 * once begun (when the page is first idle), not waiting for idle again: on
 * a busy machine each wait would be the idle's whole timeout.
 */
function fillTheRest(): void {
  const next = unfilled.keys().next();
  if (next.done) return;
  fillNow(next.value);
  if (unfilled.size > 0) setTimeout(fillTheRest, 0);
}

/** Fill `card` now if it is one still to be filled (cardFilledLater). */
export function fillNow(card: Element): void {
  unfilled.get(card)?.();
}

/**
 * Fill the cards still to be filled that lie in sight: inside `root` (a
 * scrolling panel's body) and the viewport. Called when the cards are put in
 * place, before the frame that would paint them: it lays the page out once,
 * so that what the frame shows is whole. The rest are filled as a scroll (or
 * a resize) brings them within MARGIN_PX of `root`'s visible part, a little
 * before they are seen; those near it from the start are the first the idle
 * tasks fill, being first in the page. (The cards' own observers cannot tell
 * nearness: `root` clips them.)
 */
export function fillCardsInSight(root: Element): void {
  if (unfilled.size === 0) return;
  const r = root.getBoundingClientRect();
  const top = Math.max(r.top, 0);
  const bottom = Math.min(r.bottom, innerHeight);
  const left = Math.max(r.left, 0);
  const right = Math.min(r.right, innerWidth);
  // In the page's order, each looked at once those before it are filled: a filled card pushes the next away.
  for (const card of [...unfilled.keys()]) {
    const c = card.getBoundingClientRect();
    if (c.width > 0 && c.bottom > top && c.top < bottom && c.right > left && c.left < right) fillNow(card);
  }
  if (unfilled.size === 0 || typeof IntersectionObserver !== 'function') return;
  let first = true;
  const near = new IntersectionObserver(
    (entries) => {
      if (!first) for (const e of entries) if (e.isIntersecting) fillNow(e.target);
      first = false;
      if (unfilled.size === 0) near.disconnect();
    },
    { root, rootMargin: `${MARGIN_PX}px` },
  );
  for (const card of unfilled.keys()) if (root.contains(card)) near.observe(card);
}
