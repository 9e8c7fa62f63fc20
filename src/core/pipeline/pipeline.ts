/**
 * The pipeline for a set of parameters: the stage matrices, their
 * composites, determinants and the handedness of each space, and the trace of
 * one point through all six spaces. Pure functions of validated parameters.
 */
import {
  determinant,
  fitsGpu,
  fromRows,
  identity,
  invert,
  multiply,
  transform,
  type Mat4,
  type Rows,
  type Vec3,
} from '../math/mat4';
import { worldFromObjectSteps, type ModelingStep } from './modeling';
import { validateParts, worldFromEachPart, type Part } from '../parts/parts';
import { ndcFromClip } from './division';
import {
  clipFromViewOf,
  type DepthConvention,
  type FrustumBounds,
  type PerspectiveParams,
  type ProjectionKind,
  type ProjectionParams,
} from './projection';
import { flipIf, type Handedness, type Space, type Stage } from './spaces';
import {
  validateAffineRows,
  validateBounds,
  validateRows,
  validateLookAt,
  validatePerspective,
  validateSteps,
  validateViewport,
  type Problem,
} from './validate';
import { cameraAxesLookAt, viewFromWorldRT, worldFromViewRT, type CameraAxes, type LookAtParams } from './viewing';
import { screenFromNdc, type ViewportParams } from './viewport';
import { conventionOf, type Convention, type GraphicsApi } from './conventions';

export type { ProjectionKind } from './projection';

/** Everything the pipeline depends on (the document state carries exactly this). */
export interface PipelineParams {
  /** The own steps of the part the pipeline is of, S₁ · S₂ · … · Sₖ in written order (modeling.ts). */
  modeling: { steps: readonly ModelingStep[] };
  /**
   * The scene's parts (parts.ts), when it has them; `part` is the one the
   * pipeline is of, whose own steps are `modeling`. Without them the scene is
   * one part, and M_object→world is `modeling`'s product.
   */
  parts?: readonly Part[];
  part?: number;
  /** look-at parameters; `matrix`, when not null, is a typed M_world→view used instead. */
  viewing: LookAtParams & { matrix: Rows | null };
  projection: {
    kind: ProjectionKind;
    /** A typed M_projection used instead of the parameters, when not null. */
    matrix: Rows | null;
    perspective: PerspectiveParams;
    orthographic: FrustumBounds;
    frustum: FrustumBounds;
    /** The far plane at infinity (perspective and frustum; an orthographic box ignores it). Default false. */
    infiniteFar?: boolean;
  };
  depth: DepthConvention;
  viewport: ViewportParams;
  /** Whose conventions (conventions.ts): NDC y and the window's origin. Default OpenGL. */
  api?: GraphicsApi;
}

export interface Pipeline {
  /** M_object→world = M_parent→world · M_object→parent */
  worldFromObject: Mat4;
  /** M_object→parent: the part's own steps, in its parent's frame (M_object→world for a part with no parent). */
  parentFromObject: Mat4;
  /** M_parent→world: the product of the part's ancestors' own steps, root first (I for a part with no parent). */
  worldFromParent: Mat4;
  /** M_object→world of each part of the scene, index for index (one part: [worldFromObject]). */
  worldFromEachPart: Mat4[];
  /** M_world→view */
  viewFromWorld: Mat4;
  /** The camera placement [R t; 0ᵀ 1] = M_world→view⁻¹ */
  worldFromView: Mat4;
  /** The camera axes, the columns of R (world coordinates). */
  cameraAxes: CameraAxes;
  /** M_projection */
  clipFromView: Mat4;
  /** M_viewport */
  screenFromNdc: Mat4;
  /** Model-view matrix M_world→view · M_object→world */
  viewFromObject: Mat4;
  /** M_projection · M_world→view */
  clipFromWorld: Mat4;
  /** M_projection · M_world→view · M_object→world */
  clipFromObject: Mat4;
  /**
   * Inverse projection, for un-projecting the NDC cube into view space (with an infinite far plane: of the projection
   * with its far plane at f, so that the volume can be drawn, to f).
   */
  viewFromClip: Mat4;
  /** Inverse of P · V, for un-projecting the NDC cube into world space (drawn to f, as viewFromClip). */
  worldFromClip: Mat4;
  /** The depth range and reversal, the API's axes and the far plane. */
  depth: Convention;
  /** Determinant of each stage's matrix (the division has none: its entry is the sign it keeps, +1). */
  det: Record<Stage, number>;
  /** Handedness of each space's coordinate frame, with world right-handed by definition. */
  handedness: Record<Space, Handedness>;
  /** The model's own (right-handed) frame as it appears in world space: left when det M < 0 (a reflection). */
  modelFrameInWorld: Handedness;
}

export type PipelineResult = { ok: true; pipeline: Pipeline } | { ok: false; problems: Problem[] };

/** All problems with a set of parameters (empty when they are valid). */
export function validateParams(p: PipelineParams): Problem[] {
  const out: Problem[] = [];
  validateSteps(p.modeling.steps, out);
  // (The pipeline's own part is `modeling`, checked above; each other part's messages name it.)
  if (p.parts) validateParts(p.parts, p.part ?? 0, out);
  if (p.viewing.matrix)
    validateAffineRows(
      p.viewing.matrix,
      'M_world→view',
      'the viewing matrix moves the world in front of the camera; projecting comes next',
      out,
      'viewing.matrix',
    );
  else validateLookAt(p.viewing, out);
  if (p.projection.matrix) validateRows(p.projection.matrix, 'M_projection', out, 'projection.matrix');
  // Every kind's parameters, not only the chosen one's: switching the kind must always give a valid projection.
  validatePerspective(p.projection.perspective, out);
  validateBounds(p.projection.orthographic, false, out, 'projection.orthographic');
  validateBounds(p.projection.frustum, true, out, 'projection.frustum');
  validateViewport(p.viewport, out);
  return out;
}

/**
 * The conventions the parameters ask for: the API's axes, the depth setting, the far plane (at infinity for
 * perspective and frustum only).
 */
export function conventionOfParams(p: PipelineParams): Convention {
  return conventionOf(
    p.api ?? 'opengl',
    p.depth,
    p.projection.infiniteFar === true && p.projection.kind !== 'orthographic',
  );
}

/** Whether M_viewport negates y: the window's y runs against NDC's (Direct3D, Metal, WebGPU). */
export const viewportFlipsY = (c: Convention): boolean => c.windowYDown !== c.ndcYDown;

/** The far distance of the selected parameter set (what an infinite far plane keeps for drawing). */
export const selectedFar = (projection: PipelineParams['projection']): number =>
  projection.kind === 'perspective'
    ? projection.perspective.far
    : projection.kind === 'frustum'
      ? projection.frustum.far
      : projection.orthographic.far;

/** The projection the parameters select: its kind and that kind's parameter set. */
export function selectedProjection(projection: PipelineParams['projection']): ProjectionParams {
  switch (projection.kind) {
    case 'perspective':
      return { kind: 'perspective', perspective: projection.perspective };
    case 'orthographic':
      return { kind: 'orthographic', orthographic: projection.orthographic };
    case 'frustum':
      return { kind: 'frustum', frustum: projection.frustum };
  }
}

/** The pipeline of valid parameters, or the problems that stop it. Never yields a non-finite matrix. */
export function computePipeline(p: PipelineParams): PipelineResult {
  const problems = validateParams(p);
  if (problems.length) return { ok: false, problems };

  const parentFromObject = worldFromObjectSteps(p.modeling.steps);
  const part = p.part ?? 0;
  // (The pipeline's part is placed by `modeling`, and so are its children.)
  const parts = p.parts?.map((q, i) => (i === part ? { ...q, modeling: p.modeling } : q));
  const eachPart = parts ? worldFromEachPart(parts) : [parentFromObject];
  const parent = parts?.[part]?.parent ?? null;
  const worldFromParent = parent === null ? identity() : eachPart[parent]!;
  const worldFromObject = eachPart[part]!;
  let viewFromWorld: Mat4, worldFromView: Mat4 | null, cameraAxes: CameraAxes;
  if (p.viewing.matrix) {
    // A typed view matrix: the camera's placement is its inverse, the camera axes its columns.
    viewFromWorld = fromRows(p.viewing.matrix);
    worldFromView = invert(viewFromWorld);
    const c = (j: number): Vec3 =>
      worldFromView ? [worldFromView[4 * j]!, worldFromView[4 * j + 1]!, worldFromView[4 * j + 2]!] : [0, 0, 0];
    cameraAxes = { x: c(0), y: c(1), z: c(2) };
  } else {
    cameraAxes = cameraAxesLookAt(p.viewing);
    viewFromWorld = viewFromWorldRT(cameraAxes, p.viewing.eye);
    worldFromView = worldFromViewRT(cameraAxes, p.viewing.eye);
  }
  if (!worldFromView) {
    return {
      ok: false,
      problems: [
        {
          path: 'viewing.matrix',
          message:
            'M_world→view is singular (det = 0): it flattens the world, and no camera position gives it. Make its 3 × 3 part invertible.',
        },
      ],
    };
  }
  const convention = conventionOfParams(p);
  const infinite = convention.infiniteFar && !p.projection.matrix;
  const clipFromView = p.projection.matrix
    ? fromRows(p.projection.matrix)
    : clipFromViewOf(selectedProjection(p.projection), convention);
  // The window's y runs against NDC's where one of them points down (Direct3D, Metal, WebGPU): M_viewport negates y.
  const screen = screenFromNdc(p.viewport, p.depth.range, viewportFlipsY(convention));
  const viewFromObject = multiply(viewFromWorld, worldFromObject);
  const clipFromWorld = multiply(clipFromView, viewFromWorld);
  const clipFromObject = multiply(clipFromView, viewFromObject);
  // An infinite far plane has no far corners: the volume is drawn to f.
  const shownClipFromView = infinite
    ? clipFromViewOf(selectedProjection(p.projection), { ...convention, infiniteFar: false })
    : clipFromView;
  const viewFromClip = invert(shownClipFromView);
  const worldFromClip = invert(multiply(shownClipFromView, viewFromWorld));

  if (!viewFromClip && p.projection.matrix) {
    return {
      ok: false,
      problems: [
        {
          path: 'projection.matrix',
          message:
            'M_projection is singular (det = 0): it squashes space flat, so there is no view volume and nothing to ' +
            'divide. Make it invertible.',
        },
      ],
    };
  }
  // Every matrix the views draw with goes to the GPU's 32-bit floats.
  if (
    !viewFromClip ||
    !worldFromClip ||
    ![...eachPart, viewFromWorld, clipFromView, screen, clipFromObject, viewFromClip, worldFromClip].every(fitsGpu)
  ) {
    return {
      ok: false,
      problems: [
        {
          path: 'projection',
          message:
            'These values give numbers too large or too small to compute with. Move them closer to ordinary sizes.',
        },
      ],
    };
  }

  const det: Record<Stage, number> = {
    modeling: determinant(worldFromObject),
    viewing: determinant(viewFromWorld),
    projection: determinant(clipFromView),
    division: 1,
    viewport: determinant(screen),
  };
  const world: Handedness = 'right';
  const view = flipIf(world, det.viewing);
  const clip = flipIf(view, det.projection);
  // The division keeps orientation: the Jacobian of view → NDC has det(P)/w⁴, the sign of det P.
  const ndc = clip;
  const handedness: Record<Space, Handedness> = {
    object: 'right',
    world,
    view,
    clip,
    ndc,
    screen: flipIf(ndc, det.viewport),
  };

  return {
    ok: true,
    pipeline: {
      worldFromObject,
      parentFromObject,
      worldFromParent,
      worldFromEachPart: eachPart,
      viewFromWorld,
      worldFromView,
      cameraAxes,
      clipFromView,
      screenFromNdc: screen,
      viewFromObject,
      clipFromWorld,
      clipFromObject,
      viewFromClip,
      worldFromClip,
      depth: convention,
      det,
      handedness,
      modelFrameInWorld: flipIf('right', det.modeling),
    },
  };
}

/**
 * The pipeline as it places part i of the scene: its M_object→world from
 * `worldFromEachPart`, and the products that follow from it (V · M, P · V · M);
 * the camera, projection and viewport are the scene's.
 */
export function pipelineOfPart(pl: Pipeline, i: number): Pipeline {
  const worldFromObject = pl.worldFromEachPart[i]!;
  if (worldFromObject === pl.worldFromObject) return pl;
  const viewFromObject = multiply(pl.viewFromWorld, worldFromObject);
  return { ...pl, worldFromObject, viewFromObject, clipFromObject: multiply(pl.clipFromView, viewFromObject) };
}

/** One point in all six spaces. NDC and screen are null when w ≤ 0 (behind the eye). */
export interface Trace {
  object: [number, number, number, number];
  world: [number, number, number, number];
  view: [number, number, number, number];
  clip: [number, number, number, number];
  ndc: [number, number, number] | null;
  /** Window x, y in pixels and window depth. */
  screen: [number, number, number] | null;
}

/** The trace of an object-space point p through the pipeline: p → M p → V M p → P V M p → ÷w → viewport. */
export function trace(pl: Pipeline, p: Vec3): Trace {
  return traceWithClip(pl, p, null);
}

/**
 * The trace of p when its clip coordinates are given (the student's vertex
 * shader made them, gl_Position): object, world and view as the matrices
 * give them, then the given clip position through the same division and
 * viewport as P V M p would go (null: P V M p itself).
 */
export function traceWithClip(pl: Pipeline, p: Vec3, given: ArrayLike<number> | null): Trace {
  const object: [number, number, number, number] = [p[0], p[1], p[2], 1];
  const world = transform(pl.worldFromObject, object);
  const view = transform(pl.viewFromWorld, world);
  const clip: [number, number, number, number] = given
    ? [given[0]!, given[1]!, given[2]!, given[3]!]
    : transform(pl.clipFromView, view);
  const div = ndcFromClip(clip);
  if (div.kind === 'behind-eye') return { object, world, view, clip, ndc: null, screen: null };
  const [sx, sy, sz] = transform(pl.screenFromNdc, [div.ndc[0], div.ndc[1], div.ndc[2], 1]);
  return { object, world, view, clip, ndc: div.ndc, screen: [sx, sy, sz] };
}
