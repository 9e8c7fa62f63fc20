/**
 * The modeling steps in the world view: the model after each partial product
 * of M = S₁ · … · Sₖ, faint and named by its product (core/pipeline/modeling.ts
 * `shownPartials`), with the frame each is in when read left to right; and,
 * while the panel plays or scrubs through the steps, the model at that time
 * of the reading, drawn strong with its frame.
 */
import type { Group } from 'three';
import type { CSS2DObject } from 'three/addons/renderers/CSS2DRenderer.js';
import { multiply, type Mat4 } from '../../core/math/mat4';
import { MAX_STEPS } from '../../core/pipeline/modeling';
import { shownPartials, stepsAt } from '../../core/pipeline/stepReadings';
import { modelOutline } from '../../core/models/outline';
import { boundsCorners, type Model } from '../../core/models/models';
import { PRIORITY } from '../labelLayer';
import { label, setLabel, type LineSet, type P3 } from '../primitives';
import { palette } from '../theme';
import type { ViewContext } from './viewContext';

const apply = (m: Mat4, p: readonly number[]): P3 => [
  m[0]! * p[0]! + m[4]! * p[1]! + m[8]! * p[2]! + m[12]!,
  m[1]! * p[0]! + m[5]! * p[1]! + m[9]! * p[2]! + m[13]!,
  m[2]! * p[0]! + m[6]! * p[1]! + m[10]! * p[2]! + m[14]!,
];

export class StepGhosts {
  private readonly labels: CSS2DObject[] = [];

  constructor(parent: Group) {
    for (let i = 0; i < MAX_STEPS + 1; i++) {
      const l = label('', 'step-ghost', PRIORITY.point);
      l.visible = false;
      this.labels.push(l);
      parent.add(l);
    }
  }

  /** Draw the ghosts into `lines` (between its begin and commit). */
  draw(lines: LineSet, ctx: ViewContext): void {
    const { shown, reading, at } = ctx.steps;
    // (A part's steps act in its parent's frame: each partial product is placed there.)
    const inWorld = (m: Mat4) => multiply(ctx.pipeline.worldFromParent, m);
    const steps = ctx.params.modeling.steps;
    let used = 0;
    // (In a scene of parts, `alone` places the part in hand by its own steps too, without its parents: its M relative to its parent.)
    const alone = ctx.steps.alone === true && (ctx.params.parts?.length ?? 1) > 1;
    const outline = shown || at !== null || alone ? modelOutline(ctx.model) : [];
    const put = (own: Mat4, text: string, strength: number, color: string, frame: boolean) => {
      const m = inWorld(own);
      lines.segments(
        outline.map((p) => apply(m, p)),
        color,
        strength,
      );
      if (frame) this.frame(lines, m, strength);
      const l = this.labels[used++];
      if (l) {
        setLabel(l, text, this.top(ctx.model, m));
        l.visible = true;
      }
    };
    const now = at !== null ? stepsAt(steps, reading, at) : null;
    // A ghost where the model is now is drawn once, strong: the moving copy stands for it, named by its product.
    const same = (a: Mat4, b: Mat4) => a.every((v, i) => Math.abs(v - b[i]!) < 1e-9);
    let nowName = 'now';
    if (shown)
      for (const g of shownPartials(steps, reading)) {
        if (now && same(g.matrix, now)) nowName = `${g.symbol} (now)`;
        else put(g.matrix, g.symbol, 0.55, palette.step, reading === 'object');
      }
    if (now) put(now, nowName, 1, palette.step, reading === 'object');
    if (alone) {
      const own = ctx.pipeline.parentFromObject;
      lines.segments(
        outline.map((p) => apply(own, p)),
        palette.step,
        0.8,
      );
      this.frame(lines, own, 0.8);
      const l = this.labels[used++];
      if (l) {
        setLabel(l, 'M_own alone', this.top(ctx.model, own));
        l.visible = true;
      }
    }
    for (let i = used; i < this.labels.length; i++) this.labels[i]!.visible = false;
  }

  /** The corners of what the ghosts draw, in world space (for framing the view on them): empty while none are shown. */
  extent(ctx: ViewContext): P3[] {
    const { shown, reading, at } = ctx.steps;
    if (!shown && at === null)
      return ctx.steps.alone ? boundsCorners(ctx.model).map((c) => apply(ctx.pipeline.parentFromObject, c)) : [];
    const corners = boundsCorners(ctx.model);
    const ms = shownPartials(ctx.params.modeling.steps, reading).map((g) => g.matrix);
    if (at !== null) ms.push(stepsAt(ctx.params.modeling.steps, reading, at));
    return ms.flatMap((m) => corners.map((c) => apply(multiply(ctx.pipeline.worldFromParent, m), c)));
  }

  /** The frame of m: its x, y, z axes from its origin (unit length in the object's units). */
  private frame(lines: LineSet, m: Mat4, strength: number): void {
    const o = apply(m, [0, 0, 0]);
    for (let i = 0; i < 3; i++) {
      const tip = apply(m, [i === 0 ? 1 : 0, i === 1 ? 1 : 0, i === 2 ? 1 : 0]);
      lines.segments([o, tip], palette.axes[i]!, strength);
    }
  }

  /** Where a ghost's name goes: above its outline's highest point. */
  private top(model: Model, m: Mat4): P3 {
    const pts = modelOutline(model).map((p) => apply(m, p));
    let best = pts[0] ?? apply(m, [0, 0, 0]);
    for (const p of pts) if (p[1] > best[1]) best = p;
    return [best[0], best[1] + 0.15, best[2]];
  }
}
