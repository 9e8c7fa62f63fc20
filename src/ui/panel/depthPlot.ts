/**
 * Depth: z_ndc and window depth against the distance −z_view for the current
 * projection, and what a 16- or 24-bit depth buffer can tell apart there.
 * Drawn as SVG from the core's samples.
 */
import { panelEffect } from '../../state/deferred';
import { depthCurve, depthResolution, viewDepthExtent } from '../../core/volume/depth';
import type { Store } from '../../state/store';
import { h, patchChildren, setAttr, setText } from '../dom';
import { formatNumber } from '../format';
import { cardFilledLater } from './sight';

const SVG = 'http://www.w3.org/2000/svg';
const W = 360,
  H = 200,
  PAD = { l: 40, r: 12, t: 12, b: 30 };

function svg<K extends keyof SVGElementTagNameMap>(
  tag: K,
  attrs: Record<string, string | number>,
  text?: string,
): SVGElementTagNameMap[K] {
  const el = document.createElementNS(SVG, tag);
  for (const [k, v] of Object.entries(attrs)) el.setAttribute(k, String(v));
  if (text !== undefined) el.textContent = text;
  return el;
}

/** A length in scene units, readable: 3 significant digits, or scientific when tiny. */
function length(v: number): string {
  if (!Number.isFinite(v)) return '∞';
  return v < 1e-3 ? v.toExponential(2).replace('-', '−') : formatNumber(Number(v.toPrecision(3)), 6);
}

export function createDepthPlot(store: Store): HTMLElement {
  const shell = h(
    'details',
    { class: 'depth', open: false },
    h('summary', {}, 'Depth: z_ndc, window depth and the depth buffer'),
  );
  // (Filled when it is needed, or opened: sight.ts.)
  return cardFilledLater(shell, (details) => fillDepthPlot(details, store));
}

/** The plot, its caption and its table of depth resolutions, following the pipeline and the probe. */
function fillDepthPlot(details: HTMLElement, store: Store): void {
  const plot = svg('svg', { viewBox: `0 0 ${W} ${H}`, class: 'depth-plot', role: 'img' });
  const table = h('table', { class: 'depth-steps' });
  const caption = h('p', { class: 'note' });
  panelEffect(() => {
    const pl = store.pipeline.value;
    const probeZ = store.probe.value.view[2];
    const samples = depthCurve(pl);
    const [n, f] = viewDepthExtent(pl);
    const ys = samples.flatMap((s) => [s.zNdc, s.depth]);
    const y0 = Math.min(0, ...ys),
      y1 = Math.max(1, ...ys);
    const X = (d: number) => PAD.l + ((d - n) / (f - n || 1)) * (W - PAD.l - PAD.r);
    const Y = (v: number) => H - PAD.b - ((v - y0) / (y1 - y0 || 1)) * (H - PAD.t - PAD.b);
    const path = (pick: (s: (typeof samples)[number]) => number) =>
      samples.map((s, i) => `${i ? 'L' : 'M'}${X(-s.zView).toFixed(1)},${Y(pick(s)).toFixed(1)}`).join(' ');
    const kids: SVGElement[] = [
      svg('line', { x1: PAD.l, y1: H - PAD.b, x2: W - PAD.r, y2: H - PAD.b, class: 'axis' }),
      svg('line', { x1: PAD.l, y1: PAD.t, x2: PAD.l, y2: H - PAD.b, class: 'axis' }),
      svg('text', { x: PAD.l, y: H - 8, class: 'tick' }, `n = ${formatNumber(n, 3)}`),
      svg('text', { x: W - PAD.r, y: H - 8, class: 'tick end' }, `f = ${formatNumber(f, 3)}`),
      svg('text', { x: (W + PAD.l) / 2, y: H - 8, class: 'tick middle' }, 'distance −z_view'),
      svg('text', { x: PAD.l - 4, y: Y(y1) + 4, class: 'tick end' }, formatNumber(y1, 2)),
      svg('text', { x: PAD.l - 4, y: Y(y0) + 4, class: 'tick end' }, formatNumber(y0, 2)),
    ];
    if (y0 < 0) kids.push(svg('line', { x1: PAD.l, y1: Y(0), x2: W - PAD.r, y2: Y(0), class: 'grid' }));
    kids.push(
      svg('path', { d: path((s) => s.zNdc), class: 'curve ndc' }),
      svg('path', { d: path((s) => s.depth), class: 'curve window' }),
    );
    if (-probeZ >= n && -probeZ <= f)
      kids.push(svg('line', { x1: X(-probeZ), y1: PAD.t, x2: X(-probeZ), y2: H - PAD.b, class: 'probe' }));
    kids.push(
      svg('text', { x: W - PAD.r, y: H - PAD.b - 22, class: 'legend ndc end' }, 'z_ndc'),
      svg('text', { x: W - PAD.r, y: H - PAD.b - 8, class: 'legend window end' }, 'window depth'),
    );
    patchChildren(plot, kids);
    setAttr(
      plot,
      'aria-label',
      `Depth plot: z_ndc and window depth from the near plane at ${formatNumber(n, 3)} to the far plane at ${formatNumber(f, 3)}.`,
    );

    const at = [n, (n + f) / 2, f];
    patchChildren(table, [
      h(
        'tr',
        {},
        h('th', {}, 'Δz resolved at'),
        ...at.map((d, i) => h('th', {}, `${['n', 'middle', 'f'][i]} (${formatNumber(d, 3)})`)),
      ),
      ...[16, 24].map((bits) =>
        h(
          'tr',
          { 'data-bits': bits },
          h('th', {}, `${bits}-bit buffer`),
          ...at.map((d) => h('td', {}, length(depthResolution(pl, -d, bits)))),
        ),
      ),
    ]);
    const ortho = pl.clipFromView[11] === 0;
    setText(
      caption,
      ortho
        ? 'Orthographic: depth is linear in distance, so the depth buffer is equally precise everywhere.'
        : 'Perspective: z_ndc = (A z + B) / (−z) is a hyperbola, so most of the depth buffer is spent near the eye. ' +
            'Two surfaces closer than Δz get the same depth and flicker (z-fighting); a larger n makes Δz far away much smaller.',
    );
  });
  details.append(plot, caption, table);
}
