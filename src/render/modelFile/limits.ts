/**
 * What a model file may be, stated up front next to the file picker: its
 * types and its limits. Apart from the reader (read.ts), which the
 * first frame does not need: the bar shows these from the start.
 */
export const FILE_LIMITS = { bytes: 100 * 1024 * 1024, triangles: 2_000_000 } as const;
export const FILE_TYPES = ['.obj', '.gltf', '.glb', '.stl'] as const;
