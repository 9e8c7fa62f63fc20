/**
 * The panels that teach beside the views: the probe table, the worked
 * arithmetic, the depth plot, the pipeline strip with its editors, the
 * composites, the common mistakes and the guided tour. They are not needed
 * for the first frame, so main.ts loads this module (its own chunk) right
 * after it, and puts them in their places.
 */
import { computed, type Signal } from '@preact/signals-core';
import type { Display } from '../../state/display';
import type { Store } from '../../state/store';
import { createComposites } from './composites';
import { createDepthPlot } from './depthPlot';
import { createMistakes } from './mistakes';
import { createProbeTable } from './probeTable';
import { createStrip } from './strip';
import { createTour } from './tour';
import { createWorkedArithmetic } from './worked';

export function createPanels(store: Store, display: Signal<Display>, root: HTMLElement) {
  return {
    probe: createProbeTable(store),
    worked: createWorkedArithmetic(store),
    depth: createDepthPlot(store),
    strip: [createStrip(store, display), createComposites(store, computed(() => display.value.order)), createMistakes(store)],
    tour: createTour(root),
  };
}
