/**
 * The benchmark's baseline: a bare three.js page that draws the same mesh
 * (the visualizer's default model, same triangles and colours) in six
 * scissored views of one canvas, on demand, both sides of every triangle like the visualizer. `window.__bench.frame()` draws one frame.
 * `?model=mesh-1m` draws the million-triangle mesh instead.
 *
 * An edit, as a bare page would do it: `__bench.edit(v)`, the slider's input and a pointer drag on the
 * canvas each change the mesh's turn and ask for a draw in the next animation frame (one per frame).
 */
import { Color, DoubleSide, FrontSide, Mesh, MeshBasicMaterial, PerspectiveCamera, Scene, WebGLRenderer } from 'three';
import { largeMesh, letterF } from '../../src/core/models/models';
import { modelGeometry } from '../../src/render/primitives';

// The visualizer's own model geometry, with its per-corner colours as three.js's standard colour attribute.
const geometry = modelGeometry(
  new URLSearchParams(location.search).get('model') === 'mesh-1m' ? largeMesh() : letterF(),
);
geometry.setAttribute('color', geometry.getAttribute('faceColor'));
const scene = new Scene();
// Both sides, as the visualizer draws them (a reflection or a cut shows back faces, drawn darker); `?side=front` culls back faces, for comparison.
const mesh = new Mesh(
  geometry,
  new MeshBasicMaterial({
    vertexColors: true,
    side: new URLSearchParams(location.search).get('side') === 'front' ? FrontSide : DoubleSide,
  }),
);
scene.add(mesh);

const canvas = document.getElementById('c') as HTMLCanvasElement;
const size = new URLSearchParams(location.search);
if (size.has('w')) canvas.style.width = `${Number(size.get('w'))}px`;
if (size.has('h')) canvas.style.height = `${Number(size.get('h'))}px`;
const renderer = new WebGLRenderer({ canvas, antialias: true, alpha: true });
renderer.setPixelRatio(Math.min(window.devicePixelRatio || 1, 2));
renderer.autoClear = false;
const cameras = Array.from({ length: 6 }, (_, i) => {
  const c = new PerspectiveCamera(35, 1, 0.1, 100);
  c.position.set(4 * Math.cos(i), 2, 4 * Math.sin(i) + 3);
  c.lookAt(0, 0, 0);
  return c;
});
const background = new Color('#fbfbfd');

function frame(): void {
  const w = canvas.clientWidth,
    h = canvas.clientHeight;
  renderer.setSize(w, h, false);
  renderer.setScissorTest(false);
  renderer.setClearColor(0x000000, 0);
  renderer.clear();
  renderer.setScissorTest(true);
  // Six views in a 3 × 2 grid with the visualizer's 6 px gaps.
  const vw = Math.floor((w - 12) / 3),
    vh = Math.floor((h - 6) / 2);
  cameras.forEach((cam, i) => {
    const x = (i % 3) * (vw + 6),
      y = (1 - Math.floor(i / 3)) * (vh + 6);
    cam.aspect = vw / vh;
    cam.updateProjectionMatrix();
    renderer.setViewport(x, y, vw, vh);
    renderer.setScissor(x, y, vw, vh);
    renderer.setClearColor(background, 1);
    renderer.clear();
    renderer.render(scene, cam);
  });
}

let first = true;
let asked = false;
/** Draw in the next animation frame, once however many edits come before it. */
function requestFrame(): void {
  if (asked) return;
  asked = true;
  requestAnimationFrame(() => {
    asked = false;
    frame();
    if (first) performance.mark('first-frame');
    first = false;
  });
}
requestFrame();
/** An edit: the mesh turns to v radians about y. */
function edit(v: number): void {
  mesh.rotation.y = v;
  requestFrame();
}
const slider = document.getElementById('s') as HTMLInputElement;
slider.addEventListener('input', () => edit(Number(slider.value) / 20));
let dragging = false;
canvas.addEventListener('pointerdown', (e) => {
  dragging = true;
  return canvas.setPointerCapture(e.pointerId);
});
canvas.addEventListener('pointermove', (e) => dragging && edit(e.clientX / 100));
canvas.addEventListener('pointerup', () => (dragging = false));
(window as unknown as { __bench: unknown }).__bench = {
  frame,
  edit,
  gl: renderer.getContext() as WebGL2RenderingContext,
};
