/**
 * A phone's bar: up to 600 px wide the bar keeps the model, its Open… and
 * the panel's button, and the other controls (the conventions, the tour,
 * undo, redo and reset, the Display and Share menus) move, in their order,
 * into one "More" menu at its end; they come back when the window widens.
 * Nothing lies past the bar's edge, and each control keeps its name, its
 * keys and its listeners (the same elements move).
 */
import { PHONE } from '../display';
import { menu } from './menu';

/** The More menu (hidden on a wider bar) for `items`, which stay where they are in the bar until the window is narrow. */
export function createMoreMenu(items: readonly HTMLElement[]): HTMLElement {
  const wrap = menu('more-menu', 'More ▾', 'More: the conventions, the tour, undo, the display, sharing');
  wrap.classList.add('more-wrap');
  const popover = wrap.querySelector<HTMLElement>('.menu')!;
  popover.classList.add('more-menu');
  /** Where each item stands in the bar, to go back to. */
  const places = items.map(() => document.createComment('a control of the bar, in More on a phone'));
  // (style.css shows More at the same width.)
  const narrow = matchMedia(PHONE);
  const follow = () => {
    // Before the bar's elements are in the page, there is nothing to move yet.
    if (!items.every((el) => el.parentNode)) return;
    if (narrow.matches) {
      items.forEach((el, i) => {
        if (!places[i]!.parentNode) el.before(places[i]!);
        popover.append(el);
      });
    } else {
      if (popover.matches(':popover-open')) popover.hidePopover();
      items.forEach((el, i) => {
        places[i]!.after(el);
      });
    }
  };
  narrow.addEventListener('change', follow);
  queueMicrotask(follow);
  return wrap;
}
