/** The composites on demand: the model-view matrix V·M and the full P·V·M, in rows. */
import type { ReadonlySignal } from '@preact/signals-core';
import { panelEffect } from '../../state/deferred';
import type { MatrixOrder } from '../../state/display';
import type { Store } from '../../state/store';
import { h } from '../dom';
import { createMatrixTable } from './matrixTable';
import { createShaderNote } from '../shader/shaderNote';

export function createComposites(store: Store, order: ReadonlySignal<MatrixOrder>): HTMLElement {
  const mv = createMatrixTable('model-view matrix M_world→view · M_object→world', 'model-view', order);
  const pvm = createMatrixTable('full matrix M_projection · M_world→view · M_object→world', 'pvm', order);
  const details = h(
    'details',
    { class: 'composites' },
    h('summary', {}, 'Composites: model-view V·M and P·V·M'),
    createShaderNote(store),
    h(
      'div',
      { class: 'composite-row' },
      h('figure', {}, h('figcaption', {}, 'V · M (model-view, object → view)'), mv.element),
      h('figure', {}, h('figcaption', {}, 'P · V · M (object → clip)'), pvm.element),
    ),
  );
  // Written only while open: nothing to do for a closed panel.
  const show = () => {
    const p = store.pipeline.peek();
    mv.set(p.viewFromObject);
    pvm.set(p.clipFromObject);
  };
  panelEffect(() => {
    void store.pipeline.value;
    if (details.open) show();
  });
  details.addEventListener('toggle', () => details.open && show());
  return details;
}
