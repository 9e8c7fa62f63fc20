/**
 * A menu of the bar: a button that opens a popover below it (the Popover
 * API: Escape or a click elsewhere closes it, Tab goes from the button into
 * it, and the top layer is not cut off by the bar's edges). The popover is
 * placed under its button each time it opens.
 */
import { h } from '../dom';

/** Put a popover under (or, near the right edge, right-aligned under) the element it belongs to. */
export function placeUnder(popover: HTMLElement, anchor: HTMLElement): void {
  const r = anchor.getBoundingClientRect();
  const w = popover.offsetWidth;
  const left = Math.max(4, Math.min(r.left, document.documentElement.clientWidth - w - 4));
  popover.style.left = `${Math.round(left)}px`;
  popover.style.top = `${Math.round(r.bottom + 4)}px`;
}

export function menu(id: string, text: string, title: string, ...content: Node[]): HTMLElement {
  const button = h(
    'button',
    { type: 'button', class: 'menu-button', popovertarget: id, title, 'aria-haspopup': 'true' },
    text,
  );
  const popover = h('div', { id, popover: 'auto', class: 'menu', role: 'group', 'aria-label': title }, ...content);
  popover.addEventListener('toggle', (e) => {
    const open = (e as ToggleEvent).newState === 'open';
    button.setAttribute('aria-expanded', String(open));
    if (open) placeUnder(popover, button);
  });
  button.setAttribute('aria-expanded', 'false');
  return h('span', { class: 'menu-wrap' }, button, popover);
}
