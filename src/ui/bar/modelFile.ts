/**
 * Open your own model: a file picker and drag and drop onto the views, for
 * OBJ, glTF / GLB and STL, with the limits stated up front (the button's
 * description). What was read (vertices, triangles, bounds, the factor it
 * was scaled by) or what is wrong with the file is said right under the
 * button, until it is dismissed (or, for good news, for a while); a bad
 * file leaves the current model as it was.
 */
import type { ReadResult } from '../../render/modelFile/read';
import { FILE_LIMITS, FILE_TYPES } from '../../render/modelFile/limits';
import type { Store } from '../../state/store';
import { h } from '../dom';

type Reader = (file: File) => Promise<ReadResult>;

const LIMITS =
  `OBJ, glTF / GLB or STL; up to ${FILE_LIMITS.bytes / (1024 * 1024)} MB and ` +
  `${FILE_LIMITS.triangles.toLocaleString('en-US')} triangles`;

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
  // (What is done with a file, and said of it, comes in a chunk of its own when the first file does: modelFileRead.ts.)
  let reader: Promise<(file: File | undefined) => Promise<void>> | null = null;
  const take = (file: File | undefined) => {
    reader ??= import('./modelFileRead').then((m) => m.fileReader({ store, read, input, open, text, dismiss, status }));
    return reader.then((r) => r(file));
  };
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
