/**
 * "Fix the shader": a vertex shader with one line wrong, one of the classic
 * mistakes of a first WebGL program (src/core/shader/presets.ts), posed on the
 * exercise's scene. The student edits it until its gl_Position is
 * P · V · M · (p, 1) at every vertex. Checked on those clip coordinates, as
 * the GPU gave them; a shader that still makes a mistake of the library
 * (src/core/practice/mistakeRules.ts) at every vertex is told that mistake, with its
 * stage, and never a number of the answer. Pure: the page runs the shader.
 */
import { clipCoordinates } from '../volume/clipMesh';
import type { MistakeId } from './mistakeRules';
import { mistakeMessage, mistakenAnswers, type Asked } from './mistakes';
import { modelById, vertexCount, vertexOf } from '../models/models';
import type { NamedMistake, Verdict } from './verdict';
import { type Level, pick, practicePipeline, type PracticeScene, type Rng } from './scene';
import { SHADER_PRESETS } from '../shader/presets';
import { largest, verticesOff } from '../shader/output';

/** The wrong shaders an exercise poses, each with the mistake of the library it makes. */
export const SHADER_FIX_MISTAKES = {
  'wrong-order': 'reversed-order',
  'w-zero': 'no-translation',
  'no-projection': 'no-projection',
  'projection-only': 'object-as-view',
  'transposed-projection': 'transposed',
} as const satisfies Record<string, MistakeId>;
export type ShaderFixPreset = keyof typeof SHADER_FIX_MISTAKES;

/** The shader posed: its source, the preset it is, and the line that is wrong (1-based). */
export interface ShaderFix {
  preset: ShaderFixPreset;
  source: string;
  line: number;
}

/** At level 1 the mistakes a first program makes most; above it, a transposed upload too. */
export function makeShaderFix(r: Rng, level: Level): ShaderFix {
  const ids = Object.keys(SHADER_FIX_MISTAKES) as ShaderFixPreset[];
  const preset = pick(r, level === 1 ? ids.slice(0, 3) : ids);
  const source = SHADER_PRESETS.find((p) => p.id === preset)!.source;
  const line = source.split('\n').findIndex((l) => l.includes('gl_Position')) + 1;
  return { preset, source, line };
}

/** gl_Position is right within this much of the largest clip coordinate (the GPU's 32-bit floats). */
export const SHADER_TOLERANCE = 1e-4;

const CLIP: Asked = { kind: 'compute', space: 'clip' };

/**
 * The verdict on the clip coordinates the student's shader gave (x y z w per
 * vertex of the exercise's model, on its scene); `line` is the wrong line posed.
 */
export function judgeShader(scene: PracticeScene, line: number, clip: ArrayLike<number>): Verdict {
  const model = modelById(scene.model);
  const n = vertexCount(model);
  if (clip.length !== 4 * n)
    return { correct: false, message: `The shader's output must give ${n} vertices, x, y, z and w each.` };
  const pl = practicePipeline(scene);
  const want = clipCoordinates(model, pl.clipFromObject);
  const tolerance = SHADER_TOLERANCE * Math.max(1, largest(want));
  const near = (a: ArrayLike<number>, at: number, b: ArrayLike<number>, from: number) =>
    [0, 1, 2, 3].every((k) => Math.abs(a[at + k]! - b[from + k]!) <= tolerance);
  const off = verticesOff(clip, want, tolerance);
  if (off === 0)
    return {
      correct: true,
      message: 'Right: gl_Position is P · V · M · (p, 1) at every vertex, and the picture is the target’s.',
    };
  // The mistakes that give the student's gl_Position at every vertex (one step of the pipeline done wrong).
  const key = (m: NamedMistake) => `${m.id} ${m.stage}`;
  let matching = new Map<string, NamedMistake>();
  for (let i = 0; i < n; i++) {
    const here = new Map<string, NamedMistake>();
    for (const { mistake, answer } of mistakenAnswers(pl, scene.params, vertexOf(model, i), CLIP, -1))
      if (near(clip, 4 * i, answer, 0))
        here.set(key(mistake), { id: mistake.id, name: mistake.name, stage: mistake.stage });
    matching = i === 0 ? here : new Map([...matching].filter(([k]) => here.has(k)));
    if (matching.size === 0) break;
  }
  const found = [...matching.values()];
  if (found.length > 0)
    return {
      correct: false,
      message: `Not yet. ${mistakeMessage(found[0]!, CLIP)} Your shader gives what that mistake gives, at every vertex.`,
      mistake: found[0]!,
      mistakes: found,
    };
  return {
    correct: false,
    message:
      `Not yet: gl_Position is not P · V · M · (p, 1) at ${off === n ? 'any' : off} of the ${n} vertices. The ` +
      `picture beside the shader shows where they land; look at line ${line}, and at the order in which the matrices act.`,
  };
}
