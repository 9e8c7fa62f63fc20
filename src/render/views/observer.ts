/**
 * A view's observer: its camera's orbit, pan and zoom, by three.js's
 * OrbitControls. The controls come in a chunk of their own after the first
 * frame (firstFrame.ts), which does not need them; until then the target and
 * the saved framing are kept here, so a view frames and resets the same way
 * before and after, and what the view asked of the controls is done when they come.
 */
import type { Camera, OrthographicCamera, PerspectiveCamera, Vector3 } from 'three';
import type { OrbitControls } from 'three/addons/controls/OrbitControls.js';
import { viewsAfterFirstFrame } from '../firstFrame';

export class Observer {
  /** three.js's controls, once loaded. */
  controls: OrbitControls | null = null;
  private readonly saved: { target: Vector3; position: Vector3; zoom: number };
  private on = true;
  private readonly setups: ((c: OrbitControls) => void)[] = [];
  private disposed = false;

  constructor(
    private readonly camera: PerspectiveCamera | OrthographicCamera,
    element: HTMLElement,
    /** What the controls orbit around (the controls take this vector as theirs). */
    readonly target: Vector3,
  ) {
    this.saved = { target: target.clone(), position: camera.position.clone(), zoom: camera.zoom };
    // (three.js's controls come right after the first frame.)
    void viewsAfterFirstFrame().then(({ OrbitControls }) => {
      if (this.disposed) return;
      // The camera stays exactly where the view framed it (the controls' first update would round it through
      // their spherical coordinates, and every view would be drawn again for nothing).
      const at = { position: camera.position.clone(), quaternion: camera.quaternion.clone() };
      const c = new OrbitControls(camera as Camera, element);
      camera.position.copy(at.position);
      camera.quaternion.copy(at.quaternion);
      c.target = this.target;
      c.enabled = this.on;
      c.target0.copy(this.saved.target);
      c.position0.copy(this.saved.position);
      c.zoom0 = this.saved.zoom;
      this.controls = c;
      this.setups.forEach((f) => {
        f(c);
      });
    });
  }

  /** Set the controls up (their buttons, their events) now, or when they come. */
  configure(f: (c: OrbitControls) => void): void {
    if (this.controls) f(this.controls);
    else this.setups.push(f);
  }

  /** Look at the target from where the camera is (the controls' update, which also applies their pending turns). */
  update(): void {
    if (this.controls) this.controls.update();
    else this.camera.lookAt(this.target);
  }

  /** Keep this framing for reset. */
  saveState(): void {
    this.saved.target.copy(this.target);
    this.saved.position.copy(this.camera.position);
    this.saved.zoom = this.camera.zoom;
    this.controls?.saveState();
  }

  /** Back to the kept framing. */
  reset(): void {
    if (this.controls) {
      this.controls.reset();
      return;
    }
    this.target.copy(this.saved.target);
    this.camera.position.copy(this.saved.position);
    this.camera.zoom = this.saved.zoom;
    this.camera.updateProjectionMatrix();
    this.update();
  }

  /** Off while a handle or the gizmo is dragged. */
  get enabled(): boolean {
    return this.on;
  }
  set enabled(on: boolean) {
    this.on = on;
    if (this.controls) this.controls.enabled = on;
  }

  dispose(): void {
    this.disposed = true;
    this.controls?.dispose();
  }

  /**
   * A key's move: the arrow keys orbit (5° a press), Shift + arrows pan, + and
   * − (or Page Up and Page Down) zoom; Home asks for the first view back (the
   * view frames it). What it did, or null for a key that is none of these
   * (or before the controls come, right after the first frame).
   */
  byKey(key: string, shift: boolean): 'moved' | 'home' | null {
    const c = this.controls;
    if (!c) return null;
    if (key === 'Home' && !shift) return 'home';
    // (OrbitControls scales the distance by the factor it is given, the way its wheel does: below 1 goes in, and
    // dollyOut divides by it. A factor above 1 turned + into a zoom out.)
    const step = Math.PI / 36,
      px = 24,
      zoom = 1 / 1.15;
    const act: Record<string, () => void> = shift
      ? {
          ArrowLeft: () => c.pan(px, 0),
          ArrowRight: () => c.pan(-px, 0),
          ArrowUp: () => c.pan(0, px),
          ArrowDown: () => c.pan(0, -px),
        }
      : {
          ArrowLeft: () => c.rotateLeft(step),
          ArrowRight: () => c.rotateLeft(-step),
          ArrowUp: () => c.rotateUp(step),
          ArrowDown: () => c.rotateUp(-step),
          '+': () => c.dollyIn(zoom),
          '=': () => c.dollyIn(zoom),
          PageUp: () => c.dollyIn(zoom),
          '-': () => c.dollyOut(zoom),
          PageDown: () => c.dollyOut(zoom),
        };
    const run = act[key];
    if (!run) return null;
    run();
    return 'moved';
  }
}
