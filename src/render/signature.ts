/**
 * What a scene draws, as a list of numbers: for every visible object that
 * draws (it has a geometry), its world matrix, its geometry's buffers (their
 * versions) and draw range, its material's settings and uniforms (but those marked `derived`, which a draw
 * computes from the camera and the uniforms listed: written at the draw, they
 * would differ from the frame before's), and the camera's matrices. Two equal
 * signatures draw the same pixels into a rectangle of the same size, so a
 * view whose signature did not change need not be drawn again (labels are
 * DOM, laid out apart: they are left out). Call after updateMatrixWorld.
 */
import type { BufferGeometry, Camera, Material, Object3D } from 'three';

type Drawn = Object3D & { geometry?: BufferGeometry; material?: Material | Material[]; isCSS2DObject?: boolean };

export function drawSignature(scene: Object3D, camera: Camera, out: number[] = []): number[] {
  pushAll(out, camera.matrixWorld.elements);
  pushAll(out, camera.projectionMatrix.elements);
  visit(scene as Drawn, out);
  return out;
}

function visit(o: Drawn, out: number[]): void {
  if (!o.visible || o.isCSS2DObject) return;
  // What draws nothing itself (a group, a handle's holder with nothing shown yet) is left out, its matrix being in
  // its children's; but a group's renderOrder sorts what it holds (three.js's groupOrder).
  if (o.geometry) {
    out.push(o.id, o.renderOrder);
    pushAll(out, o.matrixWorld.elements);
    geometry(o.geometry, out);
    const m = o.material;
    if (Array.isArray(m))
      m.forEach((x) => {
        material(x, out);
      });
    else if (m) material(m, out);
  } else if ((o as { isGroup?: boolean }).isGroup && o.renderOrder !== 0) out.push(o.id, o.renderOrder);
  for (const c of o.children) visit(c as Drawn, out);
}

function geometry(g: BufferGeometry, out: number[]): void {
  out.push(
    g.id,
    g.drawRange.start,
    g.drawRange.count,
    g.index ? g.index.version : -1,
    (g as { instanceCount?: number }).instanceCount ?? -1,
  );
  for (const a of Object.values(g.attributes)) {
    const data = (a as { data?: { version: number } }).data; // an interleaved attribute keeps its version on its buffer
    out.push(a.count, data ? data.version : (a as { version: number }).version);
  }
}

function material(m: Material, out: number[]): void {
  const x = m as Material & {
    color?: { r: number; g: number; b: number };
    size?: number;
    uniforms?: Record<string, { value: unknown; derived?: boolean }>;
  };
  out.push(
    m.id,
    m.version,
    m.visible ? 1 : 0,
    m.opacity,
    m.side,
    m.depthTest ? 1 : 0,
    m.depthWrite ? 1 : 0,
    m.transparent ? 1 : 0,
  );
  if (x.color) out.push(x.color.r, x.color.g, x.color.b);
  if (typeof x.size === 'number') out.push(x.size);
  if (x.uniforms) for (const u of Object.values(x.uniforms)) if (!u.derived) value(u.value, out);
}

function value(v: unknown, out: number[]): void {
  if (typeof v === 'number') return void out.push(v);
  if (typeof v === 'boolean') return void out.push(v ? 1 : 0);
  if (v === null || v === undefined) return void out.push(-1);
  if (typeof v !== 'object') return void out.push(NaN);
  const o = v as Record<string, unknown>;
  if (o.isTexture) return void out.push(o.id as number, o.version as number);
  if (Array.isArray(v) || ArrayBuffer.isView(v))
    return void Array.prototype.forEach.call(v, (e: unknown) => value(e, out));
  if (o.elements) return void pushAll(out, o.elements as ArrayLike<number>);
  if ('isColor' in o) return void out.push(o.r as number, o.g as number, o.b as number);
  for (const k of ['x', 'y', 'z', 'w'] as const) if (typeof o[k] === 'number') out.push(o[k] as number);
}

function pushAll(out: number[], xs: ArrayLike<number>): void {
  for (let i = 0; i < xs.length; i++) out.push(xs[i]!);
}

/** Whether two signatures are the same, up to rounding (NaN, a value it cannot read, never equals: such a view is always drawn). */
export function sameSignature(a: readonly number[] | null, b: readonly number[]): boolean {
  if (!a || a.length !== b.length) return false;
  for (let i = 0; i < a.length; i++) if (!sameNumber(a[i]!, b[i]!)) return false;
  return true;
}

/**
 * Equal, or apart by rounding alone: |a − b| ≤ 1e-12 · max(1, |a|, |b|). The same place computed another way (the
 * orbit controls' update goes through spherical coordinates) differs in its last bits, which no pixel can show, and
 * would draw the view again for nothing. NaN never matches, nor an infinity another number.
 */
function sameNumber(a: number, b: number): boolean {
  const d = Math.abs(a - b);
  return a === b || (Number.isFinite(d) && d <= 1e-12 * Math.max(1, Math.abs(a), Math.abs(b)));
}
