/**
 * Open your own model: a file picker and drag and drop onto the views, for
 * OBJ, glTF / GLB and STL, with the limits stated up front. What was read
 * (vertices, triangles, bounds, the factor it was scaled by) or what is wrong
 * with the file is said next to the picker; a bad file leaves the current
 * model as it was.
 */
import { FILE_LIMITS, FILE_TYPES, type ReadResult } from '../../render/modelFile';
import type { Store } from '../../state/store';
import { h, setText } from '../dom';
import { formatNumber } from '../format';

type Reader = (file: File) => Promise<ReadResult>;

const LIMITS = `OBJ, glTF / GLB or STL; up to ${FILE_LIMITS.bytes / (1024 * 1024)} MB and ${FILE_LIMITS.triangles.toLocaleString('en-US')} triangles`;

export function createModelFileInput(store: Store, read: Reader, dropTarget: HTMLElement): HTMLElement {
  const input = h('input', { type: 'file', accept: FILE_TYPES.join(','), id: 'model-file', class: 'visually-hidden', tabindex: -1, 'aria-label': 'Model file to open (the Open model button chooses one)', 'aria-describedby': 'model-file-limits' });
  const open = h('button', { type: 'button', title: `Open a model file (${LIMITS}), or drop one on the views` }, 'Open model…');
  const limits = h('span', { class: 'note', id: 'model-file-limits' }, LIMITS);
  const status = h('p', { class: 'model-file-status', role: 'status', 'aria-live': 'polite' });
  open.addEventListener('click', () => input.click());

  let busy = false;
  async function take(file: File | undefined): Promise<void> {
    if (!file || busy) return;
    busy = true;
    status.classList.remove('problem');
    setText(status, `Reading “${file.name}”…`);
    try {
      const r = await read(file);
      if (!r.ok) {
        status.classList.add('problem');
        setText(status, `${r.message} The current model stays.`);
        return;
      }
      const set = store.openFile(r.fitted.model);
      if (!set.ok) {
        status.classList.add('problem');
        setText(status, `“${file.name}” could not be shown: ${set.errors.map((e) => e.message).join(' ')}`);
        return;
      }
      const { min, max } = r.fitted.bounds;
      const b = [0, 1, 2].map((k) => `${'xyz'[k]} ${formatNumber(min[k]!, 4)} … ${formatNumber(max[k]!, 4)}`).join(', ');
      setText(status, `“${file.name}”: ${r.vertices.toLocaleString('en-US')} vertices, ${r.triangles.toLocaleString('en-US')} triangles; bounds ${b}. Centred and scaled by ${formatNumber(r.fitted.scale, 4)} to fit the object view.`);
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
