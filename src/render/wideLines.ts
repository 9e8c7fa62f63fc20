/**
 * Lines wider than 1 px (the projector theme): three.js's LineSegments2,
 * drawn as screen-space quads, since WebGL lines are 1 px. A chunk of its
 * own, loaded when a theme first asks for wide lines (primitives.ts): the
 * other themes' first frame does not wait for it.
 */
import { DoubleSide, type InterleavedBufferAttribute } from 'three';
import { LineMaterial } from 'three/addons/lines/LineMaterial.js';
import { LineSegments2 } from 'three/addons/lines/LineSegments2.js';
import { LineSegmentsGeometry } from 'three/addons/lines/LineSegmentsGeometry.js';
import { refill } from './buffers';

export type WideLines = LineSegments2;

/** Segments (pairs of points, flat x, y, z) with a colour per point, `width` px wide. */
export function wideLines(width: number): WideLines {
  // Both sides: LineSegments2 is a Mesh, so three.js turns its quads' front face over under a mirror
  // (det < 0: the clip and NDC views' diag(1, 1, −1)), and one-sided quads would all be culled there.
  const lines = new LineSegments2(
    new LineSegmentsGeometry(),
    new LineMaterial({ vertexColors: true, linewidth: width, side: DoubleSide }),
  );
  lines.frustumCulled = false;
  return lines;
}

/**
 * Put segments in: into the buffers the geometry has when they fit (refill: those that changed, as far as they
 * reach), drawing that many; else a new geometry, the old one's GPU buffers freed.
 */
export function setWideSegments(
  lines: WideLines,
  width: number,
  points: readonly number[],
  colors: readonly number[],
): void {
  lines.material.linewidth = width;
  const g = lines.geometry;
  const start = g.getAttribute('instanceStart') as InterleavedBufferAttribute | undefined;
  const color = g.getAttribute('instanceColorStart') as InterleavedBufferAttribute | undefined;
  if (start && color && start.data.array.length >= points.length) {
    refill(start.data, points);
    refill(color.data, colors);
    g.instanceCount = points.length / 6;
    return;
  }
  g.dispose();
  const next = new LineSegmentsGeometry();
  if (points.length) next.setPositions(points as number[]).setColors(colors as number[]);
  lines.geometry = next;
}
