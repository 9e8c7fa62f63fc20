/**
 * "Save PNG": a picture of one view, or of all the views shown, downloaded
 * as a file (pipeline-clip.png, pipeline-views.png).
 */
import { effect, type Signal } from '@preact/signals-core';
import { SPACE_INFO, type Space } from '../../core/pipeline/spaces';
import type { Display } from '../../state/display';
import { h, setText } from '../dom';

export type Snapshot = (spaces: readonly Space[]) => HTMLCanvasElement;

export function createPngExport(display: Signal<Display>, snapshot: () => Snapshot | null): HTMLElement {
  const which = h('select', { id: 'png-which', 'aria-label': 'Which views the picture shows' });
  effect(() => {
    const views = display.value.views;
    const keep = which.value;
    which.replaceChildren(
      h('option', { value: '' }, views.length === 6 ? 'all six views' : 'the views shown'),
      ...views.map((s) => h('option', { value: s }, SPACE_INFO[s].title)),
    );
    which.value = views.includes(keep as Space) ? keep : '';
  });
  const save = h('button', { type: 'button', title: 'Save a PNG picture of the views' }, 'Save PNG');
  const status = h('span', { class: 'copy-status', role: 'status' });
  save.addEventListener('click', () => {
    const snap = snapshot();
    if (!snap) return setText(status, 'No picture: the 3D views are not running.');
    const said = (e: unknown) =>
      setText(status, `The picture could not be made: ${e instanceof Error ? e.message : String(e)}`);
    try {
      // (The picture is taken now, in this task; the code that saves it loads when it is used.)
      const canvas = snap(which.value ? [which.value as Space] : []);
      void import('../download')
        .then((m) => m.savePng(canvas, `pipeline-${which.value || 'views'}.png`))
        .then(() => setText(status, ''), said);
    } catch (e) {
      said(e);
    }
  });
  return h('span', { class: 'png-export' }, which, save, status);
}
