/**
 * For a lecture hall: "views only" (the bar and the panel go) and full
 * screen. Their keys are in presenterKeys.ts.
 */
import { effect, signal, type Signal } from '@preact/signals-core';
import { h } from './dom';

/** Full screen on or off (the f key, the Display menu). */
export function toggleFullscreen(root: HTMLElement): void {
  if (document.fullscreenElement) void document.exitFullscreen().catch(() => {});
  else void root.requestFullscreen?.().catch(() => {});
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
