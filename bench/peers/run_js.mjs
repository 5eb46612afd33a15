// bench/peers/run_js.mjs — one boolean with csg.js (npm csg) or JSCAD (npm @jscad/modeling).
// Usage: node run_js.mjs csgjs|jscad union|intersection|difference OUT.off IN.off...
// Operands are folded left to right; the output polygons are written as an OFF polygon soup
// (csg.js and JSCAD keep no shared vertices: the checker welds equal coordinates).
import { createRequire } from 'module';
import fs from 'fs';
import path from 'path';

const require = createRequire(path.join(process.env.NODE_PATH || '.', 'x.js'));

function readOff(file) {
  const text = fs.readFileSync(file, 'utf8').replace(/#.*$/gm, '');
  const t = text.split(/\s+/).filter((s) => s.length);
  let p = 1;
  const nv = +t[p++], nf = +t[p++];
  p++;  // edge count (our generator always writes it)
  const v = [];
  for (let i = 0; i < nv; ++i, p += 3) v.push([+t[p], +t[p + 1], +t[p + 2]]);
  const f = [];
  for (let i = 0; i < nf; ++i) {
    const n = +t[p++];
    f.push(t.slice(p, p + n).map(Number));
    p += n;
  }
  return { v, f };
}

function writeOff(file, polys) {
  const lines = [];
  let nv = 0;
  const faces = [];
  for (const poly of polys) {
    const idx = [];
    for (const q of poly) {
      lines.push(`${q[0]} ${q[1]} ${q[2]}`);
      idx.push(nv++);
    }
    faces.push(`${idx.length} ${idx.join(' ')}`);
  }
  fs.writeFileSync(file, `OFF\n${nv} ${faces.length} 0\n${lines.join('\n')}\n${faces.join('\n')}\n`);
}

const [tool, op, out, ...inputs] = process.argv.slice(2);
const meshes = inputs.map(readOff);
const c0 = process.cpuUsage();
const done = () => {
  const c = process.cpuUsage(c0);
  console.error(`PEER_COMPUTE ${(c.user + c.system) / 1e6}`);
};

if (tool === 'csgjs') {
  const CSG = require('csg');
  const solids = meshes.map(({ v, f }) => {
    const polys = f.map((face) => {
      const a = v[face[0]], b = v[face[1]], c = v[face[2]];
      const u = [b[0] - a[0], b[1] - a[1], b[2] - a[2]], w = [c[0] - a[0], c[1] - a[1], c[2] - a[2]];
      const n = new CSG.Vector(u[1] * w[2] - u[2] * w[1], u[2] * w[0] - u[0] * w[2], u[0] * w[1] - u[1] * w[0]).unit();
      return new CSG.Polygon(face.map((i) => new CSG.Vertex(new CSG.Vector(v[i][0], v[i][1], v[i][2]), n)));
    });
    return CSG.fromPolygons(polys);
  });
  let r = solids[0];
  for (let i = 1; i < solids.length; ++i) {
    r = op === 'union' ? r.union(solids[i]) : op === 'intersection' ? r.intersect(solids[i]) : r.subtract(solids[i]);
  }
  const polys = r.toPolygons().map((p) => p.vertices.map((q) => [q.pos.x, q.pos.y, q.pos.z]));
  done();
  writeOff(out, polys);
} else {
  const { booleans, geometries } = require('@jscad/modeling');
  const solids = meshes.map(({ v, f }) => geometries.geom3.fromPoints(f.map((face) => face.map((i) => v[i]))));
  const fn = op === 'union' ? booleans.union : op === 'intersection' ? booleans.intersect : booleans.subtract;
  const r = fn(...solids);
  const polys = geometries.geom3.toPolygons(r).map((p) => p.vertices);
  done();
  writeOff(out, polys);
}
