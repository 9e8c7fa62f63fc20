/**
 * A stage's parameters as fields (src/ui/panel/numberField.ts): the modeling
 * steps (modelingSteps.ts), the camera's eye, target and
 * up, each projection's parameters, the viewport's rectangle and depth
 * range. Editing one rewrites the stage's matrix; a vector field replaces the
 * whole vector, and an edit reattaches a stage whose matrix was typed.
 */
import { API_INFO } from '../../core/pipeline/conventions';
import type { Vec3 } from '../../core/math/mat4';
import { panelEffect } from '../../state/deferred';
import type { DocumentState } from '../../state/document';
import type { EditableStage } from '../../state/editing';
import type { Store } from '../../state/store';
import { h, patchChildren, setFlag, setText, setValue } from '../dom';
import { formatNumber } from '../format';
import { createNumberField, type FieldSpec } from './numberField';
import { createModelingSteps } from './modelingSteps';
import { createModelingParts } from './modelingParts';

type Doc = DocumentState;

/** Three fields for a vector parameter; each patch replaces the whole vector (and reattaches the stage). */
function vectorFields(
  stage: 'viewing',
  key: 'eye' | 'target' | 'up',
  symbol: string,
  name: string,
  store: Store,
  range: [number, number, number],
  unit?: string,
): FieldSpec[] {
  const get = (d: Doc) => (d[stage] as unknown as Record<string, Vec3>)[key]!;
  return ['x', 'y', 'z'].map((c, i) => ({
    id: `${stage}-${key}-${c}`,
    name: `${name}, ${c}`,
    symbol: `${symbol} ${c}`,
    unit,
    min: range[0],
    max: range[1],
    step: range[2],
    get: (d) => get(d)[i]!,
    patch: (v) => {
      const vec = [...get(store.doc.peek())];
      vec[i] = v;
      return { [stage]: { [key]: vec, matrix: null } };
    },
  }));
}

/** A field spec from its parts: the slider range is [min, max, step]. */
function spec(
  id: string,
  symbol: string,
  name: string,
  range: [number, number, number],
  get: FieldSpec['get'],
  patch: FieldSpec['patch'],
  unit?: string,
): FieldSpec {
  return { id, symbol, name, unit, min: range[0], max: range[1], step: range[2], get, patch };
}

/** A scalar field of one projection parameter set; editing it selects that kind and reattaches the matrix. */
function scalar(
  path: [string, string],
  symbol: string,
  name: string,
  range: [number, number, number],
  unit?: string,
): FieldSpec {
  const [group, key] = path;
  return spec(
    `projection-${group}-${key}`,
    symbol,
    name,
    range,
    (d) => (d.projection as unknown as Record<string, Record<string, number>>)[group]![key]!,
    (v) => ({ projection: { [group]: { [key]: v }, kind: group, matrix: null } }),
    unit,
  );
}

/** A group of three fields for a vector parameter, under its legend (vectorFields' arguments follow it). */
function vectorGroup(legend: string, ...args: Parameters<typeof vectorFields>): HTMLElement {
  return fieldset(legend, ...vectorFields(...args).map((spec) => createNumberField(args[4], spec)));
}

function fieldset(legend: string, ...children: (Node | null)[]): HTMLElement {
  return h('fieldset', { class: 'param-group' }, h('legend', {}, legend), ...children);
}

/** Viewing: eye, target and up, and R and t as the camera's axes and position. */
function viewingParameters(store: Store): HTMLElement {
  const derived = h('table', {
    class: 'derived',
    'aria-label': 'R, the camera axes as columns, and t, the camera position',
  });
  panelEffect(() => {
    const p = store.pipeline.value;
    const { x, y, z } = p.cameraAxes;
    const t = [p.worldFromView[12]!, p.worldFromView[13]!, p.worldFromView[14]!];
    patchChildren(derived, [
      h(
        'tr',
        {},
        h('td', {}, ''),
        h('th', { class: 'axis-x' }, 'x_cam'),
        h('th', { class: 'axis-y' }, 'y_cam'),
        h('th', { class: 'axis-z' }, 'z_cam'),
        h('th', {}, 't'),
      ),
      ...[0, 1, 2].map((i) =>
        h(
          'tr',
          {},
          h('th', {}, `${i + 1}`),
          ...[x, y, z].map((a) => h('td', {}, formatNumber(a[i]!))),
          h('td', {}, formatNumber(t[i]!)),
        ),
      ),
    ]);
  });
  return h(
    'div',
    {},
    vectorGroup('eye — camera position t', 'viewing', 'eye', 'eye', 'eye position', store, [-20, 20, 0.05]),
    vectorGroup('target — the point looked at', 'viewing', 'target', 'target', 'target point', store, [-20, 20, 0.05]),
    vectorGroup('up — which way is up', 'viewing', 'up', 'up', 'up vector', store, [-1, 1, 0.05]),
    h(
      'p',
      { class: 'note' },
      'R has the camera axes as its columns (drawn at the eye in the world view); t is the eye:',
    ),
    derived,
  );
}

/** Projection: its kind and each kind's parameters, the depth range, reversed Z, the far plane at infinity. */
function projectionParameters(store: Store): HTMLElement {
  const fields = (specs: FieldSpec[]) => specs.map((s) => createNumberField(store, s));
  const kinds = ['perspective', 'orthographic', 'frustum'] as const;
  const radios = kinds.map((k) => {
    const r = h('input', { type: 'radio', name: 'projection-kind', value: k, id: `projection-kind-${k}` });
    r.addEventListener('change', () => r.checked && store.setState({ projection: { kind: k, matrix: null } }));
    return { k, r, el: h('label', { for: `projection-kind-${k}`, class: 'radio' }, r, ` ${k}`) };
  });
  const near = (g: string, perspective: boolean): FieldSpec =>
    scalar([g, 'near'], 'n', 'n, distance to the near plane', perspective ? [0.05, 20, 0.05] : [-20, 20, 0.05]);
  const far = (g: string): FieldSpec => scalar([g, 'far'], 'f', 'f, distance to the far plane', [0.1, 100, 0.1]);
  const bounds = (g: string, r: number, perspective: boolean) => [
    scalar([g, 'left'], 'l', 'l, left side of the near rectangle', [-r, r, 0.05]),
    scalar([g, 'right'], 'r', 'r, right side of the near rectangle', [-r, r, 0.05]),
    scalar([g, 'bottom'], 'b', 'b, bottom of the near rectangle', [-r, r, 0.05]),
    scalar([g, 'top'], 't', 't, top of the near rectangle', [-r, r, 0.05]),
    near(g, perspective),
    far(g),
  ];
  const groups = {
    perspective: fieldset(
      'perspective (symmetric frustum)',
      ...fields([
        scalar(['perspective', 'fovyDeg'], 'θ_fovy', 'theta fovy, the full vertical field of view', [1, 179, 1], '°'),
        scalar(['perspective', 'aspect'], 'a', 'a, aspect ratio width over height', [0.1, 5, 0.01]),
        near('perspective', true),
        far('perspective'),
      ]),
    ),
    orthographic: fieldset('orthographic box', ...fields(bounds('orthographic', 20, false))),
    frustum: fieldset('general frustum (glFrustum)', ...fields(bounds('frustum', 10, true))),
  };
  const link = h('input', { type: 'checkbox', id: 'aspect-linked' });
  link.addEventListener('change', () => store.setState({ projection: { aspectLinked: link.checked } }));
  const range = h(
    'select',
    { id: 'depth-range', 'aria-label': 'NDC depth range' },
    h('option', { value: 'NO' }, 'z_ndc ∈ [−1, 1] (OpenGL)'),
    h('option', { value: 'ZO' }, 'z_ndc ∈ [0, 1] (the others)'),
  );
  range.addEventListener('change', () => store.setState({ depth: { range: range.value } }));
  const reversed = h('input', { type: 'checkbox', id: 'depth-reversed' });
  reversed.addEventListener('change', () => store.setState({ depth: { reversed: reversed.checked } }));
  const infinite = h('input', { type: 'checkbox', id: 'infinite-far' });
  infinite.addEventListener('change', () => store.setState({ projection: { infiniteFar: infinite.checked } }));
  const infiniteNote = h('span', { class: 'note' });
  const api = h('p', { class: 'convention-explain', 'aria-live': 'polite' });
  panelEffect(() => {
    const d = store.doc.value;
    infinite.checked = d.projection.infiniteFar;
    infinite.disabled = d.projection.kind === 'orthographic';
    setText(
      infiniteNote,
      d.projection.kind === 'orthographic'
        ? ' (perspective only: a box has no infinite form)'
        : d.projection.infiniteFar
          ? ' (f only bounds the volume drawn)'
          : '',
    );
    const info = API_INFO[d.api];
    setText(
      api,
      `${info.title}: ${info.explain}${d.depth.range !== info.range ? ` Depth range changed to ${d.depth.range === 'NO' ? '[−1, 1]' : '[0, 1]'} (as glClipControl or a custom projection does).` : ''}`,
    );
  });
  panelEffect(() => {
    const d = store.doc.value;
    for (const { k, r } of radios) r.checked = d.projection.kind === k;
    for (const k of kinds) setFlag(groups[k], 'hidden', d.projection.kind !== k);
    link.checked = d.projection.aspectLinked;
    setValue(range, d.depth.range);
    reversed.checked = d.depth.reversed;
  });
  return h(
    'div',
    {},
    h('div', { class: 'radios', role: 'radiogroup', 'aria-label': 'Kind of projection' }, ...radios.map((r) => r.el)),
    groups.perspective,
    groups.orthographic,
    groups.frustum,
    h('label', { class: 'check' }, link, ' a follows w_s / h_s (unlink to stretch the image)'),
    h('label', { class: 'select' }, 'Depth range ', range),
    h('label', { class: 'check' }, reversed, ' reversed Z (near → 1, far → 0)'),
    h('label', { class: 'check' }, infinite, ' far plane at infinity', infiniteNote),
    api,
  );
}

/** Viewport: glViewport's rectangle and glDepthRange. */
function viewportParameters(store: Store): HTMLElement {
  const fields = (specs: FieldSpec[]) => specs.map((s) => createNumberField(store, s));
  const f = (
    key: 'x' | 'y' | 'width' | 'height' | 'near' | 'far',
    symbol: string,
    name: string,
    range: [number, number, number],
    unit?: string,
  ): FieldSpec =>
    spec(
      `viewport-${key}`,
      symbol,
      name,
      range,
      (d) => d.viewport[key],
      (v) => ({ viewport: { [key]: v } }),
      unit,
    );
  return h(
    'div',
    {},
    fieldset(
      'glViewport and glDepthRange',
      ...fields([
        f('x', 's_x', 's x, left edge of the viewport in pixels', [0, 1000, 1], 'px'),
        f('y', 's_y', 's y, bottom edge of the viewport in pixels', [0, 1000, 1], 'px'),
        f('width', 'w_s', 'w s, viewport width in pixels', [1, 2000, 1], 'px'),
        f('height', 'h_s', 'h s, viewport height in pixels', [1, 2000, 1], 'px'),
        f('near', 'n_s', 'n s, window depth of the near plane', [0, 1, 0.01]),
        f('far', 'f_s', 'f s, window depth of the far plane', [0, 1, 0.01]),
      ]),
    ),
  );
}

/** The stage's parameters: sliders and number fields, each with its symbol and unit. */
export function parameterPanel(stage: EditableStage, store: Store): HTMLElement {
  switch (stage) {
    case 'modeling':
      return h('div', { class: 'modeling-params' }, createModelingParts(store), createModelingSteps(store));
    case 'viewing':
      return viewingParameters(store);
    case 'projection':
      return projectionParameters(store);
    case 'viewport':
      return viewportParameters(store);
  }
}
