/**
 * For a lecture hall: presenter keys and "views only". 1–6 show one view
 * full size (the same key again, or Escape, goes back), space plays or
 * pauses the division morph, v shows the views alone (no bar, no panel), p
 * opens or closes the panel, f toggles full screen, ? shows the list. Arrow
 * keys step the tour (src/ui/panel/tour.ts). Keys are ignored while typing
 * in a field.
 */
import { effect, signal, type Signal } from '@preact/signals-core';
import { SPACES, type Space } from '../core/spaces';
import { h, typedIn } from './dom';

/** Full screen on or off (the f key, the Display menu). */
export function toggleFullscreen(root: HTMLElement): void {
  if (document.fullscreenElement) void document.exitFullscreen().catch(() => {});
  else void root.requestFullscreen?.().catch(() => {});
}

export interface PresenterActions {
  playMorph(): void;
  togglePanel(): void;
}

/**
 * "Views only": the bar and the panel go, the views take the whole window.
 * Returns the bar's button and the one that brings the bar back (in the
 * corner while the views are alone), and the state.
 */
export function createViewsOnly(root: HTMLElement): {
  enter: HTMLButtonElement;
  exit: HTMLButtonElement;
  on: Signal<boolean>;
} {
  const on = signal(false);
  const enter = h(
    'button',
    {
      type: 'button',
      class: 'views-only',
      'aria-keyshortcuts': 'v',
      title: 'Show the views alone: no bar, no panel (V; Esc to come back)',
    },
    '⤢ Views only',
  );
  const exit = h(
    'button',
    {
      type: 'button',
      class: 'views-only-exit',
      'aria-label': 'Show the bar and the panel again',
      'aria-keyshortcuts': 'v Escape',
      title: 'Show the bar and the panel again (V or Esc)',
    },
    '⤡',
  );
  enter.addEventListener('click', () => (on.value = true));
  exit.addEventListener('click', () => (on.value = false));
  effect(() => {
    root.classList.toggle('views-only', on.value);
    exit.hidden = !on.value;
  });
  return { enter, exit, on };
}

/** `focus` is the view shown full size (null: the views of the display); src/ui/display.ts lays it out. */
export function createPresenterKeys(
  root: HTMLElement,
  focus: Signal<Space | null>,
  viewsOnly: Signal<boolean>,
  act: PresenterActions,
): { help: HTMLElement; toggleHelp(): void } {
  // The list itself comes when it is first shown (src/ui/presenterHelp.ts): the first frame has no use for its text.
  const help = h(
    'div',
    { class: 'help', role: 'dialog', 'aria-modal': 'false', 'aria-labelledby': 'help-title', hidden: true },
    h('h2', { id: 'help-title' }, 'Keys'),
  );
  let filled = false;
  const toggleHelp = () => {
    help.hidden = !help.hidden;
    if (!help.hidden && !filled) {
      filled = true;
      void import('./presenterHelp').then((m) => m.fillHelp(help));
    }
  };
  const focusView = (space: Space | null) => (focus.value = space);
  window.addEventListener('keydown', (e) => {
    if (e.ctrlKey || e.metaKey || e.altKey) return;
    const t = typedIn(e);
    if (t.text || t.element?.tagName === 'BUTTON') return;
    if (/^[1-6]$/.test(e.key)) {
      const space = SPACES[Number(e.key) - 1]!;
      focusView(focus.peek() === space ? null : space);
    } else if (e.key === 'Escape' && (focus.peek() || !help.hidden || viewsOnly.peek())) {
      focusView(null);
      help.hidden = true;
      viewsOnly.value = false;
    } else if (e.key === ' ') {
      act.playMorph();
    } else if (e.key === 'v') {
      viewsOnly.value = !viewsOnly.peek();
    } else if (e.key === 'p') {
      act.togglePanel();
    } else if (e.key === 'f') {
      toggleFullscreen(root);
    } else if (e.key === '?') {
      toggleHelp();
    } else return;
    e.preventDefault();
  });
  return { help, toggleHelp };
}
