/**
 * The link as the page opens: the document it describes, and a notice of
 * what it could not set, that can be dismissed. Keeping the URL in step
 * with the document afterwards is linkHistory.ts.
 */
import type { Problem } from '../core/pipeline/validate';
import { createStore } from '../state/store';
import { applyLink, decodeQuery } from '../state/url';
import { h } from './dom';

/**
 * The document a URL describes: the defaults, with every valid parameter applied. `known` are the link's other
 * parameters (display, allow).
 */
export function documentFromUrl(search: string, known: readonly string[] = []) {
  const s = createStore();
  const problems = applyLink(s.setState, decodeQuery(search, known));
  return { doc: s.doc.value, problems };
}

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
