/**
 * The link as the page opens: a notice of what it could not set, that can be
 * dismissed (the document it describes is `documentFromUrl`, state/url.ts).
 * Keeping the URL in step with the document afterwards is linkHistory.ts.
 */
import type { Problem } from '../core/pipeline/validate';
import { h } from './dom';

export function notice(problems: Problem[]): HTMLElement {
  const box = h('div', { class: 'notice', role: 'status', hidden: problems.length === 0 });
  const close = h('button', { type: 'button', class: 'notice-close', 'aria-label': 'Dismiss this notice' }, '✕');
  close.addEventListener('click', () => (box.hidden = true));
  box.append(
    h(
      'div',
      { class: 'notice-head' },
      h('strong', {}, 'Some settings in this link could not be used; the defaults stand for them:'),
      close,
    ),
    h('ul', {}, ...problems.map((p) => h('li', { 'data-param': p.path }, p.message))),
  );
  return box;
}

/**
 * What the page says when what comes after its first frame could not load
 * (the network dropped, the server went away): the views and the bar work
 * on, the teaching panels and the API are missing, and a reload brings
 * them (the scene is kept in the link and in this browser).
 */
export function loadFailed(): HTMLElement {
  const reload = h('button', { type: 'button', class: 'notice-reload' }, 'Reload the page');
  reload.addEventListener('click', () => location.reload());
  return h(
    'div',
    { class: 'notice', role: 'alert' },
    h(
      'div',
      { class: 'notice-head' },
      h(
        'strong',
        {},
        'The teaching panels could not load (the network may have dropped). The views still work; ' +
          'reloading brings the panels back, with this scene.',
      ),
      reload,
    ),
  );
}
