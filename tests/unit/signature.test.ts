import { describe, expect, it } from 'vitest';
import {
  BufferGeometry,
  Float32BufferAttribute,
  Group,
  Mesh,
  MeshBasicMaterial,
  Object3D,
  PerspectiveCamera,
  Scene,
  ShaderMaterial,
  Matrix4,
} from 'three';
import { drawSignature, sameSignature } from '../../src/render/signature';

/** A scene like a view's: a mesh with a shader uniform, a line-like mesh, and a label-like object. */
function scene() {
  const s = new Scene();
  const g = new BufferGeometry();
  g.setAttribute('position', new Float32BufferAttribute([0, 0, 0, 1, 0, 0, 0, 1, 0], 3));
  const shader = new ShaderMaterial({
    uniforms: { spaceFromObject: { value: new Matrix4() }, morph: { value: 0 }, map: { value: null } },
  });
  const mesh = new Mesh(g, shader);
  const basic = new Mesh(g, new MeshBasicMaterial({ color: 0x336699 }));
  const label = Object.assign(new Object3D(), { isCSS2DObject: true });
  const group = new Group();
  group.add(basic, label);
  s.add(mesh, group);
  const camera = new PerspectiveCamera(40, 1.5, 0.1, 100);
  camera.position.set(0, 0, 5);
  const sig = () => {
    camera.updateMatrixWorld();
    s.updateMatrixWorld();
    return drawSignature(s, camera);
  };
  return { s, mesh, basic, label, group, camera, shader, g, sig };
}

describe('drawSignature: a view is drawn again exactly when what it draws changed', () => {
  it('the same scene gives the same signature', () => {
    const t = scene();
    expect(sameSignature(t.sig(), t.sig())).toBe(true);
  });

  it('each change that shows in the pixels changes it', () => {
    const changes: [string, (t: ReturnType<typeof scene>) => void][] = [
      ['an object moves', (t) => t.basic.position.set(1, 0, 0)],
      ['the observer moves', (t) => t.camera.position.set(1, 0, 5)],
      [
        'the observer zooms',
        (t) => {
          t.camera.fov = 30;
          return t.camera.updateProjectionMatrix();
        },
      ],
      ['a uniform matrix', (t) => t.shader.uniforms.spaceFromObject!.value.makeScale(2, 1, 1)],
      ['a uniform number', (t) => (t.shader.uniforms.morph!.value = 0.5)],
      ['a colour', (t) => t.basic.material.color.set(0xff0000)],
      ['a buffer rewritten', (t) => (t.g.getAttribute('position').needsUpdate = true)],
      ['a new geometry', (t) => (t.basic.geometry = t.g.clone())],
      ['an object hidden', (t) => (t.group.visible = false)],
      ['a draw range', (t) => t.g.setDrawRange(0, 3)],
      ['an object drawn in another order', (t) => (t.basic.renderOrder = 2)],
      [
        "a group drawing what it holds in another order (three.js sorts by a group's renderOrder)",
        (t) => (t.group.renderOrder = 1),
      ],
      ['an object that draws added', (t) => t.group.add(new Mesh(t.g, new MeshBasicMaterial()))],
    ];
    for (const [name, change] of changes) {
      const t = scene();
      const before = t.sig();
      change(t);
      expect(sameSignature(before, t.sig()), name).toBe(false);
    }
  });

  it('what draws nothing added, moved or turned (a holder of handles not shown yet) does not', () => {
    const t = scene();
    const before = t.sig();
    const holder = new Group();
    const handle = new Mesh(t.g, new MeshBasicMaterial());
    handle.visible = false;
    holder.add(handle, new Object3D());
    t.s.add(holder);
    holder.position.set(1, 2, 3);
    expect(sameSignature(before, t.sig())).toBe(true);
    handle.visible = true;
    expect(sameSignature(before, t.sig()), 'the handle shown').toBe(false);
  });

  it('a label (DOM, laid out apart) moving does not', () => {
    const t = scene();
    const before = t.sig();
    t.label.position.set(3, 3, 3);
    expect(sameSignature(before, t.sig())).toBe(true);
  });

  it('a uniform the draw derives itself (marked derived) does not, and a rounding difference does not', () => {
    const t = scene();
    const glFromShown = { value: new Matrix4(), derived: true };
    t.shader.uniforms.glFromShown = glFromShown;
    const before = t.sig();
    // (bindGlFromShown writes it in onBeforeRender, from the camera and displayFromSpace, which the signature lists.)
    glFromShown.value.makeTranslation(-344.6666666666667, -215, -100);
    expect(sameSignature(before, t.sig())).toBe(true);
    // The same place computed another way: 345.1724137931035 and 345.17241379310343 draw the same pixels.
    t.basic.position.set(345.1724137931035, 0, 0);
    const placed = t.sig();
    t.basic.position.set(345.17241379310343, 0, 0);
    expect(sameSignature(placed, t.sig())).toBe(true);
    t.basic.position.set(345.1725, 0, 0);
    expect(sameSignature(placed, t.sig()), 'a ten-thousandth of a unit moved').toBe(false);
  });

  it('a value it cannot read never matches: such a view is always drawn', () => {
    const t = scene();
    t.shader.uniforms.odd = { value: Symbol('odd') };
    expect(sameSignature(t.sig(), t.sig())).toBe(false);
  });
});
