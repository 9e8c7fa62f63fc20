/**
 * The handles a view holds: the view volume's (world and view space), the
 * camera's eye and target and the model's gizmo (world space). Loaded after
 * the first frame, which draws no handle: they show only while a view is
 * hovered or focused.
 */
import type { Camera, Object3D } from 'three';
import { identity } from '../../core/math/mat4';
import type { Pipeline, PipelineParams } from '../../core/pipeline/pipeline';
import type { P3 } from '../primitives';
import { DragHandles } from './dragHandles';
import type { Editor } from './editor';
import { ModelGizmo } from './modelGizmo';
import { cameraTargets, volumeTargets } from './targets';

/** What a view gives its handles. */
export interface HandleHost {
  element: HTMLElement;
  surface: HTMLElement;
  camera: Camera;
  /** The observer's controls, off while a handle is dragged. */
  orbit: { enabled: boolean };
  /** The group they live in (its matrix is the view's display transform). */
  content: Object3D;
  changed: () => void;
  editor: Editor;
}

export interface ViewHandles {
  /** `selectedStep`: the modeling step the panel has chosen (the world view's gizmo edits it), or null. */
  update(params: PipelineParams, pipeline: Pipeline, eye: P3, selectedStep?: number | null): void;
  dispose(): void;
}

/** World space: the volume's handles through (P·V)⁻¹, the eye and target, and the gizmo on the model. */
export function worldHandles(h: HandleHost): ViewHandles {
  const handles = new DragHandles(h.element, h.surface, h.camera, h.orbit, h.content, h.changed);
  const gizmo = new ModelGizmo(h.camera, h.element, h.surface, h.content, h.orbit, h.editor, h.changed);
  h.content.add(handles);
  return {
    update(params, p, eye, selectedStep = null) {
      handles.setTargets([
        ...volumeTargets(params, p.worldFromView, p.viewFromWorld, h.editor),
        ...cameraTargets(params, eye, h.editor),
      ]);
      gizmo.update(params, selectedStep);
    },
    dispose() {
      handles.dispose();
      gizmo.dispose();
    },
  };
}

/** View space: the volume's handles, where the volume is. */
export function eyeHandles(h: HandleHost): ViewHandles {
  const handles = new DragHandles(h.element, h.surface, h.camera, h.orbit, h.content, h.changed);
  h.content.add(handles);
  return {
    update: (params) => handles.setTargets(volumeTargets(params, identity(), identity(), h.editor)),
    dispose: () => handles.dispose(),
  };
}
