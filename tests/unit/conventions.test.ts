/**
 * The graphics-API conventions against gl-matrix (perspectiveNO / ZO, frustum,
 * orthoNO / ZO, far = Infinity), three.js (makePerspective / makeOrthographic
 * in the WebGL and WebGPU coordinate systems, reversedDepth) and hand values.
 */
import { describe, expect, it } from 'vitest';
import fc from 'fast-check';
import { real } from './arbitraries';
import { mat4, vec4 } from 'gl-matrix';
import { Matrix4, WebGLCoordinateSystem, WebGPUCoordinateSystem } from 'three';
import { computePipeline, trace, type PipelineParams } from '../../src/core/pipeline/pipeline';
import { API_INFO, GRAPHICS_APIS, type GraphicsApi } from '../../src/core/pipeline/conventions';
import { glClipFromClip } from '../../src/core/pipeline/projection';
import { decomposeProjection, decomposeViewport } from '../../src/core/math/decompose';
import { multiply } from '../../src/core/math/mat4';
import { defaultDocument } from '../../src/state/document';
import { expectClose, out16 } from './helpers';

const DEG = Math.PI / 180;
const persp = { fovyDeg: 50, aspect: 1.5, near: 0.5, far: 20 };
const box = { left: -2, right: 3, bottom: -1, top: 2, near: 0.5, far: 20 };

function params(
  api: GraphicsApi,
  kind: 'perspective' | 'frustum' | 'orthographic',
  reversed = false,
  infiniteFar = false,
): PipelineParams {
  const d = defaultDocument();
  return {
    ...d,
    api,
    depth: { range: API_INFO[api].range, reversed },
    projection: { ...d.projection, kind, perspective: persp, frustum: box, orthographic: box, infiniteFar },
  };
}
const P = (p: PipelineParams) => {
  const r = computePipeline(p);
  if (!r.ok) throw new Error(r.problems.map((x) => x.message).join(' '));
  return r.pipeline;
};

/** Row i of a column-major matrix negated: how y (row 1) flips and NO reversed Z (row 2) acts. */
const negateRow = (m: ArrayLike<number>, i: number) => Array.from(m, (v, k) => (k % 4 === i ? -v : v));

/** The reference M_projection of an API, from gl-matrix and three.js only. */
function reference(
  api: GraphicsApi,
  kind: 'perspective' | 'frustum' | 'orthographic',
  reversed: boolean,
  infiniteFar: boolean,
): number[] {
  const zo = API_INFO[api].range === 'ZO';
  const sys = zo ? WebGPUCoordinateSystem : WebGLCoordinateSystem;
  let m: number[];
  if (kind === 'perspective') {
    const far = infiniteFar ? Infinity : persp.far;
    if (reversed && zo && !infiniteFar) {
      const top = persp.near * Math.tan((persp.fovyDeg * DEG) / 2),
        right = top * persp.aspect;
      m = new Matrix4().makePerspective(
        -right,
        right,
        top,
        -top,
        persp.near,
        persp.far,
        WebGPUCoordinateSystem,
        true,
      ).elements;
    } else {
      m = Array.from(
        (zo ? mat4.perspectiveZO : mat4.perspectiveNO)(
          out16(),
          persp.fovyDeg * DEG,
          persp.aspect,
          persp.near,
          far,
        ) as Float64Array,
      );
      if (reversed && !zo) m = negateRow(m, 2);
      // Reversed ZO with f = ∞, by hand: z' = w − z = n, so z_ndc = n / w = n / −z_view.
      if (reversed && zo && infiniteFar) m = [m[0]!, 0, 0, 0, 0, m[5]!, 0, 0, 0, 0, 0, -1, 0, 0, persp.near, 0];
    }
  } else if (kind === 'frustum') {
    m = zo
      ? new Matrix4().makePerspective(box.left, box.right, box.top, box.bottom, box.near, box.far, sys, reversed)
          .elements
      : Array.from(mat4.frustum(out16(), box.left, box.right, box.bottom, box.top, box.near, box.far) as Float64Array);
    if (reversed && !zo) m = negateRow(m, 2);
  } else {
    m = zo
      ? new Matrix4().makeOrthographic(box.left, box.right, box.top, box.bottom, box.near, box.far, sys, reversed)
          .elements
      : Array.from(mat4.orthoNO(out16(), box.left, box.right, box.bottom, box.top, box.near, box.far) as Float64Array);
    if (reversed && !zo) m = negateRow(m, 2);
  }
  return API_INFO[api].ndcYDown ? negateRow(m, 1) : m;
}

describe('graphics-API conventions', () => {
  for (const api of GRAPHICS_APIS) {
    for (const kind of ['perspective', 'frustum', 'orthographic'] as const) {
      for (const reversed of [false, true]) {
        it(`${api}: M_projection of a ${kind}${reversed ? ', reversed Z' : ''} agrees with gl-matrix / three.js`, () => {
          expectClose(P(params(api, kind, reversed)).clipFromView, reference(api, kind, reversed, false), 1e-12);
        });
      }
    }
    for (const reversed of [false, true]) {
      it(`${api}: an infinite far plane${reversed ? ' with reversed Z' : ''} agrees with gl-matrix (far = Infinity)`, () => {
        expectClose(
          P(params(api, 'perspective', reversed, true)).clipFromView,
          reference(api, 'perspective', reversed, true),
          1e-12,
        );
      });
    }
  }

  it('a three.js WebGPU camera and our WebGPU pipeline give the same M_projection', () => {
    const top = persp.near * Math.tan((persp.fovyDeg * DEG) / 2);
    const cam = new Matrix4().makePerspective(
      -top * persp.aspect,
      top * persp.aspect,
      top,
      -top,
      persp.near,
      persp.far,
      WebGPUCoordinateSystem,
    );
    expectClose(P(params('webgpu', 'perspective')).clipFromView, cam.elements, 1e-12);
    expectClose(
      P(params('opengl', 'perspective')).clipFromView,
      new Matrix4().makePerspective(
        -top * persp.aspect,
        top * persp.aspect,
        top,
        -top,
        persp.near,
        persp.far,
        WebGLCoordinateSystem,
      ).elements,
      1e-12,
    );
  });

  it('an infinite far plane maps ever farther points towards the far depth, never past it', () => {
    const pl = P(params('opengl', 'perspective', false, true));
    const zNdc = (d: number) => {
      const c = vec4.transformMat4(vec4.create(), [0, 0, -d, 1], pl.clipFromView as unknown as mat4);
      return c[2]! / c[3]!;
    };
    expect(zNdc(persp.near)).toBeCloseTo(-1, 12);
    expect(zNdc(1e3)).toBeLessThan(1);
    expect(zNdc(1e9)).toBeCloseTo(1, 8);
    // Orthographic boxes have no infinite form: the flag is ignored.
    expectClose(
      P(params('opengl', 'orthographic', false, true)).clipFromView,
      reference('opengl', 'orthographic', false, false),
      1e-12,
    );
  });

  it('M_viewport by hand: NDC (0.5, 0.5) in a 600 × 400 window at (0, 0)', () => {
    const at = (api: GraphicsApi) => {
      const S = P(params(api, 'perspective')).screenFromNdc;
      return [S[0]! * 0.5 + S[12]!, S[5]! * 0.5 + S[13]!];
    };
    expect(at('opengl')).toEqual([450, 300]); // y from the bottom
    expect(at('direct3d')).toEqual([450, 100]); // y from the top: NDC y up lands above the middle
    expect(at('metal')).toEqual([450, 100]);
    expect(at('webgpu')).toEqual([450, 100]);
    expect(at('vulkan')).toEqual([450, 300]); // Vulkan's NDC y = 0.5 is below the middle, and y counts down
  });

  it('every API puts a point on the same pixel of the same picture (origin lower left in OpenGL, upper left elsewhere)', () => {
    const point = fc.tuple(real(-0.5, 0.5), real(-0.3, 1), real(-0.5, 0.5));
    fc.assert(
      fc.property(
        point,
        fc.constantFrom(...GRAPHICS_APIS),
        fc.constantFrom('perspective', 'frustum', 'orthographic'),
        (p, api, kind) => {
          const gl = trace(P(params('opengl', kind as 'perspective')), p).screen!;
          const other = trace(P(params(api, kind as 'perspective')), p).screen!;
          const h = 400;
          expect(other[0]).toBeCloseTo(gl[0], 8);
          expect(other[1]).toBeCloseTo(API_INFO[api].windowYDown ? h - gl[1] : gl[1], 8);
        },
      ),
    );
  });

  it('handedness follows: NDC is left-handed in OpenGL, Direct3D, Metal and WebGPU, right-handed in Vulkan (y down); window space of an upper-left origin is right-handed', () => {
    const hand = (api: GraphicsApi) => P(params(api, 'perspective')).handedness;
    expect([hand('opengl').ndc, hand('opengl').screen]).toEqual(['left', 'left']);
    for (const api of ['direct3d', 'metal', 'webgpu'] as const)
      expect([hand(api).ndc, hand(api).screen]).toEqual(['left', 'right']);
    expect([hand('vulkan').ndc, hand('vulkan').screen]).toEqual(['right', 'right']);
  });

  it('the GPU (WebGL) sees each convention as the OpenGL matrix it means', () => {
    for (const api of GRAPHICS_APIS) {
      const pl = P(params(api, 'perspective'));
      expectClose(
        multiply(glClipFromClip(pl.depth), pl.clipFromView),
        mat4.perspectiveNO(out16(), persp.fovyDeg * DEG, persp.aspect, persp.near, persp.far) as Float64Array,
        1e-12,
      );
    }
  });

  it('a matrix of each convention decomposes back into its parameters', () => {
    for (const api of GRAPHICS_APIS) {
      for (const infiniteFar of [false, true]) {
        const pl = P(params(api, 'perspective', false, infiniteFar));
        const q = decomposeProjection(pl.clipFromView, pl.depth, persp.far);
        expect(q, `${api}${infiniteFar ? ' ∞' : ''}`).not.toBeNull();
        if (q?.kind === 'perspective') {
          expect(q.perspective.fovyDeg).toBeCloseTo(persp.fovyDeg, 9);
          expect(q.perspective.near).toBeCloseTo(persp.near, 9);
          expect(q.perspective.far).toBeCloseTo(persp.far, 9);
        } else throw new Error(`${api}: not a perspective`);
      }
      const pl = P(params(api, 'perspective'));
      expect(decomposeViewport(pl.screenFromNdc, pl.depth.range, pl.depth.windowYDown !== pl.depth.ndcYDown)).toEqual(
        defaultDocument().viewport,
      );
    }
  });
});

describe('what the page says of each API', () => {
  it('its name, and an explanation that says its depth range and which way its NDC y and window y point', () => {
    const titles = Object.fromEntries(GRAPHICS_APIS.map((api) => [api, API_INFO[api].title]));
    expect(titles).toEqual({
      opengl: 'OpenGL / WebGL',
      direct3d: 'Direct3D',
      vulkan: 'Vulkan',
      metal: 'Metal',
      webgpu: 'WebGPU',
    });
    for (const api of GRAPHICS_APIS) {
      const { id, range, ndcYDown, windowYDown, explain } = API_INFO[api];
      expect(id).toBe(api);
      expect(explain).toContain(range === 'NO' ? 'NDC z ∈ [−1, 1]' : 'NDC z ∈ [0, 1]');
      expect(explain).toContain(ndcYDown ? 'NDC y points down' : 'NDC y up');
      expect(explain).toMatch(windowYDown ? /origin is at the upper left/ : /origin is at the lower left/);
    }
  });
});
