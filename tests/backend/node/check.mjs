// check.mjs — independent checks of bspcsg outputs, run by CTest from the folder setup_node.sh
// filled. Every mode prints what it found and exits non-zero on any mismatch.
//   node check.mjs validate FILE            Khronos glTF Validator: 0 errors and 0 warnings
//   node check.mjs drc FILE POINTS FACES    draco3d decodes FILE to exactly POINTS and FACES
//   node check.mjs gltf-draco FILE FACES    every KHR_draco_mesh_compression primitive decodes
//                                           to its accessors' counts; FACES triangles in all
import { createRequire } from 'node:module';
import fs from 'node:fs';
import path from 'node:path';

const require = createRequire(import.meta.url);

function fail(message) {
  console.error('FAIL: ' + message);
  process.exit(1);
}

async function validate(file) {
  const validator = require('gltf-validator');
  const dir = path.dirname(file);
  const report = await validator.validateBytes(new Uint8Array(fs.readFileSync(file)), {
    uri: path.basename(file),
    maxIssues: 0,
    externalResourceFunction: (uri) =>
      new Promise((resolve, reject) => {
        try {
          resolve(new Uint8Array(fs.readFileSync(path.resolve(dir, decodeURIComponent(uri)))));
        } catch (e) {
          reject(e.toString());
        }
      }),
  });
  const issues = report.issues;
  const severity = ['error', 'warning', 'info', 'hint'];
  for (const m of issues.messages) {
    console.log(`${severity[m.severity]}: ${m.code} ${m.message} (${m.pointer || ''})`);
  }
  console.log(`errors=${issues.numErrors} warnings=${issues.numWarnings} ` +
              `infos=${issues.numInfos} hints=${issues.numHints}`);
  if (issues.numErrors !== 0 || issues.numWarnings !== 0) fail(`${file} has errors or warnings`);
}

let decoderModule = null;
async function decodeDraco(bytes) {
  if (!decoderModule) decoderModule = await require('draco3d').createDecoderModule({});
  const m = decoderModule;
  const decoder = new m.Decoder();
  const mesh = new m.Mesh();
  const status = decoder.DecodeArrayToMesh(new Int8Array(bytes), bytes.length, mesh);
  if (!status.ok() || mesh.ptr === 0) fail('draco3d: ' + status.error_msg());
  const result = { points: mesh.num_points(), faces: mesh.num_faces(), decoder, mesh, m };
  return result;
}

function destroy(d) {
  d.m.destroy(d.mesh);
  d.m.destroy(d.decoder);
}

async function drc(file, points, faces) {
  const d = await decodeDraco(fs.readFileSync(file));
  console.log(`points=${d.points} faces=${d.faces}`);
  const position = d.decoder.GetAttributeId(d.mesh, d.m.POSITION);
  if (position < 0) fail('no POSITION attribute');
  if (d.points !== points || d.faces !== faces) fail(`expected points=${points} faces=${faces}`);
  destroy(d);
}

function readGltf(file) {
  const data = fs.readFileSync(file);
  if (data.toString('latin1', 0, 4) !== 'glTF') {
    const json = JSON.parse(data.toString('utf8'));
    const bin = json.buffers && json.buffers.length
      ? fs.readFileSync(path.resolve(path.dirname(file), decodeURIComponent(json.buffers[0].uri)))
      : Buffer.alloc(0);
    return { json, bin };
  }
  const jsonLength = data.readUInt32LE(12);
  const json = JSON.parse(data.toString('utf8', 20, 20 + jsonLength));
  let bin = Buffer.alloc(0);
  const binStart = 20 + jsonLength;
  if (binStart + 8 <= data.length) {
    const binLength = data.readUInt32LE(binStart);
    bin = data.subarray(binStart + 8, binStart + 8 + binLength);
  }
  return { json, bin };
}

async function gltfDraco(file, faces) {
  const { json, bin } = readGltf(file);
  const ext = 'KHR_draco_mesh_compression';
  const hasPrimitives = (json.meshes || []).some((m) => m.primitives.length > 0);
  if (hasPrimitives && !(json.extensionsRequired || []).includes(ext)) {
    fail(`${ext} not in extensionsRequired`);
  }
  let total = 0;
  let primitives = 0;
  for (const mesh of json.meshes || []) {
    for (const prim of mesh.primitives) {
      const e = prim.extensions && prim.extensions[ext];
      if (!e) fail('a primitive without ' + ext);
      const view = json.bufferViews[e.bufferView];
      const bytes = bin.subarray(view.byteOffset || 0, (view.byteOffset || 0) + view.byteLength);
      const d = await decodeDraco(bytes);
      for (const [name, id] of Object.entries(e.attributes)) {
        const accessor = json.accessors[prim.attributes[name]];
        if (accessor.bufferView !== undefined) fail(`${name} accessor has a bufferView`);
        if (accessor.count !== d.points) fail(`${name} count ${accessor.count} != ${d.points}`);
        const attribute = d.decoder.GetAttributeByUniqueId(d.mesh, id);
        if (!attribute || attribute.ptr === 0 || attribute.num_components() !== 3) {
          fail(`${name}: no 3-component attribute with unique id ${id}`);
        }
      }
      const indices = json.accessors[prim.indices];
      if (indices.count !== 3 * d.faces) fail(`indices count ${indices.count} != 3 * ${d.faces}`);
      total += d.faces;
      primitives += 1;
      destroy(d);
    }
  }
  console.log(`primitives=${primitives} faces=${total}`);
  if (total !== faces) fail(`expected faces=${faces}`);
}

const [mode, file, ...rest] = process.argv.slice(2);
if (!file || !fs.existsSync(file)) fail(`missing input file '${file}'`);
if (mode === 'validate') await validate(file);
else if (mode === 'drc') await drc(file, Number(rest[0]), Number(rest[1]));
else if (mode === 'gltf-draco') await gltfDraco(file, Number(rest[0]));
else fail('unknown mode ' + mode);
