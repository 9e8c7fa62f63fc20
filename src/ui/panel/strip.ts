/**
 * The pipeline strip: object —M→ world —V→ view —P→ clip —÷w→ NDC —viewport→ screen.
 * Each stage shows its name, where it runs, its output space and that
 * space's handedness, the determinant of its matrix, and its editor: the
 * matrix in rows with typed cells and the parameters that make it.
 */
import { computed, effect, type Signal } from '@preact/signals-core';
import { panelEffect } from '../../state/deferred';
import type { Display } from '../../state/display';
import type { ProjectionKind } from '../../core/pipeline/projection';
import {
  modelingFormulas,
  projectionFormulas,
  stageTex,
  stepsProduct as stepsProductTex,
  viewingFormulas,
  viewportFormulas,
} from '../../core/math/symbolic';
import { renderTex } from './tex';
import { cardFilledLater, fillNow } from './sight';
import { SPACE_INFO, STAGES, STAGE_INFO, type Stage } from '../../core/pipeline/spaces';
import type { Store } from '../../state/store';
import { h, setText } from '../dom';
import { formatNumber } from '../format';
import { createStageEditor } from './stageEditors';
import { createShaderNote } from '../shader/shaderNote';
import { conventionOfParams, viewportFlipsY } from '../../core/pipeline/pipeline';
import type { Convention } from '../../core/pipeline/conventions';

/** What each stage does, in a few sentences of our own. */
const EXPLAIN: Record<Stage, string> = {
  modeling:
    'Places the model in the world. A, the 3 × 3 part, rotates, scales, shears or mirrors it about the object’s ' +
    'origin; t then moves it. A direction (w = 0) is not moved by t.',
  viewing:
    'Moves the whole world so that the camera sits at the origin looking down −z, with +y up. It undoes the camera’s ' +
    'placement: R’s columns are the camera’s axes, t its position.',
  projection:
    'Takes the view volume (frustum or box) to the region −w ≤ x, y, z ≤ w of clip space. In perspective the last row ' +
    'copies −z into w, so the division to come makes far things small. Clipping happens here, before any division.',
  division:
    'The GPU divides x, y and z by w, for every vertex, and interpolates every varying as a/w and 1/w so that it ' +
    'stays perspective-correct. What was inside the volume now lies in the NDC box.',
  viewport:
    'Scales and shifts NDC to the window: x from −1…1 to s_x…s_x + w_s pixels, y to s_y…s_y + h_s (origin at the ' +
    'lower left), z to the depth range n_s…f_s.',
};

/** The symbolic form as plain text: shown until KaTeX has loaded, and if it cannot. */
function plainForm(stage: Stage, kind: ProjectionKind, depth: Convention): string {
  const grid =
    stage === 'modeling'
      ? modelingFormulas()
      : stage === 'viewing'
        ? viewingFormulas()
        : stage === 'projection'
          ? projectionFormulas(kind, depth)
          : stage === 'viewport'
            ? viewportFormulas(depth, viewportFlipsY(depth))
            : null;
  if (!grid) return '(x, y, z)_ndc = (x, y, z)_clip / w_clip';
  const fixed = (i: number, j: number) =>
    i === 3
      ? kind !== 'orthographic' && stage === 'projection'
        ? ['0', '0', '−1', '0'][j]!
        : j === 3
          ? '1'
          : '0'
      : '0';
  const rows = grid.map((r, i) => r.map((f, j) => (f ? f.replace(/ \(.*\)$/, '') : fixed(i, j))).join('  '));
  return `${STAGE_INFO[stage].symbol} = [ ${rows.join(' ; ')} ]`;
}

/** What a stage does, in the scene's conventions (the stage's card says it; a practice verdict that names a mistake of the stage too). */
export const stageExplanation = (stage: Stage, c: Convention): string =>
  stage === 'viewport' ? viewportText(c) : EXPLAIN[stage];

/** The viewport's explanation for the window's origin of the conventions. */
function viewportText(c: Convention): string {
  if (!c.windowYDown) return EXPLAIN.viewport;
  const how = c.ndcYDown
    ? 'NDC y already points down, so y_ndc = −1 lands on the top row'
    : 'NDC y points up, so M_viewport negates y: y_ndc = +1 lands on the top row';
  return (
    `Scales and shifts NDC to the window: x from −1…1 to s_x…s_x + w_s pixels, y to s_y…s_y + h_s counted down ` +
    `from the window’s upper-left corner (${how}), z to the depth range n_s…f_s.`
  );
}

/** Math or memory order for every matrix on the page (display.order, `order=memory` in the link). */
function orderToggle(display: Signal<Display>): HTMLElement {
  const options = [
    ['math', 'as written in math (row i of the matrix is row i)'],
    ['memory', 'as stored in memory (column-major: gl-matrix, three.js, GLSL; each line is a column, [k] its index)'],
  ] as const;
  const radios = options.map(([value, text]) => {
    const r = h('input', { type: 'radio', name: 'matrix-order', value, id: `matrix-order-${value}` });
    r.addEventListener('change', () => {
      if (r.checked) display.value = { ...display.peek(), order: value };
    });
    return { r, el: h('label', {}, r, ` ${text}`) };
  });
  panelEffect(() => {
    for (const { r } of radios) r.checked = r.value === display.value.order;
  });
  return h(
    'div',
    { class: 'radios matrix-order', role: 'radiogroup', 'aria-label': 'Show the matrices' },
    h('span', { class: 'note' }, 'Matrices:'),
    ...radios.map((x) => x.el),
  );
}

export function createStrip(store: Store, display: Signal<Display>): HTMLElement {
  const order = computed(() => display.value.order);
  // The symbolic forms change only with the projection's kind and the conventions.
  const texKey = computed(() => {
    const d = store.doc.value;
    return JSON.stringify([d.projection.kind, conventionOfParams(d)]);
  });
  const strip = h('ol', { class: 'strip', 'aria-label': 'The pipeline, stage by stage' });
  const spaceChip = (title: string) => h('li', { class: 'strip-space', 'aria-hidden': 'true' }, title);

  strip.append(spaceChip('object'));
  // Each stage's card is filled once it is needed (sight.ts), and then updates in the views' frame only while it
  // is in sight.
  const cards = STAGES.map((stage, k) => {
    const info = STAGE_INFO[stage];
    const shell = h(
      'li',
      { class: 'stage', 'data-stage': stage },
      h(
        'h3',
        {},
        `${k + 1} · ${info.title}`,
        ' ',
        h('span', { class: 'symbol' }, stage === 'division' ? '÷ w' : info.symbol),
      ),
    );
    strip.append(
      cardFilledLater(shell, (card) => fillStageCard(card, stage)),
      spaceChip(info.to === 'ndc' ? 'NDC' : info.to),
    );
    return shell;
  });
  // A stage chosen (the panel then shows its card alone) is filled before the frame that shows it.
  effect(() => {
    const st = display.value.stage;
    if (st !== null) fillNow(cards[STAGES.indexOf(st)]!);
  });

  /** The card's content under its heading: where it runs, its output, its symbolic form, what it does, its editor. */
  function fillStageCard(card: HTMLElement, stage: Stage): void {
    const info = STAGE_INFO[stage];
    const hand = h('span', { class: 'hand' });
    const symbolic = h('div', { class: 'symbolic', role: 'math' });
    const explain = h('p', { class: 'explain' }, EXPLAIN[stage]);
    const body: Node[] = [symbolic, explain];
    if (stage === 'modeling') body.splice(1, 0, stepsProduct(store));
    // The determinant of the stage's matrix (the division has none).
    let det: HTMLElement | null = null;
    if (stage === 'division') {
      body.push(
        h(
          'p',
          { class: 'note' },
          'Not a matrix: each point is divided by its own w. Points with w ≤ 0 are behind the eye.',
        ),
      );
    } else {
      const editor = createStageEditor(stage, store, order);
      det = h('p', { class: 'det' });
      // The stages the vertex shader runs: the student's own shader may draw something else.
      if (stage === 'modeling' || stage === 'viewing' || stage === 'projection') body.push(createShaderNote(store));
      body.push(editor.matrix, det, editor.details);
    }
    // (Made here, the card's effects follow its sight. Computed in the run, not in a `computed`: a computed that
    // an effect reads is worked out in the edit itself, to tell whether the effect must run.)
    panelEffect(() => {
      const p = store.pipeline.value;
      setText(hand, `${p.handedness[info.to]}-handed`);
      if (!det || stage === 'division') return;
      const d = p.det[stage];
      const what = d < 0 ? 'flips handedness' : d === 0 ? 'singular: flattens' : 'keeps handedness';
      setText(det, `det = ${formatNumber(d, 3)} · ${what}`);
      det.classList.toggle('flips', d < 0);
    });
    panelEffect(() => {
      const [kind, depth] = JSON.parse(texKey.value) as [ProjectionKind, Convention];
      renderTex(symbolic, stageTex(stage, kind, depth, viewportFlipsY(depth)), plainForm(stage, kind, depth));
      if (stage === 'viewport') setText(explain, viewportText(depth));
    });
    card.append(
      h('p', { class: 'where' }, `Runs in: ${info.where}`),
      h('p', { class: 'output' }, `Output: ${SPACE_INFO[info.to].title.replace(/ \(.*\)/, '')}, `, hand),
      ...body,
    );
  }

  return h('div', { class: 'strip-wrap' }, orderToggle(display), strip);
}

/** M as the product of its steps, in symbols and in numbers (the modeling card's editor has the matrix itself). */
function stepsProduct(store: Store): HTMLElement {
  const el = h('div', {
    class: 'symbolic steps-product',
    // (A long product scrolls: the keyboard must reach it.)
    tabindex: 0,
    role: 'math',
    'aria-label': 'M as the product of its steps',
  });
  panelEffect(() => {
    const { tex, plain } = stepsProductTex(store.doc.value.modeling.steps);
    renderTex(el, tex, plain);
  });
  return el;
}
