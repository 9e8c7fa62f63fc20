/**
 * The camera image's two demonstrations, both off until asked for, in a
 * chunk loaded after the first frame: the checkerboard floor (perspective-
 * correct or affine interpolation) and the z-fighting surfaces.
 */
import { Group } from 'three';
import type { Pipeline } from '../core/pipeline/pipeline';
import { multiply } from '../core/math/mat4';
import { glClipFromClip } from '../core/pipeline/projection';
import { unprojectedCorners } from '../core/volume/volume';
import { createCheckerFloor, type CheckerMode } from './checkerFloor';
import { ZFightDemo } from './zFight';
import { toThree } from './views/spaceView';

export class ImageDemos extends Group {
  private readonly floor = createCheckerFloor();
  private readonly zFight = new ZFightDemo();
  constructor() {
    super();
    this.add(this.floor, this.zFight);
  }
  /** Both follow the camera's chain as WebGL clips it: glClipFromClip · P · V (from world for the floor, from view for the surfaces). */
  update(p: Pipeline, checker: CheckerMode, zFight: boolean): void {
    this.floor.visible = checker !== 'off';
    this.floor.material.uniforms.affine!.value = checker === 'affine' ? 1 : 0;
    toThree(multiply(glClipFromClip(p.depth), p.clipFromWorld), this.floor.material.uniforms.glClipFromWorld!.value);
    this.zFight.visible = zFight;
    if (zFight)
      this.zFight.update(
        unprojectedCorners(p.viewFromClip, p.depth.range),
        toThree(multiply(glClipFromClip(p.depth), p.clipFromView)),
      );
  }
  override dispose(): void {
    this.zFight.dispose();
    this.floor.geometry.dispose();
    this.floor.material.dispose();
  }
}
