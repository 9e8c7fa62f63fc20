/**
 * The six spaces of the pipeline and the five stages between them, in the
 * handout's order and words.
 */
export const SPACES = ['object', 'world', 'view', 'clip', 'ndc', 'screen'] as const;
export type Space = (typeof SPACES)[number];

export type Handedness = 'right' | 'left';

export interface SpaceInfo {
  readonly id: Space;
  /** Title shown in the UI. */
  readonly title: string;
  /** Names of the three coordinates in readouts, as the space's own convention writes them. */
  readonly axes: readonly [string, string, string];
  /** The fourth coordinate shown in readouts ('1', 'w', or none for NDC and screen). */
  readonly fourth: '1' | 'w' | null;
}

export const SPACE_INFO: Readonly<Record<Space, SpaceInfo>> = {
  object: { id: 'object', title: 'Object space', axes: ['x', 'y', 'z'], fourth: '1' },
  world: { id: 'world', title: 'World space', axes: ['x', 'y', 'z'], fourth: '1' },
  view: { id: 'view', title: 'View (eye) space', axes: ['x', 'y', 'z'], fourth: '1' },
  clip: { id: 'clip', title: 'Clip space', axes: ['x', 'y', 'z'], fourth: 'w' },
  ndc: { id: 'ndc', title: 'NDC', axes: ['x', 'y', 'z'], fourth: null },
  screen: { id: 'screen', title: 'Screen (window) space', axes: ['x (px)', 'y (px)', 'depth'], fourth: null },
};

export const STAGES = ['modeling', 'viewing', 'projection', 'division', 'viewport'] as const;
export type Stage = (typeof STAGES)[number];

export interface StageInfo {
  readonly id: Stage;
  readonly title: string;
  readonly from: Space;
  readonly to: Space;
  /** The handout's symbol for the stage's matrix (the division has none). */
  readonly symbol: string;
  /** Where the stage runs on the GPU. */
  readonly where: string;
}

export const STAGE_INFO: Readonly<Record<Stage, StageInfo>> = {
  modeling: {
    id: 'modeling',
    title: 'Modeling',
    from: 'object',
    to: 'world',
    symbol: 'M_object→world',
    where: 'vertex shader',
  },
  viewing: {
    id: 'viewing',
    title: 'Viewing',
    from: 'world',
    to: 'view',
    symbol: 'M_world→view',
    where: 'vertex shader',
  },
  projection: {
    id: 'projection',
    title: 'Projection',
    from: 'view',
    to: 'clip',
    symbol: 'M_projection',
    where: 'vertex shader (result in gl_Position)',
  },
  division: {
    id: 'division',
    title: 'Perspective division',
    from: 'clip',
    to: 'ndc',
    symbol: '÷ w',
    where: 'automatic (between vertex and fragment shader)',
  },
  viewport: {
    id: 'viewport',
    title: 'Viewport',
    from: 'ndc',
    to: 'screen',
    symbol: 'M_viewport',
    where: 'fixed-function stage',
  },
};

/** The handedness a determinant's sign gives a mapped frame: det < 0 flips it. */
export function flipIf(h: Handedness, det: number): Handedness {
  return det < 0 ? (h === 'right' ? 'left' : 'right') : h;
}
