/** What a view is given to draw: the core's pipeline and what the store says about the scene (src/render/views/spaceView.ts). */
import type { BufferGeometry } from 'three';
import type { Model } from '../../core/models/models';
import type { Pipeline, PipelineParams, Trace } from '../../core/pipeline/pipeline';
import type { ClippedMesh } from '../../core/volume/clipMesh';
import type { CheckerMode } from '../checkerFloor';
import type { OtherPart, StepsView } from '../../state/store';

/** A part besides the one in hand, as the views draw it (its geometry holds the shader's gl_Position, when there is one). */
export interface PartDrawing extends OtherPart {
  geometry: BufferGeometry;
}

/** Everything a view draws from, for one frame. */
export interface ViewContext {
  pipeline: Pipeline;
  model: Model;
  geometry: BufferGeometry;
  probe: Trace;
  /** The document's parameters, for the handles that edit them. */
  params: PipelineParams;
  /** The model clipped in clip space (null for models too large to clip on the CPU). */
  clipped: ClippedMesh | null;
  /** Show the wrong order: divide by w before clipping. */
  divideFirst: boolean;
  /** The checkerboard floor in the camera's image. */
  checker: CheckerMode;
  /** The z-fighting demonstration in the camera's image. */
  zFight: boolean;
  /** Traces of every vertex, for numbered models only (else empty). */
  vertexTraces: Trace[];
  /** Practice: the screen view hides the model (store.blind). */
  blind: boolean;
  /** What the student's vertex shader wrote to gl_Position, x y z w per vertex (store.shaderClip; null: the matrices). */
  shaderClip: Float32Array | null;
  /** How the world view shows the modeling steps (store.steps). */
  steps: StepsView;
  /** The scene's other parts (none in a scene of one part). */
  otherParts: readonly PartDrawing[];
}
