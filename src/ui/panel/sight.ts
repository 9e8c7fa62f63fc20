/**
 * Cards that know whether they are in sight. An IntersectionObserver on the
 * card (the viewport, and 200 px around it) answers its panel effects
 * (buildWithSight): a card scrolled away, or in a closed panel, updates in
 * a task after the views' frame, so an edit's picture does not wait for it.
 * Until the observer has looked, a card counts as in sight.
 */
import { buildWithSight } from '../../state/deferred';

export function cardWithSight<T extends Element>(build: () => T): T {
  let inSight = true;
  const card = buildWithSight(() => inSight, build);
  if (typeof IntersectionObserver === 'function')
    new IntersectionObserver(
      (entries) => {
        inSight = entries[entries.length - 1]!.isIntersecting;
      },
      { rootMargin: '200px' },
    ).observe(card);
  return card;
}
