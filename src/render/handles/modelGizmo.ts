/**
 * The move / rotate / scale gizmo on the model in the world view (three.js
 * TransformControls); a drag previews and is one undo step.
 * - On one step of M = S₁ · … · Sₖ (the step chosen in the panel): the gizmo
 *   sits in the frame that step acts in, S₁ · … · Sᵢ₋₁, and edits that step
 *   alone: a translate step's t, a rotate step's θ (one ring, about its axis),
 *   a scale step's s. A typed matrix step has no handle.
 * - With no step chosen and the five steps T · Rx · Ry · Rz · S, it edits
 *   them together: t, the rotation (Euler XYZ) and s, in the world's axes.
 *   Keys while the world view has focus: W move, E rotate, R scale; the
 *   view's buttons send the same as a 'gizmo-mode' event.
 * TransformControls comes in a chunk of its own after the first frame: the
 * picture does not wait for it.
 */
import { Euler, Matrix4, Object3D, Quaternion, Vector3, type Camera } from 'three';
import type { TransformControls } from 'three/addons/controls/TransformControls.js';
import { viewsAfterFirstFrame } from '../firstFrame';
import type { CSS2DObject } from 'three/addons/renderers/CSS2DRenderer.js';
import type { PipelineParams } from '../../core/pipeline/pipeline';
import { identity } from '../../core/math/mat4';
import { worldFromParentOf } from '../../core/parts/tree';
import { axisVector, isOn, trsOfSteps, type ModelingStep } from '../../core/pipeline/modeling';
import { partialProducts, stepSymbol, withStep } from '../../core/pipeline/stepReadings';
import { latestInTask, whenIdle } from '../../state/deferred';
import { label } from '../primitives';
import { PRIORITY } from '../labelLayer';
import type { Editor } from './editor';

export type GizmoMode = 'translate' | 'rotate' | 'scale';
const DEG = Math.PI / 180;
/** The gizmo is built when the page is idle, or this long after its code came at the latest. */
const GIZMO_IDLE_MS = 2000;
const fmt = (v: number) => String(Number(v.toPrecision(4))).replace('-', '−');

/** What the gizmo edits: the five steps together, one step (its index), or nothing. */
type Target = { kind: 'trs' } | { kind: 'step'; index: number; step: ModelingStep } | null;

/** The angle in degrees of a turn about one of the proxy's own axes (its quaternion is about that axis alone). */
function turnAbout(q: Quaternion, axis: 'x' | 'y' | 'z'): number {
  const deg = (2 * Math.atan2(q[axis], q.w)) / DEG;
  return deg > 180 ? deg - 360 : deg <= -180 ? deg + 360 : deg;
}

export class ModelGizmo {
  /** The frame the edited step acts in (S₁ · … · Sᵢ₋₁, and a typed axis turned to z): the proxy's parent. */
  readonly frame = new Object3D();
  readonly proxy = new Object3D();
  private target: Target = null;
  private steps: readonly ModelingStep[] = [];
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
    this.frame.matrixAutoUpdate = false;
    this.frame.add(this.proxy);
    parent.add(this.frame, this.readout);
    this.readout.visible = false;
    const show = () => {
      this.build();
      const c = this.controls;
      if (!c) return;
      const v = (this.hovering || element.contains(document.activeElement) || c.dragging) && this.target !== null;
      // Hidden, the gizmo leaves the scene: three.js updates the matrices of hidden objects too, and the gizmo's
      // updateMatrixWorld turns each of its handles to the camera (its own code) in every frame of the view.
      const helper = c.getHelper();
      helper.visible = v;
      if (v && helper.parent !== parent) {
        parent.add(helper);
        helper.updateMatrixWorld(true); // (a touch's pointerdown picks a handle before the next frame)
      } else if (!v && helper.parent === parent) parent.remove(helper);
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
    this.show = show;
    const setMode = (m: GizmoMode) => {
      this.mode = m;
      if (this.target?.kind !== 'step') this.controls?.setMode(m);
      element.dispatchEvent(new CustomEvent('gizmo-mode-changed', { detail: m }));
      onChange();
    };
    element.addEventListener('keydown', (e) => {
      const m = ({ w: 'translate', e: 'rotate', r: 'scale' } as const)[e.key.toLowerCase() as 'w'];
      if (m && !e.ctrlKey && !e.metaKey && !e.altKey && e.target === element) setMode(m);
    });
    element.addEventListener('gizmo-mode', (e) => setMode((e as CustomEvent<GizmoMode>).detail));

    // three.js's TransformControls come right after the first frame. Its gizmo (a hundred-odd meshes of handles and
    // pickers, 20–90 ms) is built when the page is next idle, after the panels, or at once if the pointer or the
    // focus comes to the view before.
    void viewsAfterFirstFrame().then(({ TransformControls }) => {
      if (this.disposed) return;
      this.build = () => {
        this.build = () => {};
        if (!this.disposed) buildControls(TransformControls);
      };
      // (Without requestIdleCallback, a moment after the panels' task.)
      whenIdle(() => this.build(), GIZMO_IDLE_MS, 300);
    });
    const buildControls = (Controls: typeof TransformControls) => {
      const c = new Controls(camera, surface);
      this.controls = c;
      c.setSize(1.5);
      c.setMode(this.mode);
      c.attach(this.proxy);
      c.addEventListener('change', onChange);
      // The gizmo moves the proxy in the pointer's event; the document follows in a task after the frame's.
      const follow = latestInTask(() => {
        const p = this.proxy;
        const t = this.target;
        if (t?.kind === 'step') return this.followStep(t.index, t.step, editor);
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
      if (this.followed) this.update(...this.followed);
      show();
    };
  }
  private disposed = false;
  private show: () => void = () => {};
  /** What update last followed: the gizmo, built after it, takes its mode and axes from it. */
  private followed: [PipelineParams, number | null] | null = null;
  /** Build the gizmo, once its code has come (until then, and once built, nothing). */
  private build: () => void = () => {};
  /** The target last shown (the gizmo's visibility follows a change of it). */
  private shown = 'trs';

  /** The step i's new value from the proxy, previewed, with a readout of it. */
  private followStep(i: number, step: ModelingStep, editor: Editor): void {
    const p = this.proxy;
    let next: ModelingStep, text: string;
    if (step.kind === 'translate') {
      next = { ...step, by: p.position.toArray() };
      text = `t = (${next.by.map(fmt).join(', ')})`;
    } else if (step.kind === 'scale') {
      next = { ...step, by: p.scale.toArray() };
      text = `s = (${next.by.map(fmt).join(', ')})`;
    } else if (step.kind === 'rotate') {
      next = { ...step, deg: turnAbout(p.quaternion, typeof step.axis === 'string' ? step.axis : 'z') };
      text = `θ = ${fmt(next.deg)}°`;
    } else return;
    const problems = editor.edit({ modeling: { steps: withStep(this.steps, i, next) } }, true);
    this.readout.element.textContent = `${stepSymbol(i)}: ${text}${problems[0] ? ` — ${problems[0]}` : ''}`;
    this.readout.position.copy(p.getWorldPosition(new Vector3()));
    this.readout.visible = true;
  }

  /**
   * Follow the document (unless the gizmo is being dragged: then the document
   * follows it). `selected` is the step chosen in the panel, or null.
   */
  update(params: PipelineParams, selected: number | null = null): void {
    this.followed = [params, selected];
    if (this.controls?.dragging) return;
    const steps = params.modeling.steps;
    this.steps = steps;
    const chosen = selected !== null ? steps[selected] : undefined;
    const trs = trsOfSteps(steps);
    this.target =
      chosen && isOn(chosen) && chosen.kind !== 'matrix'
        ? { kind: 'step', index: selected!, step: chosen }
        : trs
          ? { kind: 'trs' }
          : null;
    const p = this.proxy;
    p.position.set(0, 0, 0);
    p.quaternion.identity();
    p.scale.set(1, 1, 1);
    // (In a scene of parts, the part's steps act in its parent's frame.)
    const frame = new Matrix4().fromArray(
      params.parts ? worldFromParentOf(params.parts, params.part ?? 0) : identity(),
    );
    const c = this.controls;
    if (this.target?.kind === 'step') {
      const { index, step } = this.target;
      // The frame the step acts in: the product of the steps before it that are on.
      const before = partialProducts(steps.slice(0, index)).frames;
      frame.multiply(new Matrix4().fromArray(before[before.length - 1]!));
      if (step.kind === 'translate') p.position.set(...step.by);
      else if (step.kind === 'scale') p.scale.set(...step.by);
      else if (step.kind === 'rotate') {
        const a = typeof step.axis === 'string' ? step.axis : 'z';
        // A typed axis: the frame turned so that its z is the axis, and the ring about z.
        if (typeof step.axis !== 'string')
          frame.multiply(
            new Matrix4().makeRotationFromQuaternion(
              new Quaternion().setFromUnitVectors(new Vector3(0, 0, 1), new Vector3(...axisVector(step.axis))),
            ),
          );
        p.quaternion.setFromAxisAngle(new Vector3(...axisVector(a)), step.deg * DEG);
      }
      if (c) {
        c.setMode(step.kind as GizmoMode);
        c.setSpace('local');
        const ring = step.kind === 'rotate' ? (typeof step.axis === 'string' ? step.axis : 'z') : null;
        c.showX = !ring || ring === 'x';
        c.showY = !ring || ring === 'y';
        c.showZ = !ring || ring === 'z';
      }
    } else if (trs) {
      p.position.set(...trs.translation);
      p.rotation.copy(new Euler(trs.rotationDeg[0] * DEG, trs.rotationDeg[1] * DEG, trs.rotationDeg[2] * DEG, 'XYZ'));
      p.scale.set(...trs.scale);
      if (c) {
        c.setMode(this.mode);
        c.setSpace('world');
        c.showX = c.showY = c.showZ = true;
      }
    }
    this.frame.matrix.copy(frame);
    this.frame.matrixWorldNeedsUpdate = true;
    this.frame.updateMatrixWorld(true);
    const key = this.target ? `${this.target.kind}${this.target.kind === 'step' ? this.target.index : ''}` : '';
    if (key !== this.shown) this.show();
    this.shown = key;
  }

  dispose(): void {
    this.disposed = true;
    this.controls?.detach();
    this.controls?.dispose();
  }
}
