/**
 * A menu of the bar: a button that opens a popover below it (the Popover
 * API: Escape or a click elsewhere closes it, and the top layer is not cut
 * off by the bar's edges). The popover is placed under its button each time
 * it opens. In it, the arrow keys move from control to control (Home and
 * End to the first and the last), Tab goes on from the button into it, and
 * ↓ on the button opens it at its first control (Enter or a click opens a
 * menu within a menu); Escape gives the focus back to the button.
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

/** The menu an element is in (the popover nearest above it). */
const menuOf = (el: HTMLElement) => el.parentElement?.closest('[popover]');

/** The controls of a menu the keys move between: shown, enabled, and not inside a menu of its own within it. */
function controlsOf(popover: HTMLElement): HTMLElement[] {
  return [
    ...popover.querySelectorAll<HTMLElement>('button, select, input:not([type="hidden"]), a[href], [tabindex="0"]'),
  ].filter((el) => !(el as HTMLButtonElement).disabled && el.getClientRects().length > 0 && menuOf(el) === popover);
}

const MOVES: Record<string, (i: number, n: number) => number> = {
  ArrowDown: (i, n) => (i + 1) % n,
  ArrowUp: (i, n) => (i <= 0 ? n - 1 : i - 1),
  Home: () => 0,
  End: (_i, n) => n - 1,
};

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
  button.addEventListener('keydown', (e) => {
    // (A menu's button within another menu, as Share is within a phone's More, is an item there: ↓ goes on to the next.)
    if (e.key !== 'ArrowDown' || e.altKey || e.ctrlKey || e.metaKey || menuOf(button)) return;
    e.preventDefault();
    // (Opened as a click opens it: by its invoker.)
    if (!popover.matches(':popover-open')) button.click();
    controlsOf(popover)[0]?.focus();
  });
  popover.addEventListener('keydown', (e) => {
    const target = e.target as HTMLElement;
    // (A control in a menu of its own within this one is that menu's.)
    if (e.altKey || e.ctrlKey || e.metaKey || (target !== popover && menuOf(target) !== popover)) return;
    if (e.key === 'Escape') {
      // (The popover closes itself; the focus comes back to where the menu was opened.)
      queueMicrotask(() => button.focus());
      return;
    }
    const move = MOVES[e.key];
    if (!move) return;
    // (A text field keeps Home and End.)
    if ((e.key === 'Home' || e.key === 'End') && target instanceof HTMLInputElement && target.type === 'text') return;
    const controls = controlsOf(popover);
    if (controls.length === 0) return;
    e.preventDefault();
    controls[move(controls.indexOf(target), controls.length)]!.focus();
  });
  return h('span', { class: 'menu-wrap' }, button, popover);
}
