/** The handles' chunk (viewHandles.ts), loaded once, after the first frame. */
import { afterFirstFrame } from '../firstFrame';

let loading: Promise<typeof import('./viewHandles')> | null = null;
export function viewHandlesLoaded(): Promise<typeof import('./viewHandles')> {
  loading ??= afterFirstFrame().ready.then(() => import('./viewHandles'));
  return loading;
}
