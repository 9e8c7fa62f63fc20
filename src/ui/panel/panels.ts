/**
 * The panels that teach beside the views: the probe table, the worked
 * arithmetic, the depth plot, the pipeline strip with its editors, the
 * composites, the common mistakes, the guided tour and practice. They are not needed
 * for the first frame, so main.ts loads this module (its own chunk) right
 * after it, and puts them in their places.
 */
import { computed, type Signal } from '@preact/signals-core';
import type { Display } from '../../state/display';
import type { Store } from '../../state/store';
import { createComposites } from './composites';
import { createDepthPlot } from './depthPlot';
import { createMistakes } from './mistakes';
import { createPractice } from '../practice/practice';
import { createPracticeLauncher } from '../practice/practiceLauncher';
import { createClassCard } from '../classroom/classCard';
import { createProbeTable } from './probeTable';
import { createStrip } from './strip';
import { createTour } from './tour';
import { createWorkedArithmetic } from './worked';
import { createShaderCard } from '../shader/shaderCard';
import type { Panel } from './panel';
import { cardWithSight, fillNow } from './sight';

export { linkCardsToViews } from './linkCards';
export { fillCardsInSight } from './sight';
import { practiceApiOf } from '../practice/practiceApi';

/**
 * Each card updates in the views' frame while in sight and after it
 * otherwise (sight.ts). `panel` is the panel they go in (panel.ts): the
 * tour opens it on the step's stage card.
 */
export function createPanels(
  store: Store,
  display: Signal<Display>,
  root: HTMLElement,
  panel: Pick<Panel, 'open' | 'body'>,
) {
  const practice = createPractice(
    store,
    display,
    () => (panel.open.value = true),
    (space) => root.querySelector<HTMLElement>(`.view[data-space="${space}"]`),
  );
  const tour = createTour(root, (card) => {
    panel.open.value = true;
    // At the top of the panel, under the tour's own text (filled first, if it was not yet: sight.ts).
    if (card) {
      fillNow(card);
      card.scrollIntoView({ block: 'nearest' });
    } else panel.body.scrollTop = 0;
  });
  const classroom = createClassCard(store, display, () => (panel.open.value = true), practice, tour.step, root);
  // pipeline.practice and pipeline.classroom come with the panels (src/ui/practice/practiceApi.ts, src/ui/classroom/classCard.ts).
  if (typeof window.pipeline === 'object') {
    window.pipeline.practice = practiceApiOf(practice);
    window.pipeline.classroom = classroom.api;
  }
  const p = {
    probe: cardWithSight(() => createProbeTable(store)),
    // (These two are filled when they are needed, sight.ts.)
    worked: createWorkedArithmetic(store),
    depth: createDepthPlot(store),
    strip: [cardWithSight(() => createStrip(store, display))],
    composites: cardWithSight(() =>
      createComposites(
        store,
        computed(() => display.value.order),
      ),
    ),
    mistakes: cardWithSight(() => createMistakes(store)),
    practice,
    practiceLauncher: createPracticeLauncher(
      () => store.model.peek().id,
      (value) => practice.madeInPanel(value),
    ),
    classCard: classroom.element,
    shader: cardWithSight(() => createShaderCard(store)),
    tour,
  };
  /** The cards in the panel's order, top to bottom. */
  const cards = [
    p.practice.element,
    p.tour.element,
    p.practiceLauncher,
    p.classCard,
    p.probe,
    ...p.strip,
    p.shader,
    p.worked,
    p.depth,
    p.composites,
    p.mistakes,
  ];
  return { ...p, cards };
}
