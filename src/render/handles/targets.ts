/**
 * What the handles of the world and view views do: the view volume's handles
 * (n, f, θ_fovy, a; the faces of a box), and in the world view the eye and
 * the target. Each turns a drag into a document patch through the Editor.
 */
import { transform, type Mat4, type Vec3 } from '../../core/math/mat4';
import { applyHandle, dragHit, handlesOf } from '../../core/volume/handles';
import { selectedProjection, type PipelineParams } from '../../core/pipeline/pipeline';
import type { ProjectionParams } from '../../core/pipeline/projection';
import type { DragTarget } from './dragHandles';
import type { Editor } from './editor';
import type { P3 } from '../primitives';

/** One colour per role, none shared with the axes, the faces or the probe marker. */
export const HANDLE_COLORS: Record<string, string> = {
  near: '#06b6d4',
  far: '#1e3a8a',
  fovy: '#c026d3',
  aspect: '#f59e0b',
  left: '#c026d3',
  right: '#c026d3',
  bottom: '#f59e0b',
  top: '#f59e0b',
  eye: '#7c3aed',
  target: '#0d9488',
};

const fmt = (v: number) => String(Number(v.toPrecision(4))).replace('-', '−');
const xyz = (m: Mat4, p: Vec3, w: number): P3 => {
  const [x, y, z] = transform(m, [p[0], p[1], p[2], w]);
  return [x, y, z];
};

/** The value a handle changes, for its label. */
function handleValue(q: ProjectionParams, id: string): number {
  const params = (q.kind === 'perspective'
    ? q.perspective
    : q.kind === 'orthographic'
      ? q.orthographic
      : q.frustum) as unknown as Record<string, number>;
  const key = {
    near: 'near',
    far: 'far',
    fovy: 'fovyDeg',
    aspect: 'aspect',
    left: 'left',
    right: 'right',
    bottom: 'bottom',
    top: 'top',
  }[id]!;
  return params[key]!;
}

/**
 * Handles on the view volume. `spaceFromView` places them in the view's
 * space (M_world→view⁻¹ in the world view, I in the view view);
 * `viewFromSpace` takes the pointer's ray back into view space.
 */
export function volumeTargets(
  params: PipelineParams,
  spaceFromView: Mat4,
  viewFromSpace: Mat4,
  editor: Editor,
): DragTarget[] {
  if (params.projection.matrix) return []; // a typed projection has no parameters to drag
  const q = selectedProjection(params.projection);
  return handlesOf(q).map((h) => ({
    at: xyz(spaceFromView, h.point, 1),
    color: HANDLE_COLORS[h.id]!,
    drag(origin, dir) {
      const hit = dragHit(h, xyz(viewFromSpace, origin, 1), xyz(viewFromSpace, dir, 0));
      if (!hit) return { label: `${h.symbol} = ${fmt(handleValue(q, h.id))}` };
      const next = applyHandle(q, h.id, hit);
      const body =
        next.kind === 'perspective'
          ? { perspective: next.perspective }
          : next.kind === 'orthographic'
            ? { orthographic: next.orthographic }
            : { frustum: next.frustum };
      const problems = editor.edit({ projection: { kind: next.kind, ...body, matrix: null } }, true);
      const unit = h.id === 'fovy' ? '°' : '';
      return {
        label: `${h.symbol} = ${fmt(handleValue(next, h.id))}${unit}`,
        problem: problems[0],
        at: xyz(spaceFromView, hit, 1),
      };
    },
    end: () => editor.commit(),
  }));
}

/** The eye and the target in the world view, dragged in the plane facing the observer. */
export function cameraTargets(params: PipelineParams, eye: P3, editor: Editor): DragTarget[] {
  const point = (key: 'eye' | 'target', at: P3, color: string): DragTarget => ({
    at,
    color,
    drag(origin, dir, forward) {
      // The plane through the handle's start, facing the observer: the point under the pointer in it.
      const denom = forward[0] * dir[0] + forward[1] * dir[1] + forward[2] * dir[2];
      if (Math.abs(denom) < 1e-9) return { label: key };
      const s =
        (forward[0] * (at[0] - origin[0]) + forward[1] * (at[1] - origin[1]) + forward[2] * (at[2] - origin[2])) /
        denom;
      const hit: P3 = [origin[0] + s * dir[0], origin[1] + s * dir[1], origin[2] + s * dir[2]];
      const problems = editor.edit({ viewing: { [key]: hit, matrix: null } }, true);
      return { label: `${key} = (${hit.map(fmt).join(', ')})`, problem: problems[0], at: hit };
    },
    end: () => editor.commit(),
  });
  return [
    point('eye', eye, HANDLE_COLORS.eye!),
    point(
      'target',
      [params.viewing.target[0], params.viewing.target[1], params.viewing.target[2]],
      HANDLE_COLORS.target!,
    ),
  ];
}
