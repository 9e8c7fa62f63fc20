/**
 * The scenes of parts that teach the matrix stack, and the models their
 * parts are made of. A chunk of its own: a scene of one part never loads it.
 *
 * A part's own steps place it in its parent's frame, so a child's steps are
 * read after all of its parents': M_hand = M_base · M_upper · M_fore · M_own.
 * The shapes are sized by their models, not by a scale step, where a part
 * has children: a scale in a parent's steps scales its children too (the
 * earth's scale shrinks the moon's orbit, which the solar system's card says).
 */
import { boxesModel, colorOfNormal, FACE_COLORS, type Model } from '../models/models';
import type { ModelingStep } from '../pipeline/modeling';
import type { Part } from './parts';
import type { Vec3 } from '../math/mat4';

/** A limb: a box 0.3 × 1 × 0.3 standing on its joint at the origin, so that its tip is (0, 1, 0). */
export const limb = (): Model =>
  boxesModel('limb', 'Limb (a box on its joint)', [[-0.15, 0, -0.15, 0.15, 1, 0.15]], true);

/** A car's body, 3 long (x) and 1.6 wide (z), its floor at y = 0 where the wheels' hubs are, with a cabin on top. */
export const carBody = (): Model =>
  boxesModel(
    'car-body',
    'Car body',
    [
      [-1.5, 0, -0.8, 1.5, 0.6, 0.8],
      [-0.8, 0.6, -0.7, 0.7, 1.1, 0.7],
    ],
    false,
  );

/** Sides of the wheel's prism. */
const WHEEL_SIDES = 12;

/**
 * A wheel: a 12-sided prism of radius 0.45 about the z axis, 0.3 wide. Its
 * faces take two colours by turns, tread and hub, so that its turning shows.
 */
export function wheel(): Model {
  const n = WHEEL_SIDES,
    r = 0.45,
    w = 0.15;
  const vertices: number[] = [0, 0, -w, 0, 0, w];
  for (let k = 0; k < n; k++) {
    const a = (2 * Math.PI * k) / n;
    vertices.push(r * Math.cos(a), r * Math.sin(a), -w, r * Math.cos(a), r * Math.sin(a), w);
  }
  const rim = (k: number, front: 0 | 1) => 2 + 2 * (k % n) + front;
  const triangles: number[] = [];
  const colors: number[] = [];
  const dark = [0.2, 0.2, 0.22] as const;
  for (let k = 0; k < n; k++) {
    const a = (2 * Math.PI * (k + 0.5)) / n;
    const tread = k % 2 ? dark : colorOfNormal(Math.cos(a), Math.sin(a), 0);
    // The tread (outward), then the two caps' slices (+z and −z), counter-clockwise seen from outside.
    triangles.push(rim(k, 0), rim(k + 1, 0), rim(k + 1, 1), rim(k, 0), rim(k + 1, 1), rim(k, 1));
    triangles.push(1, rim(k, 1), rim(k + 1, 1), 0, rim(k + 1, 0), rim(k, 0));
    const front = k % 2 ? dark : FACE_COLORS['+z']!,
      back = k % 2 ? dark : FACE_COLORS['-z']!;
    colors.push(...tread, ...tread, ...front, ...back);
  }
  return {
    id: 'wheel',
    title: 'Wheel',
    vertices: Float64Array.from(vertices),
    triangles: Uint32Array.from(triangles),
    triangleColors: Float32Array.from(colors),
    numbered: false,
  };
}

/** The models of the scenes of parts, to register with the core's models. */
export const PART_MODEL_MAKERS: readonly (() => Model)[] = [limb, wheel, carBody];

export interface PartPreset {
  id: string;
  title: string;
  /** What the scene teaches, for its card. */
  explanation: string;
  parts: Part[];
  /** Where the camera looks from, to see the whole scene. */
  viewing: { eye: Vec3; target: Vec3; up: Vec3 };
}

const t = (x: number, y: number, z: number): ModelingStep => ({ kind: 'translate', by: [x, y, z] });
const r = (axis: 'x' | 'y' | 'z', deg: number): ModelingStep => ({ kind: 'rotate', axis, deg });
const s = (k: number): ModelingStep => ({ kind: 'scale', by: [k, k, k] });
const part = (name: string, model: string, parent: number | null, ...steps: ModelingStep[]): Part => ({
  name,
  model,
  parent,
  modeling: { steps },
});

export const PART_PRESETS: readonly PartPreset[] = [
  {
    id: 'robot-arm',
    title: 'Robot arm (parts)',
    explanation:
      'Each part is placed in its parent’s frame. The forearm’s steps, T(0, 1, 0) · Rz(45°), put its joint at the tip ' +
      'of the upper arm, wherever the upper arm is turned: turn the upper arm, and the forearm and the hand follow. ' +
      'The hand’s M_object→world is M_base · M_upper arm · M_forearm · M_hand, the stack read from the root down.',
    parts: [
      part('base', 'limb', null, r('y', 30)),
      part('upper arm', 'limb', 0, t(0, 1, 0), r('z', 30)),
      part('forearm', 'limb', 1, t(0, 1, 0), r('z', 45)),
      part('hand', 'cube', 2, t(0, 1, 0), r('z', -20), t(0, 0.2, 0), s(0.2)),
    ],
    viewing: { eye: [3, 2.5, 4.5], target: [0, 1.3, 0], up: [0, 1, 0] },
  },
  {
    id: 'solar-system',
    title: 'Sun, earth and moon (parts)',
    explanation:
      'The earth circles the sun: Ry(θ) · T(3.5, 0, 0) in the sun’s frame. The moon circles the earth: its steps are ' +
      'in the earth’s frame, so it goes round the sun with the earth. The earth’s scale, S(0.4), is in the moon’s ' +
      'frame too: the moon’s T(2.5, 0, 0) is 1 in the world, and its S(0.4) makes it 0.16 across in all.',
    parts: [
      part('sun', 'sphere', null, r('y', 0)),
      part('earth', 'sphere', 0, r('y', 40), t(3.5, 0, 0), s(0.4)),
      part('moon', 'sphere', 1, r('y', 90), t(2.5, 0, 0), s(0.4)),
    ],
    viewing: { eye: [2.5, 4, 5], target: [1, 0, -1], up: [0, 1, 0] },
  },
  {
    id: 'car',
    title: 'A car and its wheels (parts)',
    explanation:
      'The wheels are the car’s children: move the car with its T, and they come along. Each wheel’s own steps put it ' +
      'at its corner and turn it about its axle, Rz(θ), in the car’s frame: the turn is the wheel’s alone, the move ' +
      'is the car’s and the wheel’s.',
    parts: [
      part('car', 'car-body', null, t(0, 0.45, 0)),
      part('front left wheel', 'wheel', 0, t(1, 0, 0.8), r('z', -30)),
      part('front right wheel', 'wheel', 0, t(1, 0, -0.8), r('z', -30)),
      part('back left wheel', 'wheel', 0, t(-1, 0, 0.8), r('z', -30)),
      part('back right wheel', 'wheel', 0, t(-1, 0, -0.8), r('z', -30)),
    ],
    viewing: { eye: [3, 2.5, 5], target: [0, 0.4, 0], up: [0, 1, 0] },
  },
];
