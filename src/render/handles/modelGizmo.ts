/**
 * The move / rotate / scale gizmo on the model in the world view (three.js
 * TransformControls). It edits M through t, the rotation (Euler XYZ, as
 * M = T · Rx · Ry · Rz · S) and s; a drag previews and is one undo step.
 * Keys while the world view has focus: W move, E rotate, R scale; the view's
 * buttons send the same as a 'gizmo-mode' event. TransformControls comes in
 * a chunk of its own after the first frame: the picture does not wait for it.
 */
import { Euler, Object3D, type Camera } from 'three';
import type { TransformControls } from 'three/addons/controls/TransformControls.js';
import { afterFirstFrameLoad } from '../firstFrame';
import type { CSS2DObject } from 'three/addons/renderers/CSS2DRenderer.js';
import type { PipelineParams } from '../../core/pipeline';
import { latestInTask } from '../../state/deferred';
import { label } from '../primitives';
import { PRIORITY } from '../labelLayer';
import type { Editor } from './editor';

/** three.js's TransformControls, loaded once after the first frame. */
const transformControlsLoaded = afterFirstFrameLoad(() => import('three/addons/controls/TransformControls.js'));

export type GizmoMode = 'translate' | 'rotate' | 'scale';
const DEG = Math.PI / 180;
const fmt = (v: number) => String(Number(v.toPrecision(4))).replace('-', '−');

export class ModelGizmo {
  readonly proxy = new Object3D();
  /** three.js's TransformControls, once loaded: after the first frame, which does not need it (firstFrame.ts). */
  controls: TransformControls | null = null;
  readonly readout: CSS2DObject = label('', 'handle-readout', PRIORITY.readout);
  private hovering = false;
  private mode: GizmoMode = 'translate';

  /** `element` is the view (hover, focus and the mode keys), `surface` its drawing (the pointer's place). */
  constructor(
    camera: Camera,
    element: HTMLElement,
    surface: HTMLElement,
    parent: Object3D,
    orbit: { enabled: boolean },
    editor: Editor,
    onChange: () => void,
  ) {
    parent.add(this.proxy, this.readout);
    this.readout.visible = false;
    const show = () => {
      const c = this.controls;
      if (!c) return;
      const v = this.hovering || element.contains(document.activeElement) || c.dragging;
      c.getHelper().visible = v;
      c.enabled = v;
      onChange();
    };
    element.addEventListener('pointerenter', () => {
      this.hovering = true;
      return show();
    });
    element.addEventListener('pointerleave', () => {
      this.hovering = false;
      return show();
    });
    element.addEventListener('focusin', show);
    element.addEventListener('focusout', show);
    const setMode = (m: GizmoMode) => {
      this.mode = m;
      this.controls?.setMode(m);
      element.dispatchEvent(new CustomEvent('gizmo-mode-changed', { detail: m }));
      onChange();
    };
    element.addEventListener('keydown', (e) => {
      const m = ({ w: 'translate', e: 'rotate', r: 'scale' } as const)[e.key.toLowerCase() as 'w'];
      if (m && !e.ctrlKey && !e.metaKey && !e.altKey && e.target === element) setMode(m);
    });
    element.addEventListener('gizmo-mode', (e) => setMode((e as CustomEvent<GizmoMode>).detail));

    void transformControlsLoaded().then(({ TransformControls }) => {
      if (this.disposed) return;
      const c = new TransformControls(camera, surface);
      this.controls = c;
      c.setSize(1.5);
      c.setMode(this.mode);
      c.attach(this.proxy);
      parent.add(c.getHelper());
      c.addEventListener('change', onChange);
      // The gizmo moves the proxy in the pointer's event; the document follows in a task after the frame's.
      const follow = latestInTask(() => {
        const p = this.proxy;
        const rotationDeg = [p.rotation.x / DEG, p.rotation.y / DEG, p.rotation.z / DEG];
        const problems = editor.edit(
          { modeling: { translation: p.position.toArray(), rotationDeg, scale: p.scale.toArray(), matrix: null } },
          true,
        );
        const mode = c.mode;
        const values =
          mode === 'translate' ? p.position.toArray() : mode === 'rotate' ? rotationDeg : p.scale.toArray();
        const name = mode === 'translate' ? 't' : mode === 'rotate' ? 'θ' : 's';
        this.readout.element.textContent = `${name} = (${values.map(fmt).join(', ')})${mode === 'rotate' ? '°' : ''}${problems[0] ? ` — ${problems[0]}` : ''}`;
        this.readout.position.copy(p.position);
        this.readout.visible = true;
      });
      c.addEventListener('objectChange', () => follow());
      c.addEventListener('dragging-changed', (e) => {
        orbit.enabled = !e.value;
        if (!e.value) {
          follow.flush();
          editor.commit();
          this.readout.visible = false;
          onChange();
        }
      });
      show();
    });
  }
  private disposed = false;

  /** Follow the document (unless the gizmo is being dragged: then the document follows it). */
  update(params: PipelineParams): void {
    if (this.controls?.dragging) return;
    const m = params.modeling;
    this.proxy.position.set(...m.translation);
    this.proxy.rotation.copy(new Euler(m.rotationDeg[0] * DEG, m.rotationDeg[1] * DEG, m.rotationDeg[2] * DEG, 'XYZ'));
    this.proxy.scale.set(...m.scale);
    this.proxy.updateMatrixWorld(true);
  }

  dispose(): void {
    this.disposed = true;
    this.controls?.detach();
    this.controls?.dispose();
  }
}
