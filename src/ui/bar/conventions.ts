/**
 * The conventions switch: one control that sets a graphics API's
 * conventions (its NDC depth range, NDC y, the window's origin). Choosing
 * an API also sets the depth range to the API's own; the range can then be
 * changed on its own, as glClipControl does.
 */
import { effect } from '@preact/signals-core';
import { API_INFO, GRAPHICS_APIS, type GraphicsApi } from '../../core/pipeline/conventions';
import type { Store } from '../../state/store';
import { h, setAttr, setValue } from '../dom';

export function createConventionsPicker(store: Store): HTMLElement {
  const select = h(
    'select',
    { id: 'api-select', title: 'Whose conventions: NDC depth range, NDC y, the window’s origin' },
    ...GRAPHICS_APIS.map((id) => h('option', { value: id, title: API_INFO[id].explain }, API_INFO[id].title)),
  );
  select.addEventListener('change', () => {
    const api = select.value as GraphicsApi;
    store.setState({ api, depth: { range: API_INFO[api].range } });
  });
  effect(() => {
    const api = store.doc.value.api;
    setValue(select, api);
    setAttr(select, 'title', API_INFO[api].explain);
  });
  return h('label', { class: 'api-picker bar-field' }, h('span', { class: 'bar-label' }, 'Conventions'), select);
}
