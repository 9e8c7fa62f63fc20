/**
 * What the page loads right after its first frame, in one chunk: the
 * teaching panels, the API and its bridge, the link's history, the picture's
 * export, the presenter keys, the scenes menu; the views' orbit controls,
 * handles, gizmo, picking, picture taker and image demos. One request, not
 * thirty: on a slow network each is a round trip, six at a time
 * (docs/performance.md). main.ts imports it, once, and gives the views their
 * part (src/render/firstFrame.ts). What a link may need before its first frame
 * (its reader, the schemas, the shader's engine, the parts' code) stays in
 * chunks of its own.
 */
export { createPipelineApi } from './api/pipelineApi';
export { startBridge } from './api/bridge';
export { linkUrl } from './ui/linkHistory';
export { createPngExport } from './ui/bar/exportPng';
export { addScenes } from './ui/bar/scenesMenu';
export { createPresenterKeys } from './ui/presenterKeys';
export { createPanels, fillCardsInSight, linkCardsToViews } from './ui/panel/panels';
export { OrbitControls } from 'three/addons/controls/OrbitControls.js';
export { TransformControls } from 'three/addons/controls/TransformControls.js';
export * as viewHandles from './render/handles/viewHandles';
export * as picking from './render/views/picking';
export * as pictureTaker from './render/snapshot';
export { ImageDemos } from './render/imageDemos';
