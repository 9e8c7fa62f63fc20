/**
 * The link after the page has opened: the URL follows the document (a new
 * history entry for each step, replaced while a gesture goes on, so Back
 * steps through edits), Back and Forward restore it, and "Copy link" copies
 * it. A chunk of its own, loaded right after the first frame: the first
 * frame only reads the link (state/url.ts).
 */
import { effect, type Signal } from '@preact/signals-core';
import { DISPLAY_KEYS, encodeDisplay, type Display } from '../state/display';
import type { Store } from '../state/store';
import { changedParams, documentFromUrl, encodeQuery } from '../state/url';
import { h } from './dom';
import { trailing } from './later';
import { afterFrame } from '../state/deferred';
import { copyText } from './clipboard';

/** How long the URL may lag a gesture, in ms. */
const URL_WRITE_MS = 500;
/**
 * A step that changes the same parameters as the step before it, within this
 * many ms, joins that step's history entry (replacing it, as a gesture does):
 * Back undoes a run of arrow keys on one slider at once, not key by key, and
 * the page writes the URL twice a second, not once per key (each write makes
 * the browser repaint its address bar, a compositor frame of its own).
 */
const STEP_JOIN_MS = 1000;

/**
 * The query for the page: the document's parameters, the display's, and the
 * other known parameters the page was opened with (allow, bench), unchanged.
 */
export function pageQuery(doc: Store['doc']['value'], display: Display, passOn: readonly [string, string][]): string {
  const extra = new URLSearchParams([...encodeDisplay(display), ...passOn]).toString().replace(/%2C/g, ',');
  const q = encodeQuery(doc);
  return extra ? `${q}&${extra}` : q;
}

/**
 * Keep the URL, the document and the display in step; returns the "Copy
 * link" control. `known` are the parameters that are not the document's;
 * `writeNow` writes the URL at once (the scene came from storage). Back and
 * Forward check the link's scene whole: the document's schema is loaded first.
 */
export function linkUrl(
  store: Store,
  display: Signal<Display>,
  known: readonly string[],
  writeNow = false,
): HTMLElement {
  const passOn = [...new URLSearchParams(location.search)].filter(
    ([k]) => known.includes(k) && !(DISPLAY_KEYS as readonly string[]).includes(k),
  );
  const query = () => pageQuery(store.doc.peek(), display.peek(), passOn);
  let restoring = false;
  // A gesture's replacing of its entry waits (see later.ts).
  const urlOf = (doc: Store['doc']['value']) =>
    `${location.pathname}${pageQuery(doc, display.peek(), passOn)}${location.hash}`;
  const here = () => `${location.pathname}${location.search}${location.hash}`;
  let replaceWith = store.doc.peek();
  const replacing = trailing(() => {
    const url = urlOf(replaceWith);
    if (url !== here()) history.replaceState(null, '', url);
  }, URL_WRITE_MS);
  // A step's entry is written in a task right after the views' frame (history.pushState costs milliseconds, and
  // telling whether a step joins the one before encodes the whole query: the picture first), and before anything
  // else is written, so every step still gets its own entry. The steps waiting for that task, in order:
  let steps: { doc: Store['doc']['value']; at: number }[] = [];
  // The step before: when it came, the parameters it changed, and the document after it (its query encoded when a
  // step is written; a gesture's previews only set the document).
  let lastStep = { at: -Infinity, params: '', doc: store.doc.peek(), query: null as string | null };
  /** Write the steps that wait: each joins the entry of the step before it, or pushes one of its own. */
  const writeSteps = () => {
    const waiting = steps;
    steps = [];
    for (const { doc, at } of waiting) {
      const query = encodeQuery(doc);
      const before = lastStep.query ?? encodeQuery(lastStep.doc);
      const params = changedParams(before, query).join(',');
      const joins = at - lastStep.at < STEP_JOIN_MS && params === lastStep.params;
      lastStep = { at, params, doc, query };
      if (joins) {
        replaceWith = doc;
        replacing.schedule();
        continue;
      }
      replacing.flush();
      const url = urlOf(doc);
      if (url !== here()) history.pushState(null, '', url);
    }
  };
  addEventListener('pagehide', writeSteps);
  const write = (kind: 'push' | 'replace') => {
    if (restoring) return;
    if (kind === 'push') {
      if (steps.length === 0) afterFrame(writeSteps);
      steps.push({ doc: store.doc.peek(), at: performance.now() });
      return;
    }
    writeSteps();
    lastStep = { ...lastStep, doc: store.doc.peek(), query: null };
    replaceWith = store.doc.peek();
    replacing.schedule();
  };
  store.onStep(write);
  // The display is not a step of the scene: it replaces the entry.
  let skip = !writeNow; // the first run writes only when the scene came from storage
  effect(() => {
    display.value;
    if (skip) skip = false;
    else write('replace');
  });
  if (writeNow) replacing.flush(); // (at once, not after a gesture's URL_WRITE_MS)
  window.addEventListener('popstate', () => {
    const { doc } = documentFromUrl(location.search, known);
    steps = []; // (a step not yet written when Back was pressed: Back goes from the entry before it)
    replacing.flush();
    restoring = true;
    try {
      store.setState(doc);
    } finally {
      restoring = false;
    }
    write('replace');
  });

  const status = h('span', { class: 'copy-status', role: 'status' });
  const copy = h('button', { type: 'button', title: 'Copy a link to this exact scene' }, 'Copy link');
  copy.addEventListener('click', async () => {
    writeSteps();
    replacing.flush();
    const url = `${location.origin}${location.pathname}${query()}`;
    await copyText(url, status, 'Link copied.', `Copy this link: ${url}`);
  });
  return h('span', { class: 'copy-link' }, copy, status);
}
