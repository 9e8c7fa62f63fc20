/**
 * The scene's other parts in one view: each drawn as the part in hand is,
 * with a material of the view's mode whose uniforms are the view's own (the
 * morph, the ghosting, the display) but its own spaceFromObject, the view's
 * map for that part's pipeline. The materials share the view's shader
 * program: more parts are more draw calls, not more programs.
 */
import { BufferGeometry, Group, Mesh, Points } from 'three';
import type { Mat4 } from '../../core/math/mat4';
import type { Model } from '../../core/models/models';
import type { Pipeline } from '../../core/pipeline/pipeline';
import type { ClippedMesh } from '../../core/volume/clipMesh';
import { bindGlFromShown, createModelMaterial, type ModelMaterial, type ModelMode } from '../modelMaterial';
import {
  setClippedGeometry,
  label,
  modelGeometry,
  setLabel,
  setShaderClip,
  type LineSet,
  type P3,
} from '../primitives';
import { shaderEngine } from '../../state/shaderEngine';
import type { OtherPart } from '../../state/store';
import { palette } from '../theme';
import type { CSS2DObject } from 'three/addons/renderers/CSS2DRenderer.js';
import type { PartDrawing, ViewContext } from './viewContext';

/** A part's key among the kept geometries: its model, or with the student's shader the part itself (its own gl_Position). */
const keyOf = (o: OtherPart): Model | number => (o.shaderClip ? o.index : o.model);
/** The other parts' geometries, kept while a part shows them (the car's four wheels share one). */
const kept = new Map<Model | number, { model: Model; geometry: BufferGeometry; clip: Float32Array | null }>();

/**
 * Each other part with its geometry. A part of the part in hand's model
 * draws with its geometry, when neither has a shader's output; a geometry
 * no part shows any more is let go.
 */
export function partGeometries(
  others: readonly OtherPart[],
  inHand: { model: Model; geometry: BufferGeometry | null; clip: Float32Array | null },
): PartDrawing[] {
  const geometryOf = (o: OtherPart): BufferGeometry => {
    if (o.model === inHand.model && inHand.geometry && !inHand.clip && !o.shaderClip) return inHand.geometry;
    let k = kept.get(keyOf(o));
    if (k?.model !== o.model) {
      k?.geometry.dispose();
      k = { model: o.model, geometry: modelGeometry(o.model), clip: null };
      kept.set(keyOf(o), k);
    }
    if (k.clip !== o.shaderClip) {
      setShaderClip(k.geometry, o.model, o.shaderClip, shaderEngine()?.lay);
      k.clip = o.shaderClip;
    }
    return k.geometry;
  };
  const out = others.map((o) => ({ ...o, geometry: geometryOf(o) }));
  for (const [key, k] of kept)
    if (!others.some((o) => keyOf(o) === key)) {
      k.geometry.dispose();
      kept.delete(key);
    }
  return out;
}

/** The uniforms that are each part's own, not the view's. */
const OWN = new Set(['spaceFromObject', 'checker', 'glFromShown', 'clipGiven']);

interface Item {
  mesh: Mesh;
  dots: Points;
  material: ModelMaterial;
  /** The NDC view's right picture: the part clipped on the CPU, then divided. */
  clippedMesh: Mesh | null;
  clippedMaterial: ModelMaterial | null;
  shownClip: ClippedMesh | null;
}

/** Copy the view's uniforms onto a part's material, all but the part's own. */
function copyUniforms(from: ModelMaterial, to: ModelMaterial): void {
  const target = to.uniforms as Record<string, { value: unknown }>;
  for (const [k, u] of Object.entries(from.uniforms as Record<string, { value: unknown }>)) {
    if (OWN.has(k)) continue;
    const v = target[k]!.value;
    if (v && typeof v === 'object' && 'copy' in v) (v as { copy(x: unknown): void }).copy(u.value);
    else target[k]!.value = u.value;
  }
}

export class PartsLayer extends Group {
  private items: Item[] = [];

  constructor(private readonly mode: ModelMode) {
    super();
  }

  private make(): Item {
    const material = createModelMaterial(this.mode);
    const mesh = new Mesh(new BufferGeometry(), material);
    const dots = new Points(new BufferGeometry(), material);
    for (const o of [mesh, dots]) {
      o.frustumCulled = false;
      bindGlFromShown(o, material);
      this.add(o);
    }
    return { mesh, dots, material, clippedMesh: null, clippedMaterial: null, shownClip: null };
  }

  /**
   * Draw `parts` as the view draws its own: `main` is the view's material,
   * set for this frame; `spaceFromObject` the view's map for a pipeline.
   * `clipped` draws each part's CPU-clipped mesh over its ghost (the NDC view).
   */
  update(
    parts: readonly PartDrawing[],
    main: ModelMaterial,
    spaceFromObject: (p: Pipeline) => Mat4,
    clipped: boolean,
  ): void {
    while (this.items.length > parts.length) this.drop(this.items.pop()!);
    while (this.items.length < parts.length) this.items.push(this.make());
    parts.forEach((part, i) => {
      const item = this.items[i]!;
      const points = part.model.points === true;
      const drawn = points ? item.dots : item.mesh;
      if (drawn.geometry !== part.geometry) drawn.geometry = part.geometry;
      item.mesh.visible = !points;
      item.dots.visible = points;
      copyUniforms(main, item.material);
      const u = item.material.uniforms;
      u.checker.value = part.model.uvs ? 1 : 0;
      // (From clip space on, a part the student's shader placed is drawn from its gl_Position, as the part in hand is.)
      u.clipGiven.value = part.shaderClip ? main.uniforms.clipGiven.value : 0;
      u.spaceFromObject.value.fromArray(spaceFromObject(part.pipeline));
      const c = clipped && !points ? part.clipped : null;
      u.onlyOutside.value = c ? 1 : 0;
      this.showClipped(item, c, item.material);
    });
  }

  private showClipped(item: Item, c: ClippedMesh | null, from: ModelMaterial): void {
    if (!c) {
      if (item.clippedMesh) item.clippedMesh.visible = false;
      return;
    }
    if (!item.clippedMesh) {
      item.clippedMaterial = createModelMaterial('affine');
      item.clippedMesh = new Mesh(new BufferGeometry(), item.clippedMaterial);
      item.clippedMesh.frustumCulled = false;
      bindGlFromShown(item.clippedMesh, item.clippedMaterial);
      this.add(item.clippedMesh);
    }
    item.clippedMesh.visible = true;
    if (c !== item.shownClip) {
      item.shownClip = c;
      setClippedGeometry(item.clippedMesh, c);
    }
    const u = item.clippedMaterial!.uniforms;
    u.checker.value = from.uniforms.checker.value;
    u.displayFromSpace.value.copy(from.uniforms.displayFromSpace.value);
    u.ghostColor.value.copy(from.uniforms.ghostColor.value);
  }

  private drop(item: Item): void {
    this.remove(item.mesh, item.dots);
    item.material.dispose();
    if (item.clippedMesh) {
      this.remove(item.clippedMesh);
      item.clippedMesh.geometry.dispose();
      item.clippedMaterial!.dispose();
    }
  }

  override dispose(): void {
    for (const item of this.items) this.drop(item);
    this.items = [];
  }
}

/** How long a part's frame axes are drawn, in units of its frame (its M's columns). */
const PART_AXIS = 1.2;

/**
 * The world view's picture of the tree: each part's frame, the columns of
 * its M_object→world at its origin (the frame its children are placed in),
 * its name there, and a line from it to its parent's origin. The frame of
 * the part in hand is drawn full, the others fainter.
 */
export class PartFrames {
  private names: CSS2DObject[] = [];

  constructor(private readonly content: Group) {}

  draw(lines: LineSet, ctx: ViewContext): void {
    const each = ctx.pipeline.worldFromEachPart;
    const parts = ctx.params.parts ?? [];
    const shown = parts.length > 1 ? parts : [];
    while (this.names.length > shown.length) this.content.remove(this.names.pop()!);
    while (this.names.length < shown.length) {
      const l = label('', 'point-label part-name');
      this.names.push(l);
      this.content.add(l);
    }
    const origin = (i: number): P3 => [each[i]![12]!, each[i]![13]!, each[i]![14]!];
    shown.forEach((part, i) => {
      const m = each[i]!,
        o = origin(i);
      for (let k = 0; k < 3; k++)
        lines.segments(
          [o, [o[0] + PART_AXIS * m[4 * k]!, o[1] + PART_AXIS * m[4 * k + 1]!, o[2] + PART_AXIS * m[4 * k + 2]!]],
          palette.axes[k]!,
          i === (ctx.params.part ?? 0) ? 1 : 0.6,
        );
      if (part.parent !== null) lines.segments([origin(part.parent), o], palette.guide, 0.8);
      setLabel(this.names[i]!, part.name, o);
    });
  }
}
