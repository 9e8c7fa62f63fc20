/**
 * Drag handles drawn in a view: small spheres of constant screen size,
 * shown while the pointer is over the view (or it has focus), picked before
 * the orbit controls see the pointer, and dragged with mouse or touch. While
 * one is dragged a label shows the value it changes.
 */
import {
  Group,
  Mesh,
  MeshBasicMaterial,
  Raycaster,
  SphereGeometry,
  Vector2,
  Vector3,
  type Camera,
  type Object3D,
} from 'three';
import type { CSS2DObject } from 'three/addons/renderers/CSS2DRenderer.js';
import { latestInTask } from '../../state/deferred';
import { label, type P3 } from '../primitives';
import { PRIORITY } from '../labelLayer';

const GEOMETRY = new SphereGeometry(1, 16, 12);
/** Handle radius as a fraction of its distance to the observer: a constant size on screen. */
const SCREEN_SIZE = 0.022;

export interface DragTarget {
  /** Where the handle is, in the view's space coordinates. */
  at: P3;
  color: string;
  /**
   * The pointer's ray (origin, direction) in the view's space coordinates has
   * moved; `forward` is the observer's viewing direction there. Apply it;
   * return the label text, a problem if the value was refused, and where the label goes.
   */
  drag(origin: P3, dir: P3, forward: P3): { label: string; problem?: string; at?: P3 };
  /** The handle was let go. */
  end(): void;
}

export class DragHandles extends Group {
  private targets: DragTarget[] = [];
  private meshes: Mesh[] = [];
  private readonly readout: CSS2DObject = label('', 'handle-readout', PRIORITY.readout);
  private active: { target: DragTarget; id: number } | null = null;
  private hovering = false;
  private readonly raycaster = new Raycaster();
  /** The drag's latest pointer position, applied in a task after the frame's (the event only records it). */
  private readonly step = latestInTask((e: PointerEvent) => this.apply(e));

  constructor(
    /** The view (hover and focus show the handles) and its drawing (the pointer's place). */
    element: HTMLElement,
    private readonly surface: HTMLElement,
    private readonly camera: Camera,
    private readonly controls: { enabled: boolean },
    /** The group the handles live in (its matrix is the view's display transform). */
    private readonly space: Object3D,
    private readonly onChange: () => void,
  ) {
    super();
    this.readout.visible = false;
    this.add(this.readout);
    this.visible = false;
    const show = (v: boolean) => {
      if (this.visible === v || this.active) return;
      this.visible = v;
      onChange();
    };
    element.addEventListener('pointerenter', () => {
      this.hovering = true;
      return show(true);
    });
    element.addEventListener('pointerleave', () => {
      this.hovering = false;
      return show(element.contains(document.activeElement));
    });
    element.addEventListener('focusin', () => show(true));
    element.addEventListener('focusout', () => show(this.hovering));
    // Capture phase: a handle under the pointer is taken before the orbit controls start.
    surface.addEventListener('pointerdown', (e) => this.down(e), { capture: true });
    surface.addEventListener('pointermove', (e) => this.move(e), { capture: true });
    surface.addEventListener('pointerup', (e) => this.release(e), { capture: true });
    surface.addEventListener('pointercancel', (e) => this.release(e), { capture: true });
  }

  /** Replace the set of handles (after every pipeline change). */
  setTargets(targets: DragTarget[]): void {
    this.targets = targets;
    while (this.meshes.length > targets.length) {
      const m = this.meshes.pop()!;
      this.remove(m);
      (m.material as MeshBasicMaterial).dispose();
    }
    while (this.meshes.length < targets.length) {
      const m = new Mesh(GEOMETRY, new MeshBasicMaterial({ depthTest: false }));
      m.renderOrder = 10;
      m.onBeforeRender = (_r, _s, cam) => {
        const d = m.getWorldPosition(new Vector3()).distanceTo(cam.getWorldPosition(new Vector3()));
        m.scale.setScalar(Math.max(1e-6, d * SCREEN_SIZE));
        m.updateMatrixWorld();
      };
      this.meshes.push(m);
      this.add(m);
    }
    targets.forEach((t, i) => {
      const m = this.meshes[i]!;
      m.position.set(...t.at);
      (m.material as MeshBasicMaterial).color.set(t.color);
    });
  }

  private ray(e: PointerEvent): { origin: P3; dir: P3; forward: P3 } {
    const r = this.surface.getBoundingClientRect();
    const ndc = new Vector2(((e.clientX - r.left) / r.width) * 2 - 1, -((e.clientY - r.top) / r.height) * 2 + 1);
    this.raycaster.setFromCamera(ndc, this.camera);
    // Into the view's space coordinates: undo the display transform.
    this.space.updateMatrixWorld(true);
    const inv = this.space.matrixWorld.clone().invert();
    const o = this.raycaster.ray.origin.clone().applyMatrix4(inv);
    const d = this.raycaster.ray.direction.clone().transformDirection(inv);
    const f = this.camera.getWorldDirection(new Vector3()).transformDirection(inv);
    return { origin: [o.x, o.y, o.z], dir: [d.x, d.y, d.z], forward: [f.x, f.y, f.z] };
  }

  private down(e: PointerEvent): void {
    if (!this.visible && e.pointerType === 'mouse') return;
    const r = this.surface.getBoundingClientRect();
    const ndc = new Vector2(((e.clientX - r.left) / r.width) * 2 - 1, -((e.clientY - r.top) / r.height) * 2 + 1);
    this.raycaster.setFromCamera(ndc, this.camera);
    // Touch has no hover: fingers get a larger target.
    const grow = e.pointerType === 'touch' ? 2.2 : 1.4;
    this.meshes.forEach((m) => {
      m.scale.multiplyScalar(grow);
    });
    this.updateMatrixWorld(true);
    const hit = this.raycaster.intersectObjects(this.meshes, false)[0];
    this.meshes.forEach((m) => {
      m.scale.divideScalar(grow);
    });
    if (!hit) return;
    const target = this.targets[this.meshes.indexOf(hit.object as Mesh)];
    if (!target) return;
    e.stopImmediatePropagation();
    e.preventDefault();
    this.surface.setPointerCapture(e.pointerId);
    this.active = { target, id: e.pointerId };
    this.visible = true;
    this.controls.enabled = false;
  }

  private move(e: PointerEvent): void {
    if (!this.active || this.active.id !== e.pointerId) return;
    e.stopImmediatePropagation();
    this.step(e);
  }

  private apply(e: PointerEvent): void {
    if (!this.active) return;
    const { origin, dir, forward } = this.ray(e);
    const r = this.active.target.drag(origin, dir, forward);
    this.readout.element.textContent = r.problem ? `${r.label} — ${r.problem}` : r.label;
    this.readout.element.classList.toggle('problem', !!r.problem);
    this.readout.position.set(...(r.at ?? this.active.target.at));
    this.readout.visible = true;
    this.onChange();
  }

  private release(e: PointerEvent): void {
    if (!this.active || this.active.id !== e.pointerId) return;
    e.stopImmediatePropagation();
    this.step.flush();
    this.active.target.end();
    this.active = null;
    this.readout.visible = false;
    this.controls.enabled = true;
    this.visible = this.hovering;
    this.onChange();
  }

  /** Whether a handle is being dragged (the view must not pick or orbit). */
  get dragging(): boolean {
    return this.active !== null;
  }

  override dispose(): void {
    this.meshes.forEach((m) => {
      (m.material as MeshBasicMaterial).dispose();
    });
  }
}
