/**
 * The link: the URL follows the document (a new history entry for each step,
 * replaced while a gesture goes on, so Back steps through edits), Back and
 * Forward restore it, "Copy link" copies it, and what a link could not set
 * is listed in a notice that can be dismissed.
 */
import type { Problem } from '../core/validate';
import { createStore, type Store } from '../state/store';
import { applyLink, decodeQuery, encodeQuery } from '../state/url';
import { h, setText } from './dom';

/** The document a URL describes: the defaults, with every valid parameter applied. */
export function documentFromUrl(search: string) {
  const s = createStore();
  const problems = applyLink(s.setState, decodeQuery(search));
  return { doc: s.doc.value, problems };
}

export function notice(problems: Problem[]): HTMLElement {
  const box = h('div', { class: 'notice', role: 'status', hidden: problems.length === 0 });
  const close = h('button', { type: 'button', class: 'notice-close', 'aria-label': 'Dismiss this notice' }, '✕');
  close.addEventListener('click', () => (box.hidden = true));
  box.append(
    h('div', { class: 'notice-head' }, h('strong', {}, 'Some settings in this link could not be used; the defaults stand for them:'), close),
    h('ul', {}, ...problems.map((p) => h('li', { 'data-param': p.path }, p.message))),
  );
  return box;
}

/** Keep the URL and the document in step; returns the "Copy link" control. */
export function linkUrl(store: Store): HTMLElement {
  let restoring = false;
  const write = (kind: 'push' | 'replace') => {
    if (restoring) return;
    const url = `${location.pathname}${encodeQuery(store.doc.peek())}${location.hash}`;
    if (url === `${location.pathname}${location.search}${location.hash}`) return;
    if (kind === 'push') history.pushState(null, '', url);
    else history.replaceState(null, '', url);
  };
  store.onStep(write);
  window.addEventListener('popstate', () => {
    const { doc } = documentFromUrl(location.search);
    restoring = true;
    try {
      store.setState(doc);
    } finally {
      restoring = false;
    }
  });

  const status = h('span', { class: 'copy-status', role: 'status' });
  const copy = h('button', { type: 'button', title: 'Copy a link to this exact scene' }, 'Copy link');
  copy.addEventListener('click', async () => {
    const url = `${location.origin}${location.pathname}${encodeQuery(store.doc.peek())}`;
    try {
      await navigator.clipboard.writeText(url);
      setText(status, 'Link copied.');
    } catch {
      setText(status, `Copy this link: ${url}`);
    }
  });
  return h('span', { class: 'copy-link' }, copy, status);
}
