/**
 * Your own model from a file: OBJ, glTF / GLB or STL. An OBJ is read with
 * its own vertex numbers (core/models/objMesh.ts); glTF and STL by three.js's
 * loaders (GLTFLoader, STLLoader, each loaded on first use), their triangles
 * gathered in world coordinates, an indexed glTF keeping its vertex list and
 * the rest merged to one vertex per distinct position; then centred and
 * scaled into the object view (core/models/modelFromMesh.ts).
 * Every way a file can be wrong gets a message that names the file and what
 * is wrong; nothing here throws.
 */
import { Mesh, Vector3, type BufferGeometry, type Matrix4, type Object3D } from 'three';
import { mergeEqualPositions, modelFromTriangles, type FittedModel } from '../../core/models/modelFromMesh';
import { parseObjIndexed } from '../../core/models/objMesh';
import { FILE_LIMITS } from './limits';

/** `numbering`: the vertices as the file numbers them, or merged by position (of the `listed` corners). */
export type ReadResult =
  | { ok: true; fitted: FittedModel; vertices: number; triangles: number; numbering: 'file' | 'merged'; listed: number }
  | { ok: false; message: string };

const MB = (bytes: number) => `${(bytes / (1024 * 1024)).toFixed(bytes < 10 * 1024 * 1024 ? 1 : 0)} MB`;

/** The file's kind by its name, or null for a kind the visualizer does not read. */
export function kindOf(name: string): 'obj' | 'gltf' | 'glb' | 'stl' | null {
  const m = /\.([a-z0-9]+)$/i.exec(name);
  const ext = m ? m[1]!.toLowerCase() : '';
  return ext === 'obj' || ext === 'gltf' || ext === 'glb' || ext === 'stl' ? ext : null;
}

/** Checks that need no reading: the kind, emptiness, the size limit. */
export function checkFile(name: string, size: number): string | null {
  const kind = kindOf(name);
  if (!kind) {
    const ext = /\.([^.]+)$/.exec(name)?.[1];
    return `“${name}” is ${ext ? `a .${ext} file` : 'not a model file'}: the visualizer reads OBJ (.obj), glTF (.gltf, .glb) and STL (.stl).`;
  }
  if (size === 0) return `“${name}” is empty (0 bytes).`;
  if (size > FILE_LIMITS.bytes)
    return (
      `“${name}” is ${size.toLocaleString('en-US')} bytes (${MB(size)}): files up to ${MB(FILE_LIMITS.bytes)} ` +
      `(${FILE_LIMITS.bytes.toLocaleString('en-US')} bytes) can be read.`
    );
  return null;
}

/** A binary STL's size must match its header's triangle count: a truncated file is named as such. */
function stlProblem(name: string, data: ArrayBuffer): string | null {
  const bytes = new Uint8Array(data);
  const head = new TextDecoder().decode(bytes.subarray(0, Math.min(bytes.length, 512)));
  const ascii =
    /^\s*solid/.test(head.replace(/^\uFEFF/, '')) &&
    /facet|endsolid/.test(new TextDecoder().decode(bytes.subarray(0, Math.min(bytes.length, 4096))));
  if (ascii) return null;
  if (data.byteLength < 84)
    return `“${name}” is too short to be an STL file (${data.byteLength} bytes; a binary STL has an 84-byte header).`;
  const n = new DataView(data).getUint32(80, true);
  const want = 84 + 50 * n;
  if (data.byteLength !== want)
    return (
      `“${name}” is truncated or damaged: its header promises ${n.toLocaleString('en-US')} triangles ` +
      `(${want.toLocaleString('en-US')} bytes), but the file has ${data.byteLength.toLocaleString('en-US')} bytes.`
    );
  return null;
}

/**
 * The triangles of every mesh under a loaded object, in its world coordinates; `indexed` when every mesh had an index
 * (a glTF's own vertex list).
 */
function trianglesOf(root: Object3D): { positions: Float64Array; triangles: Uint32Array; indexed: boolean } {
  root.updateMatrixWorld(true);
  const parts: { g: BufferGeometry; matrix: Matrix4 }[] = [];
  root.traverse((o) => {
    const mesh = o as Mesh;
    if (mesh.isMesh && mesh.geometry?.getAttribute('position'))
      parts.push({ g: mesh.geometry, matrix: mesh.matrixWorld });
  });
  let nv = 0,
    nt = 0;
  for (const { g } of parts) {
    const count = g.getAttribute('position').count;
    nv += count;
    nt += g.getIndex() ? g.getIndex()!.count / 3 : count / 3;
  }
  const positions = new Float64Array(3 * nv);
  const triangles = new Uint32Array(3 * Math.floor(nt));
  const v = new Vector3();
  let vo = 0,
    to = 0;
  for (const { g, matrix } of parts) {
    const pos = g.getAttribute('position');
    for (let i = 0; i < pos.count; i++) {
      v.fromBufferAttribute(pos, i).applyMatrix4(matrix);
      positions.set([v.x, v.y, v.z], 3 * (vo + i));
    }
    const index = g.getIndex();
    const n = index ? index.count : pos.count - (pos.count % 3);
    for (let k = 0; k < n; k++) triangles[to + k] = vo + (index ? index.getX(k) : k);
    vo += pos.count;
    to += n;
  }
  return {
    positions,
    triangles: triangles.subarray(0, to),
    indexed: parts.length > 0 && parts.every(({ g }) => g.getIndex() !== null),
  };
}

async function parse(kind: 'gltf' | 'glb' | 'stl', data: ArrayBuffer): Promise<Object3D> {
  if (kind === 'stl') {
    const { STLLoader } = await import('three/addons/loaders/STLLoader.js');
    return new Mesh(new STLLoader().parse(data));
  }
  const { GLTFLoader } = await import('three/addons/loaders/GLTFLoader.js');
  return new Promise((resolve, reject) =>
    new GLTFLoader().parse(
      data,
      '',
      (gltf) => resolve(gltf.scene),
      (e) => reject(e instanceof Error ? e : new Error(String(e))),
    ),
  );
}

/** Read a model file into a fitted model, or say what is wrong with it. */
export async function readModelFile(file: {
  name: string;
  size: number;
  arrayBuffer(): Promise<ArrayBuffer>;
}): Promise<ReadResult> {
  const name = file.name;
  const early = checkFile(name, file.size);
  if (early) return { ok: false, message: early };
  const kind = kindOf(name)!;
  let data: ArrayBuffer;
  try {
    data = await file.arrayBuffer();
  } catch (e) {
    return { ok: false, message: `“${name}” could not be read (${e instanceof Error ? e.message : String(e)}).` };
  }
  if (kind === 'stl') {
    const p = stlProblem(name, data);
    if (p) return { ok: false, message: p };
  }
  // An OBJ keeps its vertices as the file numbers them (src/core/models/objMesh.ts), an indexed glTF its index;
  // STL and non-indexed data list every corner apart, and are merged by position.
  let mesh: { positions: Float64Array; triangles: Uint32Array; indexed: boolean };
  if (kind === 'obj') {
    const obj = parseObjIndexed(new TextDecoder().decode(data));
    if ('problem' in obj) return { ok: false, message: `“${name}” is not a readable OBJ file: ${obj.problem}.` };
    mesh = { ...obj, indexed: true };
  } else {
    let root: Object3D;
    try {
      root = await parse(kind, data);
    } catch (e) {
      const why = e instanceof Error ? e.message : String(e);
      return {
        ok: false,
        message: `“${name}” is not a readable ${kind === 'stl' ? 'STL' : 'glTF'} file: ${why.length > 160 ? `${why.slice(0, 160)}…` : why}`,
      };
    }
    mesh = trianglesOf(root);
  }
  const { positions, triangles } = mesh;
  const nt = triangles.length / 3;
  if (nt === 0)
    return {
      ok: false,
      message: `“${name}” has no triangles (a model needs faces; lines and points alone are not read).`,
    };
  if (nt > FILE_LIMITS.triangles)
    return {
      ok: false,
      message: `“${name}” has ${nt.toLocaleString('en-US')} triangles: up to ${FILE_LIMITS.triangles.toLocaleString('en-US')} can be shown.`,
    };
  if (!positions.every(Number.isFinite))
    return { ok: false, message: `“${name}” has vertex coordinates that are not finite numbers.` };
  // One vertex per distinct position where the file gave every corner apart.
  const merged = mesh.indexed ? { positions, triangles } : mergeEqualPositions(positions, triangles);
  const fitted = modelFromTriangles('file', name, merged.positions, merged.triangles);
  if (kind === 'obj') fitted.model = { ...fitted.model, objNumbering: true };
  return {
    ok: true,
    fitted,
    vertices: merged.positions.length / 3,
    triangles: nt,
    numbering: mesh.indexed ? 'file' : 'merged',
    listed: positions.length / 3,
  };
}
