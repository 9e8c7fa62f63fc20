/**
 * The pipeline strip: object —M→ world —V→ view —P→ clip —÷w→ NDC —viewport→ screen.
 * Each stage shows its name, where it runs, its output space and that
 * space's handedness, the determinant of its matrix, and its editor: the
 * matrix in rows with typed cells and the parameters that make it.
 */
import { effect } from '@preact/signals-core';
import { SPACE_INFO, STAGES, STAGE_INFO, type Stage } from '../core/spaces';
import type { Store } from '../state/store';
import { h, setText } from './dom';
import { formatNumber } from './format';
import { createStageEditor } from './stageEditors';

export function createStrip(store: Store): HTMLElement {
  const hands = new Map<Stage, HTMLElement>();
  const dets = new Map<Stage, HTMLElement>();
  const strip = h('ol', { class: 'strip', 'aria-label': 'The pipeline, stage by stage' });
  const spaceChip = (title: string) => h('li', { class: 'strip-space', 'aria-hidden': 'true' }, title);

  strip.append(spaceChip('object'));
  STAGES.forEach((stage, k) => {
    const info = STAGE_INFO[stage];
    const hand = h('span', { class: 'hand' });
    hands.set(stage, hand);
    const body: Node[] = [];
    if (stage === 'division') {
      body.push(
        h('p', { class: 'division' }, '(x, y, z)', h('sub', {}, 'ndc'), ' = (x, y, z)', h('sub', {}, 'clip'), ' / w', h('sub', {}, 'clip')),
        h('p', { class: 'note' }, 'Not a matrix: each point is divided by its own w. Points with w ≤ 0 are behind the eye.'),
      );
    } else {
      const editor = createStageEditor(stage, store);
      const det = h('p', { class: 'det' });
      dets.set(stage, det);
      body.push(editor.matrix, det, editor.details);
    }
    strip.append(
      h(
        'li',
        { class: 'stage', 'data-stage': stage },
        h('h3', {}, `${k + 1} · ${info.title}`, ' ', h('span', { class: 'symbol' }, stage === 'division' ? '÷ w' : info.symbol)),
        h('p', { class: 'where' }, `Runs in: ${info.where}`),
        h('p', { class: 'output' }, `Output: ${SPACE_INFO[info.to].title.replace(/ \(.*\)/, '')}, `, hand),
        ...body,
      ),
      spaceChip(info.to === 'ndc' ? 'NDC' : info.to),
    );
  });

  effect(() => {
    const p = store.pipeline.value;
    for (const [stage, el] of hands) setText(el, `${p.handedness[STAGE_INFO[stage].to]}-handed`);
    for (const [stage, el] of dets) {
      const d = p.det[stage];
      const what = d < 0 ? 'flips handedness' : d === 0 ? 'singular: flattens' : 'keeps handedness';
      setText(el, `det = ${formatNumber(d, 3)} · ${what}`);
      el.classList.toggle('flips', d < 0);
    }
  });
  return strip;
}
