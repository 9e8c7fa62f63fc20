/**
 * A view's observer: its camera's orbit, pan and zoom, by three.js's
 * OrbitControls. The controls come in a chunk of their own after the first
 * frame (firstFrame.ts), which does not need them; until then the target and
 * the saved framing are kept here, so a view frames and resets the same way
 * before and after, and what the view asked of the controls is done when they come.
 */
import type { Camera, OrthographicCamera, PerspectiveCamera, Vector3 } from 'three';
import type { OrbitControls } from 'three/addons/controls/OrbitControls.js';
import { afterFirstFrameLoad } from '../firstFrame';

/** The controls' chunk, loaded once after the first frame. */
export const orbitControlsLoaded = afterFirstFrameLoad(() => import('three/addons/controls/OrbitControls.js'));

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
    void orbitControlsLoaded().then(({ OrbitControls }) => {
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
}
