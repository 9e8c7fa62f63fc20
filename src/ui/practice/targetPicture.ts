/**
 * A practice exercise's target picture: the window's rectangle, the model's
 * edges where the right scene puts them (solid), and where the student's
 * scene puts them now (dashed), window y up (OpenGL) or down. The repair
 * exercise's (a matrix fixed) and the shader exercise's (a shader fixed).
 */
import { API_INFO } from '../../core/pipeline/conventions';
import { modelById, type Model, type ModelId } from '../../core/models/models';
import type { Picture } from '../../core/models/picture';
import type { PipelineParams } from '../../core/pipeline/pipeline';
import { h } from '../dom';

const SVG = 'http://www.w3.org/2000/svg';
const svg = (name: string, attrs: Record<string, string | number>) => {
  const el = document.createElementNS(SVG, name);
  for (const [k, v] of Object.entries(attrs)) el.setAttribute(k, String(v));
  return el;
};

/**
 * The model's edges as index pairs: each triangle side once, leaving out a
 * side between two triangles of one flat face (the diagonals a quad is cut by).
 */
function edgesOf(m: Model): [number, number][] {
  const { triangles: t, vertices: v } = m;
  const normal = (k: number): [number, number, number] => {
    const [a, b, c] = [t[k]! * 3, t[k + 1]! * 3, t[k + 2]! * 3];
    const u = [v[b]! - v[a]!, v[b + 1]! - v[a + 1]!, v[b + 2]! - v[a + 2]!],
      w = [v[c]! - v[a]!, v[c + 1]! - v[a + 1]!, v[c + 2]! - v[a + 2]!];
    const n: [number, number, number] = [
      u[1]! * w[2]! - u[2]! * w[1]!,
      u[2]! * w[0]! - u[0]! * w[2]!,
      u[0]! * w[1]! - u[1]! * w[0]!,
    ];
    const l = Math.hypot(...n) || 1;
    return [n[0] / l, n[1] / l, n[2] / l];
  };
  const sides = new Map<string, { pair: [number, number]; normals: [number, number, number][] }>();
  for (let k = 0; k < t.length; k += 3) {
    const n = normal(k);
    for (const [a, b] of [
      [t[k]!, t[k + 1]!],
      [t[k + 1]!, t[k + 2]!],
      [t[k + 2]!, t[k]!],
    ] as const) {
      const key = a < b ? `${a},${b}` : `${b},${a}`;
      const side = sides.get(key) ?? { pair: [a, b], normals: [] };
      side.normals.push(n);
      sides.set(key, side);
    }
  }
  const flat = (ns: [number, number, number][]) =>
    ns.length === 2 && ns[0]![0] * ns[1]![0] + ns[0]![1] * ns[1]![1] + ns[0]![2] * ns[1]![2] > 0.999;
  return [...sides.values()].filter((s) => !flat(s.normals)).map((s) => s.pair);
}

export interface TargetPicture {
  element: HTMLElement;
  /** Draw where the student's scene puts the model now. */
  draw(now: Picture | null): void;
}

export function targetPicture(
  params: PipelineParams,
  model: ModelId,
  target: Picture | null,
  now: Picture | null,
  label: string,
  legend: string,
): TargetPicture {
  const vp = params.viewport;
  const edges = edgesOf(modelById(model));
  const yDown = API_INFO[params.api ?? 'opengl'].windowYDown;
  const pad = 0.08 * Math.max(vp.width, vp.height);
  const picture = svg('svg', {
    class: 'practice-picture',
    viewBox: `${vp.x - pad} ${-pad} ${vp.width + 2 * pad} ${vp.height + 2 * pad}`,
    role: 'img',
    'aria-label': label,
  });
  picture.append(svg('rect', { x: vp.x, y: 0, width: vp.width, height: vp.height, class: 'window' }));
  const y = (v: number) => (yDown ? v - vp.y : vp.height - (v - vp.y));
  const lines = (pic: Picture | null, cls: string) => {
    const g = svg('g', { class: cls });
    if (pic)
      for (const [a, b] of edges)
        if (pic[a] && pic[b])
          g.append(svg('line', { x1: pic[a]![0], y1: y(pic[a]![1]), x2: pic[b]![0], y2: y(pic[b]![1]) }));
    return g;
  };
  let drawn = lines(now, 'now');
  picture.append(lines(target, 'target'), drawn);
  return {
    element: h(
      'figure',
      { class: 'practice-target' },
      picture,
      h('figcaption', { class: 'note practice-legend' }, legend),
    ),
    draw(next) {
      const g = lines(next, 'now');
      drawn.replaceWith(g);
      drawn = g;
    },
  };
}
