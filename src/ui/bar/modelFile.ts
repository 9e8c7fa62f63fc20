/**
 * Open your own model: a file picker and drag and drop onto the views, for
 * OBJ, glTF / GLB and STL, with the limits stated up front (the button's
 * description). What was read (vertices, triangles, bounds, the factor it
 * was scaled by) or what is wrong with the file is said right under the
 * button, until it is dismissed (or, for good news, for a while); a bad
 * file leaves the current model as it was.
 */
import type { ReadResult } from '../../render/modelFile';
import { FILE_LIMITS, FILE_TYPES } from '../../render/modelFileLimits';
import type { Store } from '../../state/store';
import { h, setText } from '../dom';
import { placeUnder } from './menu';

/** How long a file's good news stays under the button, ms. */
const NEWS_MS = 12_000;

type Reader = (file: File) => Promise<ReadResult>;

const LIMITS = `OBJ, glTF / GLB or STL; up to ${FILE_LIMITS.bytes / (1024 * 1024)} MB and ${FILE_LIMITS.triangles.toLocaleString('en-US')} triangles`;

export function createModelFileInput(store: Store, read: Reader, dropTarget: HTMLElement): HTMLElement {
  const input = h('input', {
    type: 'file',
    accept: FILE_TYPES.join(','),
    id: 'model-file',
    class: 'visually-hidden',
    tabindex: -1,
    'aria-label': 'Model file to open (the Open model button chooses one)',
    'aria-describedby': 'model-file-limits',
  });
  const open = h(
    'button',
    {
      type: 'button',
      title: `Open a model file (${LIMITS}), or drop one on the views`,
      'aria-describedby': 'model-file-limits',
    },
    'Open…',
  );
  const limits = h('span', { class: 'visually-hidden', id: 'model-file-limits' }, LIMITS);
  const text = h('p', { class: 'model-file-status', role: 'status', 'aria-live': 'polite' });
  const dismiss = h('button', { type: 'button', class: 'status-close', 'aria-label': 'Dismiss this message' }, '✕');
  const status = h('div', { class: 'bar-status', popover: 'manual' }, text, dismiss);
  open.addEventListener('click', () => input.click());
  let hideLater = 0;
  const hide = () => {
    clearTimeout(hideLater);
    if (status.matches(':popover-open')) status.hidePopover();
  };
  dismiss.addEventListener('click', hide);
  /** Say something under the button: a problem stays until dismissed, news goes after a while. */
  const say = (message: string, problem: boolean, stays = problem) => {
    text.classList.toggle('problem', problem);
    setText(text, message);
    if (!status.matches(':popover-open')) status.showPopover();
    placeUnder(status, open);
    clearTimeout(hideLater);
    if (!stays) hideLater = window.setTimeout(hide, NEWS_MS);
  };

  let busy = false;
  async function take(file: File | undefined): Promise<void> {
    if (!file || busy) return;
    busy = true;
    say(`Reading “${file.name}”…`, false, true);
    try {
      const r = await read(file);
      if (!r.ok) return say(`${r.message} The current model stays.`, true);
      const set = store.openFile(r.fitted.model);
      if (!set.ok) return say(`“${file.name}” could not be shown: ${set.errors.map((e) => e.message).join(' ')}`, true);
      // (What the file held is told by a chunk of its own: the first frame has no need of it.)
      say((await import('./modelFileNews')).newsOf(file.name, r), false);
    } finally {
      busy = false;
      input.value = '';
    }
  }
  input.addEventListener('change', () => void take(input.files?.[0]));

  // Drop a file on the views.
  const over = (e: DragEvent) => {
    if (!e.dataTransfer?.types.includes('Files')) return;
    e.preventDefault();
    dropTarget.classList.add('drop-here');
  };
  dropTarget.addEventListener('dragenter', over);
  dropTarget.addEventListener('dragover', over);
  dropTarget.addEventListener('dragleave', () => dropTarget.classList.remove('drop-here'));
  dropTarget.addEventListener('drop', (e) => {
    dropTarget.classList.remove('drop-here');
    if (!e.dataTransfer?.files.length) return;
    e.preventDefault();
    void take(e.dataTransfer.files[0]);
  });
  return h('span', { class: 'model-file' }, open, input, limits, status);
}
