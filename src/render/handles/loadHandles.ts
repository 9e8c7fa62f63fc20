/** The handles' chunk (viewHandles.ts), loaded once, after the first frame. */
import { afterFirstFrameLoad } from '../firstFrame';

export const viewHandlesLoaded = afterFirstFrameLoad(() => import('./viewHandles'));
