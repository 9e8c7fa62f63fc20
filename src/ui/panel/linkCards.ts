import type { Stage } from '../../core/pipeline/spaces';

/**
 * Each stage card beside its view: hovering or focusing one marks the other
 * (Red Blob Games' way), so a student sees which picture a matrix makes.
 */
export function linkCardsToViews(
  cards: readonly HTMLElement[],
  viewOf: (stage: Stage) => HTMLElement | undefined,
): void {
  for (const card of cards) {
    const view = viewOf(card.dataset.stage as Stage);
    if (!view) continue;
    const on = (v: boolean) => () => {
      card.classList.toggle('linked', v);
      view.classList.toggle('linked', v);
    };
    for (const el of [card, view]) {
      el.addEventListener('pointerenter', on(true));
      el.addEventListener('pointerleave', on(false));
    }
  }
}
