/**
 * The model's material: every space draws the same geometry, transformed on
 * the GPU by the matrices of the pipeline.
 *
 *   h = spaceFromObject · p          (the point in the view's space; for clip and NDC, h is clip x, y, z, w)
 *   shown at displayFromSpace · h.xyz             (object, world, view, clip: w is left out)
 *   or at    displayFromSpace · (h.xyz / h.w)     (NDC: the perspective division)
 *   or h is WebGL's own gl_Position               (the camera's image for the screen view)
 *
 * From clip space on, h may be what the student's vertex shader wrote to
 * gl_Position instead: h = spaceFromClip · clipPosition (clipGiven = 1; the
 * clip coordinates come per vertex, store.shaderClip).
 *
 * Back faces are drawn darker (a reflection turns front faces into back
 * faces). In the clip view the colour shows w; in the clip and NDC views the
 * parts outside the view volume are ghosted.
 *
 * The affine spaces, clip and NDC share one program, the space a uniform
 * (`spaceKind`): SwiftShader compiles a program's code for the GPU at its
 * first draw, and most of that cost is the same for any program, so three
 * programs brought the first frame's pixels about 125 ms later than one
 * (docs/performance.md, "The cold start"). The camera's image draws into a
 * render target of its own, which SwiftShader compiles apart in any case: it
 * keeps a program of its own (IMAGE).
 */
import { Color, DoubleSide, Matrix4, ShaderMaterial, Vector2, type Object3D } from 'three';

export type ModelMode = 'affine' | 'clip' | 'ndc' | 'image';
/** The space's kind in the shared program: what `spaceKind` holds. */
const SPACE_KIND: Record<Exclude<ModelMode, 'image'>, number> = { affine: 0, clip: 1, ndc: 2 };

const vertexShader = /* glsl */ `
uniform mat4 spaceFromObject;
/** The student's shader (clipGiven = 1): h = spaceFromClip · clipPosition, its gl_Position taken on (clip, NDC, the camera's image). */
uniform float clipGiven;
uniform mat4 spaceFromClip;
attribute vec4 clipPosition;
/**
 * projectionMatrix · viewMatrix · displayFromSpace, folded on the CPU before each draw (bindGlFromShown): two matrix
 * products per vertex, as a plain three.js material.
 */
uniform mat4 glFromShown;
uniform float morph;
uniform float pointSize;
/** The camera's image only: 1 interpolates the texture coordinates affinely (uv·w and w, see checkerFloor.ts). */
uniform float affine;
attribute vec3 faceColor;
varying vec3 vColor;
varying vec3 vUvw;
#ifndef IMAGE
/** 0: object, world or view space (affine); 1: clip space; 2: NDC. */
uniform int spaceKind;
// The clip and NDC views need the point's own coordinates in the fragments (for the colour of w, and the ghost).
varying float vMorphDen;
varying vec4 vSpace;
varying vec3 vShown;
#endif
void main() {
  vColor = faceColor;
  vUvw = vec3(uv, 1.0);
  // Only a point model (drawn as points) uses it.
  gl_PointSize = pointSize;
  vec4 h = clipGiven > 0.5 ? spaceFromClip * clipPosition : spaceFromObject * vec4(position, 1.0);
#ifdef IMAGE
  gl_Position = h;
  if (affine > 0.5) vUvw = vec3(uv * h.w, h.w);
#else
  vec3 p = h.xyz;
  vSpace = h;
  vMorphDen = 1.0;
  if (spaceKind == 1) {
    // The division morph: xyz / (1 − s + s·w), clip coordinates at s = 0, NDC at s = 1.
    vMorphDen = 1.0 - morph + morph * h.w;
    p = h.xyz / max(vMorphDen, 1e-6);
  } else if (spaceKind == 2) {
    p = h.xyz / h.w;
  }
  vShown = p;
  gl_Position = glFromShown * vec4(p, 1.0);
#endif
}
`;

const fragmentShader = /* glsl */ `
uniform vec2 wRange;
#ifndef IMAGE
uniform int spaceKind;
varying vec4 vSpace;
varying vec3 vShown;
varying float vMorphDen;
#endif
uniform float zMin;
/** NDC: 1 draws only what lies outside the volume (the ghost under the CPU-clipped mesh). */
uniform float onlyOutside;
/** NDC: 1 divides points with w ≤ 0 too, the wrong order that clip space exists to prevent. */
uniform float keepBehind;
uniform vec3 ghostColor;
/** 1: an 8 × 8 checker texture through the model's texture coordinates (the checkerboard plane). */
uniform float checker;
varying vec3 vUvw;
varying vec3 vColor;

// A perceptual ramp from near (warm) to far (cool), for w.
vec3 ramp(float t) {
  vec3 a = vec3(0.99, 0.76, 0.17);
  vec3 b = vec3(0.86, 0.25, 0.36);
  vec3 c = vec3(0.27, 0.12, 0.55);
  return t < 0.5 ? mix(a, b, t * 2.0) : mix(b, c, t * 2.0 - 1.0);
}

void main() {
  vec3 c = vColor;
  vec2 uv = vUvw.xy / vUvw.z;
  if (checker > 0.5) c *= mod(floor(uv.x * 8.0) + floor(uv.y * 8.0), 2.0) > 0.5 ? 0.92 : 0.3;
  bool inside = true;
#ifndef IMAGE
  if (spaceKind == 1) {
    if (vMorphDen <= 1e-6) discard;
    float t = clamp((vSpace.w - wRange.x) / max(wRange.y - wRange.x, 1e-6), 0.0, 1.0);
    float shade = 0.6 + 0.4 * dot(vColor, vec3(0.33));
    c = ramp(t) * shade;
    inside = abs(vSpace.x) <= vSpace.w && abs(vSpace.y) <= vSpace.w && vSpace.z >= zMin * vSpace.w && vSpace.z <= vSpace.w;
  } else if (spaceKind == 2) {
    if (vSpace.w <= 0.0 && keepBehind < 0.5) discard;
    inside = abs(vShown.x) <= 1.0 && abs(vShown.y) <= 1.0 && vShown.z >= zMin && vShown.z <= 1.0;
    if (inside && onlyOutside > 0.5) discard;
  }
#endif
  if (!gl_FrontFacing) c *= 0.55;
  if (!inside) c = mix(c, ghostColor, 0.7);
  gl_FragColor = vec4(c, 1.0);
}
`;

export interface ModelMaterial extends ShaderMaterial {
  uniforms: {
    spaceFromObject: { value: Matrix4 };
    clipGiven: { value: number };
    spaceFromClip: { value: Matrix4 };
    displayFromSpace: { value: Matrix4 };
    /** Derived at each draw (bindGlFromShown) from the camera and displayFromSpace: a view's signature leaves it out. */
    glFromShown: { value: Matrix4; derived: true };
    wRange: { value: Vector2 };
    zMin: { value: number };
    ghostColor: { value: Color };
    morph: { value: number };
    onlyOutside: { value: number };
    keepBehind: { value: number };
    pointSize: { value: number };
    checker: { value: number };
    affine: { value: number };
    spaceKind: { value: number };
  };
}

export function createModelMaterial(mode: ModelMode): ModelMaterial {
  const glFromShown = { value: new Matrix4(), derived: true as const };
  return new ShaderMaterial({
    vertexShader,
    fragmentShader,
    defines: mode === 'image' ? { IMAGE: 1 } : {},
    uniforms: {
      spaceFromObject: { value: new Matrix4() },
      clipGiven: { value: 0 },
      spaceFromClip: { value: new Matrix4() },
      displayFromSpace: { value: new Matrix4() },
      glFromShown,
      wRange: { value: new Vector2(0, 1) },
      zMin: { value: -1 },
      ghostColor: { value: new Color(1, 1, 1) },
      morph: { value: 0 },
      onlyOutside: { value: 0 },
      keepBehind: { value: 0 },
      pointSize: { value: 7 },
      checker: { value: 0 },
      affine: { value: 0 },
      spaceKind: { value: mode === 'image' ? 0 : SPACE_KIND[mode] },
    },
    side: DoubleSide,
    polygonOffset: true,
    polygonOffsetFactor: 1,
    polygonOffsetUnits: 1,
  }) as ModelMaterial;
}

/**
 * Before each draw of `object` with `material`: glFromShown = P_camera · V_camera · displayFromSpace
 * (the object itself sits at the scene's origin, untransformed).
 */
export function bindGlFromShown(object: Object3D, material: ModelMaterial): void {
  object.onBeforeRender = (_renderer, _scene, camera) => {
    material.uniforms.glFromShown.value
      .multiplyMatrices(camera.projectionMatrix, camera.matrixWorldInverse)
      .multiply(material.uniforms.displayFromSpace.value);
  };
}
