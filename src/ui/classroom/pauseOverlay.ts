/**
 * "Eyes on the teacher" on a student's page while the teacher has paused the
 * class: a sheet over the page that says so, and no input reaches the page
 * until the class goes on. The page under it is inert (no focus, no pointer,
 * nothing a screen reader reads but the sheet), and the pointer, wheel,
 * touch and key events that still reach the window are stopped there, in
 * the capture phase before any of the page's own listeners. The scene still
 * follows the teacher underneath.
 */
import { h } from '../dom';

/** What the window hears of a person's input: each is stopped while paused. */
const INPUT = [
  'pointerdown',
  'pointermove',
  'pointerup',
  'mousedown',
  'mousemove',
  'mouseup',
  'click',
  'dblclick',
  'auxclick',
  'contextmenu',
  'wheel',
  'touchstart',
  'touchmove',
  'touchend',
  'keydown',
  'keyup',
  'keypress',
  'beforeinput',
  'input',
  'paste',
  'drop',
] as const;

export interface PauseOverlay {
  set(paused: boolean): void;
  paused(): boolean;
}

/** The sheet for `page` (the app's root, made inert while paused). */
export function createPauseOverlay(page: HTMLElement): PauseOverlay {
  let sheet: HTMLElement | null = null;
  const stop = (e: Event) => {
    e.stopImmediatePropagation();
    // (The browser's own keys, a reload or a new tab, stay the student's; what the page would do with the rest is stopped above.)
    if (e.type !== 'keydown' && e.type !== 'keyup' && e.cancelable) e.preventDefault();
  };
  return {
    set(on) {
      if (on === (sheet !== null)) return;
      if (on) {
        sheet = h(
          'div',
          {
            class: 'class-paused',
            role: 'dialog',
            'aria-modal': 'true',
            'aria-labelledby': 'class-paused-title',
            tabindex: -1,
          },
          h('p', { class: 'class-paused-title', id: 'class-paused-title' }, 'Eyes on the teacher'),
          h(
            'p',
            { class: 'class-paused-why' },
            'The teacher has paused the class. Your page goes on when the class does.',
          ),
        );
        page.inert = true;
        document.body.append(sheet);
        sheet.focus();
        for (const type of INPUT) window.addEventListener(type, stop, { capture: true, passive: false });
      } else {
        for (const type of INPUT) window.removeEventListener(type, stop, { capture: true });
        page.inert = false;
        sheet?.remove();
        sheet = null;
      }
    },
    paused: () => sheet !== null,
  };
}
