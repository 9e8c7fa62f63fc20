/**
 * The bar: one row across the top, at most 56 px high, with the few global
 * choices (Desmos's and GeoGebra's way): the model, the conventions, the
 * tour, undo and redo, the display (theme, views only, full screen, keys),
 * sharing, and the panel. On a phone the model and the panel's button
 * stay, and the rest goes into one More menu (moreMenu.ts); its menus open
 * in the top layer, so they are never cut off.
 */
import { effect, type Signal } from '@preact/signals-core';
import { MODEL_IDS, MODEL_TITLES, PART_MODELS, type ModelId } from '../../core/models/models';
import { loadPartsSupport } from '../../state/partModels';
import type { Display } from '../../state/display';
import type { Store } from '../../state/store';
import { loadTeapot } from '../../render/teapot';
import type { ReadResult } from '../../render/modelFile/read';
import { h, setValue } from '../dom';
import { createConventionsPicker } from './conventions';
import { createModelFileInput } from './modelFile';
import { themePicker } from './theme';
import { createToolbar } from './toolbar';
import { menu } from './menu';
import { createMoreMenu } from './moreMenu';

/** Load what a model needs before it can be shown: the teapot's add-on, the parts' models. */
const loadModel = (model: string): Promise<unknown> =>
  model === 'teapot' ? loadTeapot() : PART_MODELS.includes(model as ModelId) ? loadPartsSupport() : Promise.resolve();

/**
 * The model menu: the model of the part in hand, and the scenes of parts
 * (which come with their code, right after the first frame). Its last model,
 * "your model", is there once a file has been read (src/render/modelFile/read.ts).
 */
function modelPicker(store: Store, scenesMenu: BarParts['scenesMenu']): HTMLElement {
  const select = h(
    'select',
    { id: 'model-select', title: 'The model shown in every view (of the part in hand), or a scene of parts' },
    ...MODEL_IDS.map((id) => h('option', { value: id, hidden: id === 'file' }, MODEL_TITLES[id])),
  );
  const back = () => (select.value = store.doc.peek().model);
  // (The scenes of parts are added, with what choosing one does, once their code has come: scenesMenu.ts.)
  void Promise.all([scenesMenu.then(() => loadPartsSupport()), scenesMenu])
    .then(([{ PART_PRESETS }, { addScenes }]) => addScenes(select, store, PART_PRESETS, back))
    .catch(() => {}); // (main.ts says so when the scenes of parts cannot load)
  select.addEventListener('change', () => {
    const chosen = select.value;
    // A model that comes in a chunk of its own is loaded when it is chosen.
    if (!chosen.startsWith('scene:')) void loadModel(chosen).then(() => store.setState({ model: chosen }), back);
  });
  effect(() => {
    const m = store.model.value;
    const fileOption = select.querySelector<HTMLOptionElement>('option[value="file"]')!;
    if (m.id === 'file') {
      fileOption.hidden = false;
      fileOption.textContent = `Your model: ${m.title}`;
    }
    setValue(select, store.doc.value.model);
  });
  return h('label', { class: 'model-picker bar-field' }, h('span', { class: 'bar-label' }, 'Model'), select);
}

export interface BarParts {
  store: Store;
  display: Signal<Display>;
  readFile: (file: File) => Promise<ReadResult>;
  /** Where a model file may be dropped (the views). */
  dropTarget: HTMLElement;
  /** The scenes of parts in the model menu (scenesMenu.ts): they come after the first frame. */
  scenesMenu: Promise<Pick<typeof import('./scenesMenu'), 'addScenes'>>;
  /** The Share menu's items, "Copy link" (src/ui/linkHistory.ts) and "Save PNG" (exportPng.ts): they come after the first frame. */
  shareItems: Promise<Node[]>;
  tour: () => void;
  /** The panel's toggle. */
  panelToggle: HTMLElement;
  /** The Display menu's buttons besides the theme: views only, full screen, the list of keys. */
  displayButtons: HTMLElement[];
}

export function createBar(p: BarParts): HTMLElement {
  const tour = h('button', { type: 'button', class: 'tour-start', title: 'A guided tour of the five stages' }, 'Tour');
  tour.addEventListener('click', p.tour);
  const share = menu('share-menu', 'Share ▾', 'Share or export: a link to this scene, a picture of the views');
  // (Items that cannot come leave the menu as it is: the page says so, main.ts.)
  p.shareItems.then((items) => share.querySelector('[popover]')!.append(...items)).catch(() => {});
  const shown = menu(
    'display-menu',
    'Display ▾',
    'Display: the theme, the views alone, full screen, the keys',
    themePicker(p.display),
    ...p.displayButtons,
  );
  const conventions = createConventionsPicker(p.store);
  const toolbar = createToolbar(p.store);
  return h(
    'header',
    { class: 'bar' },
    h('h1', { class: 'bar-title' }, 'The transformation pipeline'),
    h(
      'div',
      { class: 'bar-group' },
      modelPicker(p.store, p.scenesMenu),
      createModelFileInput(p.store, p.readFile, p.dropTarget),
    ),
    conventions,
    tour,
    toolbar,
    h('span', { class: 'bar-spacer' }),
    shown,
    share,
    createMoreMenu([conventions, tour, toolbar, shown, share]),
    p.panelToggle,
  );
}
