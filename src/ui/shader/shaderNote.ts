/**
 * A matrix card's word on the student's vertex shader: when a shader other
 * than the default runs, the picture from clip space on is its gl_Position,
 * which the matrices' product may or may not be.
 */
import { panelEffect } from '../../state/deferred';
import type { Store } from '../../state/store';
import { h, setFlag, setText } from '../dom';

export function createShaderNote(store: Store): HTMLElement {
  const note = h('p', { class: 'shader-note', hidden: true });
  panelEffect(() => {
    const same = store.shaderSameAsMatrices.value;
    setFlag(note, 'hidden', same === null);
    setText(
      note,
      same
        ? 'Your vertex shader runs, and its gl_Position is still P · V · M · p: the picture comes from this product.'
        : 'Your vertex shader runs, and its gl_Position is not P · V · M · p: from clip space on, the picture no ' +
            'longer comes from the matrices’ product alone (see the vertex-shader card).',
    );
  });
  return note;
}
