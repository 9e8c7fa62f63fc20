/** The theme chooser of the bar: light, dark, or projector (high contrast, large labels, wide lines). */
import { effect, type Signal } from '@preact/signals-core';
import { THEMES, type Display } from '../../state/display';
import { h, setValue } from '../dom';

const NAMES = { light: 'Light', dark: 'Dark', projector: 'Projector' } as const;

export function themePicker(display: Signal<Display>): HTMLElement {
  const select = h(
    'select',
    { id: 'theme-select', title: 'Theme: light, dark, or projector (black on white, large labels, wide lines)' },
    ...THEMES.map((t) => h('option', { value: t }, NAMES[t])),
  );
  select.addEventListener(
    'change',
    () => (display.value = { ...display.peek(), theme: select.value as Display['theme'] }),
  );
  effect(() => {
    setValue(select, display.value.theme);
  });
  return h('label', { class: 'theme-picker' }, 'Theme ', select);
}
