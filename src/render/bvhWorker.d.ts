// The one worker class of three-mesh-bvh the page uses, imported by its own path so that the other (ParallelMeshBVHWorker) is not bundled.
declare module 'three-mesh-bvh/src/workers/GenerateMeshBVHWorker.js' {
  export { GenerateMeshBVHWorker } from 'three-mesh-bvh/worker';
}
