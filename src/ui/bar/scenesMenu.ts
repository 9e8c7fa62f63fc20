/**
 * The model menu's scenes of parts (core/parts/presets.ts): a group of choices
 * added once the scenes' code has come, right after the first frame. Choosing
 * one sets its tree and its camera, one undo step; the menu then shows the
 * model of the part in hand.
 */
import type { PartPreset } from '../../core/parts/presets';
import type { Store } from '../../state/store';
import { h } from '../dom';

export function addScenes(
  select: HTMLSelectElement,
  store: Store,
  presets: readonly PartPreset[],
  back: () => void,
): void {
  select.append(
    h(
      'optgroup',
      { label: 'Scenes of parts' },
      ...presets.map((p) => h('option', { value: `scene:${p.id}` }, p.title)),
    ),
  );
  select.addEventListener('change', () => {
    const scene = presets.find((p) => `scene:${p.id}` === select.value);
    if (!scene) return;
    store.setState({ parts: scene.parts, part: 0, probe: 0, viewing: { ...scene.viewing, matrix: null } });
    back();
  });
}
