/**
 * Practice, repair: one cell of a stage matrix is wrong; the
 * student finds it and fixes it so that the screen view matches the target
 * picture drawn beside it. An exercise is made solvable, and so that one cell
 * alone fixes it: no other single cell of the matrix, at any value, brings the
 * picture within UNIQUE_PX of the target (see `otherFixes`).
 *
 * Each vertex's clip coordinates are affine in any one cell c of M, V or P
 * (clip = P V M p), so with u = c − c₀ and g = clip(c₀ + 1) − clip(c₀),
 *   x_ndc(u) = (x + u g_x) / (w + u g_w),
 * and the u that puts a vertex's x_ndc on a target t is
 *   u = (t w − x) / (g_x − t g_w).
 */
import { toRows, type Row4, type Rows } from '../math/mat4';
import { computePipeline, trace, type Pipeline, type PipelineParams } from '../pipeline/pipeline';
import { modelById, vertexCount, vertexOf, type ModelId } from '../models/models';
import { pictureDistance, pictureOf, pictureUnder, type Picture } from '../models/picture';
import type { Mistake } from './mistakeRules';
import { stageMistakes } from './mistakes';

export const REPAIR_STAGES = ['modeling', 'viewing', 'projection'] as const;
export type RepairStage = (typeof REPAIR_STAGES)[number];
export const STAGE_SYMBOL: Record<RepairStage, string> = {
  modeling: 'M_object→world',
  viewing: 'M_world→view',
  projection: 'M_projection',
};

/** A student's picture matches the target when every vertex is within this many pixels of its place there. */
export const MATCH_PX = 1.5;
/** No cell but the wrong one may bring the picture this close to the target. */
export const UNIQUE_PX = 3;
/** The wrong cell moves some vertex at least this far (the fault is plain to see). */
export const MIN_WRONG_PX = 12;

export interface Repair {
  stage: RepairStage;
  /** The stage's matrix as it should be (rounded to 3 decimals, as shown), and with one cell wrong. */
  right: Rows;
  wrong: Rows;
  /** The wrong cell: row, column (0-based). */
  cell: [number, number];
  /** The mistake of the library (src/core/practice/mistakes.ts) that the wrong matrix is, or null for a slip that is none. */
  mistake: Mistake | null;
  /** The scene's parameters before a matrix was typed in: the library's mistakes are made from them. */
  params: PipelineParams;
}

const round3 = (v: number) => Math.round(v * 1000) / 1000 + 0;

/** A stage's matrix in a pipeline, rounded to 3 decimals (what the student reads and types). */
export function stageRows(pl: Pipeline, stage: RepairStage): Rows {
  const m = stage === 'modeling' ? pl.worldFromObject : stage === 'viewing' ? pl.viewFromWorld : pl.clipFromView;
  return toRows(m).map((r) => r.map(round3)) as Rows;
}

/** The parameters with a stage's matrix typed in (used instead of its parameters). */
export function withStageMatrix(params: PipelineParams, stage: RepairStage, rows: Rows): PipelineParams {
  // M_object→world typed is its one matrix step.
  if (stage === 'modeling') return { ...params, modeling: { steps: [{ kind: 'matrix', rows }] } };
  return { ...params, [stage]: { ...params[stage], matrix: rows } };
}

/**
 * The cells a student may change: all sixteen of M_projection; the modeling and viewing matrices are affine (their
 * last row stays 0 0 0 1).
 */
export function editableCells(stage: RepairStage): [number, number][] {
  const rows = stage === 'projection' ? [0, 1, 2, 3] : [0, 1, 2];
  return rows.flatMap((i) => [0, 1, 2, 3].map((j) => [i, j] as [number, number]));
}

const withCell = (rows: Rows, i: number, j: number, v: number): Rows =>
  rows.map((r, k) => (k === i ? (r.map((x, l) => (l === j ? v : x)) as Row4) : ([...r] as Row4))) as Rows;

/**
 * The values of cell (i, j) of the stage's matrix `rows` that bring the
 * picture within `px` of the target (solved per vertex as in the module's
 * comment, then each checked on the whole picture).
 */
export function fixesOfCell(
  params: PipelineParams,
  model: ModelId,
  stage: RepairStage,
  rows: Rows,
  i: number,
  j: number,
  target: Picture,
  px: number,
): number[] {
  const at = (v: number) => computePipeline(withStageMatrix(params, stage, withCell(rows, i, j, v)));
  const c0 = rows[i]![j]!;
  const p0 = at(c0),
    p1 = at(c0 + 1);
  if (!p0.ok || !p1.ok) return [];
  const m = modelById(model);
  const vp = p0.pipeline;
  // The target's NDC x, y from its window x, y: M_viewport's x and y rows inverted (they are diagonal).
  const s = vp.screenFromNdc;
  const toNdc = (x: number, y: number): [number, number] => [(x - s[12]!) / s[0]!, (y - s[13]!) / s[5]!];
  const candidates = new Set<number>();
  // Any fix puts every vertex on its target, so the candidates of some vertices will do: all of a small model's, 64 of a large one's.
  const n = vertexCount(m);
  const sources =
    n <= 64 ? Array.from({ length: n }, (_, k) => k) : Array.from({ length: 64 }, (_, i) => Math.floor((i * n) / 64));
  for (const k of sources) {
    const t = target[k];
    if (!t) continue;
    const a = trace(p0.pipeline, vertexOf(m, k)).clip;
    const b = trace(p1.pipeline, vertexOf(m, k)).clip;
    const ndc = toNdc(t[0], t[1]);
    for (const axis of [0, 1]) {
      const g = b[axis]! - a[axis]!,
        gw = b[3] - a[3];
      const den = g - ndc[axis]! * gw;
      if (Math.abs(den) < 1e-12) continue;
      const u = (ndc[axis]! * a[3] - a[axis]!) / den;
      if (Number.isFinite(u)) candidates.add(c0 + u);
    }
  }
  const fixes: number[] = [];
  for (const v of candidates)
    if (
      !fixes.some((f) => Math.abs(f - v) < 1e-6) &&
      within(withStageMatrix(params, stage, withCell(rows, i, j, v)), model, target, px)
    )
      fixes.push(v);
  return fixes;
}

/** Whether the picture under the parameters is within px of the target at every vertex (it stops at the first one that is not). */
function within(params: PipelineParams, model: ModelId, target: Picture, px: number): boolean {
  const r = computePipeline(params);
  if (!r.ok) return false;
  const m = modelById(model);
  for (let k = 0; k < target.length; k++) {
    const s = trace(r.pipeline, vertexOf(m, k)).screen,
      t = target[k];
    if (!s || !t) {
      if (!s !== !t) return false;
    } else if (Math.hypot(s[0] - t[0], s[1] - t[1]) > px) return false;
  }
  return true;
}

/** The single-cell fixes of the wrong matrix other than the wrong cell's own: none, for an exercise made by makeRepair. */
export function otherFixes(
  params: PipelineParams,
  model: ModelId,
  r: Repair,
  px = UNIQUE_PX,
): { cell: [number, number]; value: number }[] {
  const target = pictureOf(withStageMatrix(params, r.stage, r.right), model)!;
  return editableCells(r.stage)
    .filter(([i, j]) => i !== r.cell[0] || j !== r.cell[1])
    .flatMap(([i, j]) =>
      fixesOfCell(params, model, r.stage, r.wrong, i, j, target, px).map((value) => ({
        cell: [i, j] as [number, number],
        value,
      })),
    );
}

/** Slips a student (or a handout) makes in a cell: its sign, twice or half it, one more; a 0 made ±1. */
function slips(c: number, round: boolean): number[] {
  if (c === 0) return [1, -1, 0.5];
  const out = [-c, 2 * c, c + 1, c - 1];
  if (!round) out.push(c / 2);
  return out.map(round3).filter((v) => v !== c);
}

/** The stage's matrix in the scene without its typed one: the right one, which the library's mistakes change. */
const untyped = (params: PipelineParams, stage: RepairStage): PipelineParams =>
  // The scene's modeling steps are never typed: a repair poses its typed M in a copy (withStageMatrix).
  stage === 'modeling' ? params : { ...params, [stage]: { ...params[stage], matrix: null } };

/** The library's mistakes in the stage's matrix, as the student reads it (3 decimals). */
function libraryMatrices(params: PipelineParams, stage: RepairStage): { mistake: Mistake; rows: Rows }[] {
  const right = untyped(params, stage);
  const base = computePipeline(right);
  return base.ok
    ? stageMistakes(base.pipeline, right, stage).map(({ mistake, rows }) => ({
        mistake,
        rows: rows.map((r) => r.map(round3)) as Rows,
      }))
    : [];
}

/** The mistake among `library` that matrix `rows` is (to the 3 decimals shown), or null. */
const matching = (library: { mistake: Mistake; rows: Rows }[], rows: Rows): Mistake | null =>
  library.find((m) => m.rows.every((r, i) => r.every((v, j) => Math.abs(v - rows[i]![j]!) <= 5e-4)))?.mistake ?? null;

/** The library's mistake that matrix `rows` is in this scene, or null. */
export const mistakeOfMatrix = (params: PipelineParams, stage: RepairStage, rows: Rows): Mistake | null =>
  matching(libraryMatrices(params, stage), rows);

/**
 * A repair exercise on a scene: the stage's matrix with one cell made wrong,
 * so that the picture visibly changes (MIN_WRONG_PX), every vertex stays in
 * front of the eye and near the window, and no other cell fixes it. The wrong
 * value is, on half the seeds, a mistake of the library that changes one
 * cell (NDC y the other way, the handout's misprint, d·a); otherwise a slip
 * (its sign, twice or half it, one more), which is named too when it is one.
 * Null when no cell of the stage will do (the caller tries another stage).
 */
export function makeRepair(
  r: () => number,
  params: PipelineParams,
  model: ModelId,
  stage: RepairStage,
  round: boolean,
): Repair | null {
  const base = computePipeline(params);
  if (!base.ok) return null;
  const right = stageRows(base.pipeline, stage);
  const target = pictureOf(withStageMatrix(params, stage, right), model);
  if (!target || target.some((p) => p === null)) return null;
  const { width: W, height: H, x: X, y: Y } = params.viewport;
  const near = (p: [number, number] | null) =>
    p !== null && p[0] > X - W / 2 && p[0] < X + 1.5 * W && p[1] > Y - H / 2 && p[1] < Y + 1.5 * H;
  // Cells in a seeded order; for M_projection not its z row, which moves no vertex in the picture.
  const cells = editableCells(stage).filter(([i]) => stage !== 'projection' || i !== 2);
  for (let k = cells.length - 1; k > 0; k--) {
    const m = Math.floor(r() * (k + 1));
    [cells[k], cells[m]] = [cells[m]!, cells[k]!];
  }
  const isCell = ([i, j]: [number, number]) => cells.some(([a, b]) => a === i && b === j);
  // The library's mistakes that change one cell the student may edit: that cell, at that value.
  const mistakes = libraryMatrices(params, stage);
  const library = mistakes.flatMap(({ rows }) => {
    const changed = rows.flatMap((row, i) =>
      row.flatMap((v, j) => (v !== right[i]![j] ? [[i, j] as [number, number]] : [])),
    );
    return changed.length === 1 && isCell(changed[0]!)
      ? [{ cell: changed[0]!, value: rows[changed[0]![0]]![changed[0]![1]]! }]
      : [];
  });
  const tries = [
    ...(r() < 0.5 ? library : []),
    ...cells.flatMap(([i, j]) => {
      const options = slips(right[i]![j]!, round);
      const start = Math.floor(r() * options.length);
      return options.map((_, s) => ({
        cell: [i, j] as [number, number],
        value: options[(start + s) % options.length]!,
      }));
    }),
  ];
  for (const { cell, value } of tries) {
    const wrong = withCell(right, cell[0], cell[1], value);
    const pic = pictureOf(withStageMatrix(params, stage, wrong), model);
    if (!pic?.every(near) || pictureDistance(pic, target) < MIN_WRONG_PX) continue;
    const repair: Repair = { stage, right, wrong, cell, mistake: matching(mistakes, wrong), params };
    if (otherFixes(params, model, repair).length === 0) return repair;
  }
  return null;
}

/** What a student's matrix does: right when its picture matches the target; otherwise which cells it got wrong, to say. */
export function judgeRepair(
  params: PipelineParams,
  model: ModelId,
  r: Repair,
  got: Rows,
): {
  correct: boolean;
  off: number;
  changedRight: [number, number][];
  wrongCellValue: number | null;
  unusable: string | null;
} {
  const target = pictureOf(withStageMatrix(params, r.stage, r.right), model)!;
  const res = computePipeline(withStageMatrix(params, r.stage, got));
  if (!res.ok)
    return {
      correct: false,
      off: Infinity,
      changedRight: [],
      wrongCellValue: null,
      unusable: res.problems[0]!.message,
    };
  const off = pictureDistance(pictureUnder(res.pipeline, model), target);
  const [wi, wj] = r.cell;
  const changedRight = editableCells(r.stage).filter(
    ([i, j]) => (i !== wi || j !== wj) && Math.abs(got[i]![j]! - r.right[i]![j]!) > 5e-4,
  );
  const changedWrong = Math.abs(got[wi]![wj]! - r.wrong[wi]![wj]!) > 5e-4;
  return {
    correct: off <= MATCH_PX,
    off,
    changedRight,
    wrongCellValue: changedWrong ? got[wi]![wj]! : null,
    unusable: null,
  };
}
