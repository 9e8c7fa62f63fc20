/**
 * Graphics-API conventions: where they differ is where the real bugs come from.
 *
 *   API        NDC z     NDC y    window origin   M_projection          M_viewport y row
 *   OpenGL     [−1, 1]   up       lower left      perspectiveNO         y_w = s_y + h_s/2 + (h_s/2) y_ndc
 *   Direct3D   [0, 1]    up       upper left      perspectiveZO         y_w = s_y + h_s/2 − (h_s/2) y_ndc
 *   Vulkan     [0, 1]    down     upper left      diag(1,−1,1,1)·P_ZO   y_w = s_y + h_s/2 + (h_s/2) y_ndc
 *   Metal      [0, 1]    up       upper left      perspectiveZO         y_w = s_y + h_s/2 − (h_s/2) y_ndc
 *   WebGPU     [0, 1]    up       upper left      perspectiveZO         y_w = s_y + h_s/2 − (h_s/2) y_ndc
 *
 * In a window whose origin is at the upper left, y_w counts pixels down from
 * the top and s_y is the viewport's top edge. Vulkan's NDC y points down, so
 * its projection flips y (GLM with GLM_FORCE_DEPTH_ZERO_TO_ONE and
 * proj[1][1] *= −1) and its viewport maps y_ndc = −1 to the top.
 * Reversed Z and an infinite far plane combine with any of them.
 */
import type { DepthConvention, DepthRange } from './projection';

export const GRAPHICS_APIS = ['opengl', 'direct3d', 'vulkan', 'metal', 'webgpu'] as const;
export type GraphicsApi = (typeof GRAPHICS_APIS)[number];

/** A depth convention with the API's axes and the far plane: everything a stage matrix depends on beyond its parameters. */
export interface Convention extends DepthConvention {
  /** NDC (and clip) y points down the image (Vulkan). */
  ndcYDown: boolean;
  /** The window's origin is its upper-left corner, y counting down (Direct3D, Vulkan, Metal, WebGPU). */
  windowYDown: boolean;
  /** The far plane at infinity: z_ndc tends to its far value as the distance grows (perspective only). */
  infiniteFar: boolean;
}

export interface ApiInfo {
  readonly id: GraphicsApi;
  readonly title: string;
  /** Its native NDC depth range. */
  readonly range: DepthRange;
  readonly ndcYDown: boolean;
  readonly windowYDown: boolean;
  /** What is different about it, for the student. */
  readonly explain: string;
}

export const API_INFO: Readonly<Record<GraphicsApi, ApiInfo>> = {
  opengl: {
    id: 'opengl',
    title: 'OpenGL / WebGL',
    range: 'NO',
    ndcYDown: false,
    windowYDown: false,
    explain:
      'NDC z ∈ [−1, 1] (gl-matrix perspectiveNO, three.js WebGL); NDC y up; the window origin is at the lower left, y up.',
  },
  direct3d: {
    id: 'direct3d',
    title: 'Direct3D',
    range: 'ZO',
    ndcYDown: false,
    windowYDown: true,
    explain:
      'NDC z ∈ [0, 1] (perspectiveZO); NDC y up, but the window origin is at the upper left with y down, so M_viewport negates y.',
  },
  vulkan: {
    id: 'vulkan',
    title: 'Vulkan',
    range: 'ZO',
    ndcYDown: true,
    windowYDown: true,
    explain:
      'NDC z ∈ [0, 1]; NDC y points down, so M_projection negates y (proj[1][1] = −d); the window origin is at the ' +
      'upper left with y down, and the viewport maps y_ndc = −1 to the window’s top edge.',
  },
  metal: {
    id: 'metal',
    title: 'Metal',
    range: 'ZO',
    ndcYDown: false,
    windowYDown: true,
    explain: 'NDC z ∈ [0, 1]; NDC y up; the window origin is at the upper left with y down, as Direct3D.',
  },
  webgpu: {
    id: 'webgpu',
    title: 'WebGPU',
    range: 'ZO',
    ndcYDown: false,
    windowYDown: true,
    explain:
      'NDC z ∈ [0, 1] (three.js WebGPU coordinate system); NDC y up; the framebuffer origin is at the upper left with y down.',
  },
};

/** The convention of an API with a depth setting (its range may be the API's own or changed, as glClipControl does) and the far plane. */
export function conventionOf(api: GraphicsApi, depth: DepthConvention, infiniteFar: boolean): Convention {
  const a = API_INFO[api];
  return {
    range: depth.range,
    reversed: depth.reversed,
    ndcYDown: a.ndcYDown,
    windowYDown: a.windowYDown,
    infiniteFar,
  };
}
