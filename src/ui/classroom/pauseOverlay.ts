/**
 * "Eyes on the teacher" on a student's page while the teacher has paused the
 * class: a sheet over the page that says so, and no input reaches the page
 * until the class goes on. While the teacher shows one student's scene, the
 * page is held the same way under a strip over the bar, so that the views show that
 * scene and nothing the student does changes it or is lost. The page under it is inert (no focus, no pointer,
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

/** Why the page is held: the class is paused, or the teacher shows one student's scene in its views. */
export type Hold = 'paused' | 'scene';

export interface PauseOverlay {
  /** Hold the page, for this reason, or let it go (null). */
  set(hold: Hold | null): void;
  held(): Hold | null;
}

/** The sheet's title and text, per reason: paused, a sheet over everything; a scene shown, a strip over the bar. */
const SAY: Record<Hold, [string, string]> = {
  paused: ['Eyes on the teacher', 'The teacher has paused the class. Your page goes on when the class does.'],
  scene: ['One student’s scene', 'shown by the teacher, without the name: yours comes back when the teacher is done.'],
};

/** The sheet for `page` (the app's root, made inert while held). */
export function createPauseOverlay(page: HTMLElement): PauseOverlay {
  let sheet: HTMLElement | null = null;
  let held: Hold | null = null;
  const stop = (e: Event) => {
    e.stopImmediatePropagation();
    // (The browser's own keys, a reload or a new tab, stay the student's; what the page would do with the rest is stopped above.)
    if (e.type !== 'keydown' && e.type !== 'keyup' && e.cancelable) e.preventDefault();
  };
  return {
    set(hold) {
      if (hold === held) return;
      if (held === null) {
        // (A menu open in the top layer would stay above the sheet: it closes, as a click outside it would close it.)
        for (const open of page.querySelectorAll<HTMLElement>(':popover-open')) open.hidePopover();
        page.inert = true;
        for (const type of INPUT) window.addEventListener(type, stop, { capture: true, passive: false });
      }
      sheet?.remove();
      sheet = null;
      held = hold;
      if (hold === null) {
        for (const type of INPUT) window.removeEventListener(type, stop, { capture: true });
        page.inert = false;
        return;
      }
      const [title, why] = SAY[hold];
      sheet = h(
        'div',
        {
          class: hold === 'paused' ? 'class-paused' : 'class-paused class-held-scene',
          role: 'dialog',
          'aria-modal': 'true',
          'aria-labelledby': 'class-paused-title',
          'aria-describedby': 'class-paused-why',
          tabindex: -1,
        },
        h('p', { class: 'class-paused-title', id: 'class-paused-title' }, title),
        h('p', { class: 'class-paused-why', id: 'class-paused-why' }, why),
      );
      document.body.append(sheet);
      sheet.focus();
    },
    held: () => held,
  };
}
