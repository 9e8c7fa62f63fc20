/**
 * The model files of tests/fixtures, made with three.js's own exporters
 * (OBJExporter, STLExporter, GLTFExporter): a small asymmetric shape, a
 * tetrahedron with one long edge, so that its orientation shows.
 * Usage: node scripts/make-fixtures.mjs
 */
import { writeFileSync } from 'node:fs';
import { BufferGeometry, Float32BufferAttribute, Group, Mesh, MeshBasicMaterial } from 'three';
import { OBJExporter } from 'three/addons/exporters/OBJExporter.js';
import { STLExporter } from 'three/addons/exporters/STLExporter.js';
import { GLTFExporter } from 'three/addons/exporters/GLTFExporter.js';

// GLTFExporter reads its blobs with FileReader, which Node lacks: the two calls it makes, on Blob's own methods.
globalThis.FileReader ??= class {
  readAsArrayBuffer(blob) {
    blob.arrayBuffer().then((b) => {
      this.result = b;
      return this.onloadend?.();
    });
  }
  readAsDataURL(blob) {
    blob.arrayBuffer().then((b) => {
      this.result = `data:${blob.type || 'application/octet-stream'};base64,${Buffer.from(b).toString('base64')}`;
      return this.onloadend?.();
    });
  }
};

// Four vertices, four faces wound counter-clockwise seen from outside; bounds x 0…4, y 0…2, z 0…1.
const g = new BufferGeometry();
g.setAttribute('position', new Float32BufferAttribute([0, 0, 0, 4, 0, 0, 0, 2, 0, 0, 0, 1], 3));
g.setIndex([0, 2, 1, 0, 1, 3, 0, 3, 2, 1, 2, 3]);
g.computeVertexNormals();
const mesh = new Mesh(g, new MeshBasicMaterial());
mesh.name = 'tetrahedron';
const scene = new Group();
scene.add(mesh);
scene.updateMatrixWorld(true);

const out = (name, data) => {
  writeFileSync(`tests/fixtures/${name}`, data);
  console.log(`tests/fixtures/${name}`, typeof data === 'string' ? data.length : data.byteLength, 'bytes');
};
out('tetrahedron.obj', new OBJExporter().parse(scene));
out('tetrahedron-ascii.stl', new STLExporter().parse(scene));
const binary = new STLExporter().parse(scene, { binary: true });
out('tetrahedron.stl', new Uint8Array(binary.buffer, binary.byteOffset, binary.byteLength));
const exporter = new GLTFExporter();
const json = await exporter.parseAsync(scene, { binary: false });
out('tetrahedron.gltf', JSON.stringify(json));
const glb = await exporter.parseAsync(scene, { binary: true });
out('tetrahedron.glb', new Uint8Array(glb));
