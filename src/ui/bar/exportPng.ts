/**
 * "Save PNG": a picture of one view, or of all the views shown, downloaded
 * as a file (pipeline-clip.png, pipeline-views.png).
 */
import { effect, type Signal } from '@preact/signals-core';
import { SPACE_INFO, type Space } from '../../core/spaces';
import type { Display } from '../../state/display';
import { h, setText } from '../dom';

export type Snapshot = (spaces: readonly Space[]) => HTMLCanvasElement;

export function createPngExport(display: Signal<Display>, snapshot: () => Snapshot | null): HTMLElement {
  const which = h('select', { id: 'png-which', 'aria-label': 'Which views the picture shows' });
  effect(() => {
    const views = display.value.views;
    const keep = which.value;
    which.replaceChildren(h('option', { value: '' }, views.length === 6 ? 'all six views' : 'the views shown'), ...views.map((s) => h('option', { value: s }, SPACE_INFO[s].title)));
    which.value = views.includes(keep as Space) ? keep : '';
  });
  const save = h('button', { type: 'button', title: 'Save a PNG picture of the views' }, 'Save PNG');
  const status = h('span', { class: 'copy-status', role: 'status' });
  save.addEventListener('click', () => {
    const snap = snapshot();
    if (!snap) return setText(status, 'No picture: the 3D views are not running.');
    try {
      const spaces = which.value ? [which.value as Space] : [];
      const canvas = snap(spaces);
      canvas.toBlob((blob) => {
        if (!blob) return setText(status, 'The picture could not be made.');
        const a = h('a', { href: URL.createObjectURL(blob), download: `pipeline-${which.value || 'views'}.png` });
        a.click();
        setTimeout(() => URL.revokeObjectURL(a.href), 10_000);
        setText(status, '');
      }, 'image/png');
    } catch (e) {
      setText(status, `The picture could not be made: ${e instanceof Error ? e.message : String(e)}`);
    }
  });
  return h('span', { class: 'png-export' }, which, save, status);
}
