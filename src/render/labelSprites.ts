/**
 * The views' labels drawn into the views' own WebGL pass: each label's look
 * is painted once into an atlas (a 2D canvas, `paintLabel`), and a view's
 * labels are one draw call of textured quads, each on the label's box as the
 * label layer placed it (labelLayer.ts). The page's label elements stay,
 * transparent, for the layout, the screen reader and the tests; the
 * compositor then has no layer of labels over the canvas to blend on every
 * frame (measured: a handle drag drew about 15 % more frames).
 */
import type { LabelLayer } from './labelLayer';
import { BufferAttribute, BufferGeometry, Box3, Mesh, NearestFilter, OrthographicCamera, Scene, ShaderMaterial, Texture, Vector2, Vector3, type WebGLRenderer } from 'three';

/** A label as placed in its view: its element, its box (CSS pixels from the view's top left) and what its look depends on. */
export interface ShownLabel {
  el: HTMLElement;
  left: number;
  top: number;
  w: number;
  h: number;
  key: string;
}

interface Slot {
  x: number;
  y: number;
  w: number;
  h: number;
}

/** A layer's shown labels, their looks and places, as one string. */
const placedAs = (layer: LabelLayer) => layer.shown.map((l) => `${l.key}@${l.left},${l.top}`).join('\n');

/** The atlas's size in device pixels per unit of pixel ratio. */
const ATLAS_W = 1024, ATLAS_H = 512, GUTTER = 1;

export class LabelSprites {
  private readonly canvas = document.createElement('canvas');
  private readonly g: CanvasRenderingContext2D;
  /** The atlas on the GPU. */
  private readonly texture = new Texture(this.canvas);
  /** The same canvas, never drawn with: the source of the atlas's partial uploads. */
  private readonly source = new Texture(this.canvas);
  private slots = new Map<string, Slot>();
  private shelf = { x: 0, y: 0, h: 0 };
  private scale = 0;
  /** What changed in the atlas since it was last uploaded (null: nothing; 'all': upload it whole). */
  private dirty: Box3 | 'all' | null = 'all';
  private readonly geometry = new BufferGeometry();
  private readonly material: ShaderMaterial;
  private readonly scene = new Scene();
  private readonly camera = new OrthographicCamera();
  private capacity = 0;

  /** What each layer's labels were when it was last drawn (their looks and places). */
  private readonly drawnAs = new WeakMap<LabelLayer, string>();

  /** The painter of these layers' labels: their elements on the page become transparent (style.css). */
  constructor(layers: readonly LabelLayer[]) {
    for (const l of layers) l.domElement.classList.add('in-canvas');
    const g = this.canvas.getContext('2d', { willReadFrequently: true }); // (a canvas in memory: painted and uploaded without a round trip through the GPU process)
    if (!g) throw new Error('this browser cannot paint labels');
    this.g = g;
    this.texture.flipY = false;
    this.texture.premultiplyAlpha = true;
    this.texture.generateMipmaps = false;
    this.texture.minFilter = this.texture.magFilter = NearestFilter;
    this.source.flipY = false;
    this.material = new ShaderMaterial({
      uniforms: { atlas: { value: this.texture }, size: { value: new Vector2(1, 1) } },
      // Positions are device pixels from the view's top left; the atlas holds premultiplied colours, one texel per pixel.
      vertexShader: 'uniform vec2 size; varying vec2 vUv; void main() { vUv = uv; gl_Position = vec4(position.x / size.x * 2.0 - 1.0, 1.0 - position.y / size.y * 2.0, 0.0, 1.0); }',
      fragmentShader: 'uniform sampler2D atlas; varying vec2 vUv; void main() { gl_FragColor = texture2D(atlas, vUv); }',
      transparent: true,
      premultipliedAlpha: true,
      depthTest: false,
      depthWrite: false,
    });
    const mesh = new Mesh(this.geometry, this.material);
    mesh.frustumCulled = false;
    this.scene.add(mesh);
  }

  /**
   * Before a frame draws: every label these views show gets its look in the
   * atlas (painted when its key is new), and the atlas goes to the GPU (the
   * part that changed). A full atlas is cleared and filled again, once.
   */
  prepare(renderer: WebGLRenderer, layers: readonly LabelLayer[]): void {
    const scale = renderer.getPixelRatio();
    if (scale !== this.scale) this.reset(scale);
    const fits = () => layers.every((layer) => layer.shown.every((l) => this.slotOf(l) !== null));
    if (!fits()) {
      this.reset(scale);
      fits(); // (a label larger than the whole atlas is not drawn)
    }
    if (this.dirty === 'all') this.texture.needsUpdate = true;
    else if (this.dirty) renderer.copyTextureToTexture(this.source, this.texture, this.dirty, this.dirty.min);
    this.dirty = null;
  }

  /** Whether a layer's labels moved, came, went or changed since it was last drawn (its view must then draw again). */
  moved(layer: LabelLayer): boolean {
    return this.drawnAs.get(layer) !== placedAs(layer);
  }

  /**
   * Draw a view's labels over it: the renderer's viewport and scissor are the
   * view's, `width` × `height` CSS pixels. (Each label is placed in the
   * view's drawing, on the canvas's pixels, so it stays with the point it
   * names; the page's element may lie up to a pixel from it, since the
   * view's box need not start on a whole pixel of the canvas.)
   */
  draw(renderer: WebGLRenderer, layer: LabelLayer, width: number, height: number): void {
    const s = this.scale, m = LABEL_MARGIN, shown = layer.shown;
    this.drawnAs.set(layer, placedAs(layer));
    if (shown.length > this.capacity) this.grow(shown.length);
    const pos = this.geometry.getAttribute('position') as BufferAttribute, uv = this.geometry.getAttribute('uv') as BufferAttribute;
    let n = 0;
    for (const l of shown) {
      const slot = this.slots.get(l.key);
      if (!slot) continue;
      const x0 = Math.round((l.left - m) * s), y0 = Math.round((l.top - m) * s), x1 = x0 + slot.w, y1 = y0 + slot.h;
      const u0 = slot.x / this.canvas.width, v0 = slot.y / this.canvas.height;
      const u1 = (slot.x + slot.w) / this.canvas.width, v1 = (slot.y + slot.h) / this.canvas.height;
      pos.array.set([x0, y0, 0, x1, y0, 0, x1, y1, 0, x0, y1, 0], n * 12);
      uv.array.set([u0, v0, u1, v0, u1, v1, u0, v1], n * 8);
      n++;
    }
    if (n === 0) return;
    pos.needsUpdate = uv.needsUpdate = true;
    this.geometry.setDrawRange(0, n * 6);
    (this.material.uniforms.size!.value as Vector2).set(width * s, height * s);
    renderer.render(this.scene, this.camera);
  }

  dispose(): void {
    this.texture.dispose();
    this.geometry.dispose();
    this.material.dispose();
  }

  /** The label's place in the atlas, painted now if its look is new; null when the atlas is full. */
  private slotOf(l: ShownLabel): Slot | null {
    const known = this.slots.get(l.key);
    if (known) return known;
    const s = this.scale, m = LABEL_MARGIN;
    const w = Math.ceil((l.w + 2 * m) * s), h = Math.ceil((l.h + 2 * m) * s);
    if (this.shelf.x + w > this.canvas.width) this.shelf = { x: 0, y: this.shelf.y + this.shelf.h + GUTTER, h: 0 };
    if (w > this.canvas.width || this.shelf.y + h > this.canvas.height) return null;
    const slot = { x: this.shelf.x, y: this.shelf.y, w, h };
    this.shelf.x += w + GUTTER;
    this.shelf.h = Math.max(this.shelf.h, h);
    const g = this.g;
    g.save();
    g.beginPath();
    g.rect(slot.x, slot.y, w, h);
    g.clip();
    g.setTransform(s, 0, 0, s, slot.x + m * s, slot.y + m * s);
    paintLabel(g, l.el, l.w, l.h, s);
    g.restore();
    this.slots.set(l.key, slot);
    // (A box of depth 1: three.js's Box3, which the first frame's chunk has already; Box2 would add to it.)
    const box = new Box3(new Vector3(slot.x, slot.y, 0), new Vector3(slot.x + w, slot.y + h, 1));
    if (this.dirty === null) this.dirty = box;
    else if (this.dirty !== 'all') this.dirty.union(box);
    return slot;
  }

  /** An empty atlas for this pixel ratio. */
  private reset(scale: number): void {
    this.scale = scale;
    const k = Math.ceil(scale);
    if (this.canvas.width !== ATLAS_W * k || this.canvas.height !== ATLAS_H * k) {
      this.canvas.width = ATLAS_W * k;
      this.canvas.height = ATLAS_H * k;
      // (A texture's size is fixed once it is on the GPU: a new size makes it again.)
      this.texture.dispose();
    } else this.g.clearRect(0, 0, this.canvas.width, this.canvas.height);
    this.slots.clear();
    this.shelf = { x: 0, y: 0, h: 0 };
    this.dirty = 'all';
  }

  /** Room for at least `n` quads (two triangles each). */
  private grow(n: number): void {
    this.capacity = Math.max(n, 2 * this.capacity, 16);
    this.geometry.dispose(); // (the old buffers leave the GPU; the geometry is uploaded again with the new ones)
    const index = new Uint32Array(this.capacity * 6);
    for (let i = 0; i < this.capacity; i++) index.set([4 * i, 4 * i + 2, 4 * i + 1, 4 * i, 4 * i + 3, 4 * i + 2], 6 * i); // (counter-clockwise on the screen: y grows down)
    this.geometry.setAttribute('position', new BufferAttribute(new Float32Array(this.capacity * 12), 3));
    this.geometry.setAttribute('uv', new BufferAttribute(new Float32Array(this.capacity * 8), 2));
    this.geometry.setIndex(new BufferAttribute(index, 1));
  }
}

/*
 * A label painted on a 2D canvas as the page shows it: its box (the
 * background, the border, a ring from `box-shadow`), then its text with its
 * `text-shadow` halo, all read from the label's computed style. The atlas
 * and the exported picture (snapshot.ts) both paint with it.
 */

/** Paint `el`'s look into `g`, the label's box at (0, 0) and `w` × `h` CSS pixels; `scale` is the canvas's device pixels per CSS pixel (shadows are not scaled by the transform). */
export function paintLabel(g: CanvasRenderingContext2D, el: HTMLElement, w: number, h: number, scale: number): void {
  const cs = getComputedStyle(el);
  const radius = cornerRadius(cs.borderTopLeftRadius, w, h);
  const border = parseFloat(cs.borderTopWidth) || 0;
  // A ring outside the box (box-shadow 0 0 0 <spread>): the probe marker's halo.
  const ring = /^(rgba?\([^)]*\)|#\w+|[a-z]+) 0px 0px 0px ([\d.]+)px/.exec(cs.boxShadow);
  if (ring) {
    const s = parseFloat(ring[2]!);
    const p = new Path2D();
    p.roundRect(-s, -s, w + 2 * s, h + 2 * s, radius + s);
    p.roundRect(0, 0, w, h, radius);
    g.fillStyle = ring[1]!;
    g.fill(p, 'evenodd');
  }
  if (!transparent(cs.backgroundColor)) {
    g.beginPath();
    g.roundRect(0, 0, w, h, radius);
    g.fillStyle = cs.backgroundColor;
    g.fill();
  }
  if (border > 0 && !transparent(cs.borderTopColor)) {
    g.beginPath();
    g.roundRect(border / 2, border / 2, w - border, h - border, Math.max(0, radius - border / 2));
    g.lineWidth = border;
    g.strokeStyle = cs.borderTopColor;
    g.stroke();
  }
  const text = el.textContent?.trim() ?? '';
  if (!text) return;
  g.font = `${cs.fontStyle} ${cs.fontWeight} ${cs.fontSize} ${cs.fontFamily}`;
  g.textBaseline = 'alphabetic';
  g.textAlign = 'left';
  const left = border + (parseFloat(cs.paddingLeft) || 0);
  const top = border + (parseFloat(cs.paddingTop) || 0);
  const width = w - left - border - (parseFloat(cs.paddingRight) || 0);
  const lineHeight = cs.lineHeight === 'normal' ? 1.2 * parseFloat(cs.fontSize) : parseFloat(cs.lineHeight);
  const lines = /nowrap|pre/.test(cs.whiteSpace) ? [text] : wrap(g, text, width);
  const m = g.measureText(text);
  // Each line's glyphs sit in the middle of its line box (CSS's half-leading).
  const baseline = Math.floor(((lineHeight - (m.fontBoundingBoxAscent + m.fontBoundingBoxDescent)) / 2 + m.fontBoundingBoxAscent) * scale) / scale;
  const shadows = parseShadows(cs.textShadow);
  lines.forEach((line, i) => {
    const y = top + i * lineHeight + baseline;
    for (const s of shadows) {
      g.shadowColor = s.color;
      g.shadowBlur = s.blur * scale;
      g.shadowOffsetX = s.x * scale;
      g.shadowOffsetY = s.y * scale;
      g.fillStyle = s.color;
      g.fillText(line, left, y);
    }
    g.shadowColor = 'transparent';
    g.shadowBlur = g.shadowOffsetX = g.shadowOffsetY = 0;
    g.fillStyle = cs.color;
    g.fillText(line, left, y);
  });
}

/** How far a label's look reaches outside its box (its halo and ring), CSS pixels. */
export const LABEL_MARGIN = 5;

const transparent = (color: string) => color === 'transparent' || /rgba\(.*,\s*0\)$/.test(color);

/** A computed corner radius ("4px", "50%") in CSS pixels. */
function cornerRadius(value: string, w: number, h: number): number {
  const r = parseFloat(value) || 0;
  return Math.min(value.endsWith('%') ? (r / 100) * Math.min(w, h) : r, w / 2, h / 2);
}

/** The computed `text-shadow` ("rgb(…) 0px 0px 3px, …") as colours, offsets and blur radii. */
function parseShadows(value: string): { color: string; x: number; y: number; blur: number }[] {
  if (value === 'none') return [];
  return value.split(/,(?![^(]*\))/).flatMap((s) => {
    const m = /^\s*(rgba?\([^)]*\)|#\w+|[a-z]+)\s+(-?[\d.]+)px\s+(-?[\d.]+)px(?:\s+([\d.]+)px)?/.exec(s);
    return m ? [{ color: m[1]!, x: +m[2]!, y: +m[3]!, blur: +(m[4] ?? 0) }] : [];
  });
}

/** Words into lines no wider than `width` (a word longer than the line keeps a line of its own). */
function wrap(g: CanvasRenderingContext2D, text: string, width: number): string[] {
  const lines: string[] = [];
  let line = '';
  for (const word of text.split(/\s+/)) {
    const next = line ? `${line} ${word}` : word;
    if (line && g.measureText(next).width > width + 0.5) {
      lines.push(line);
      line = word;
    } else line = next;
  }
  if (line) lines.push(line);
  return lines;
}
