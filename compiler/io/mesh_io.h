// io/mesh_io.h — reading and writing mesh files: STL (ASCII and binary), OFF, OBJ, PLY (ASCII
// and binary); reading also 3MF and AMF (written by the back end). The format comes from the
// extension (case-insensitive).
//
// Precision: text formats are read with correctly rounded parsing and written with the shortest
// decimal that reads back to the same double (std::to_chars, at most 17 significant digits), so
// a write/read round trip is bit-exact. Binary PLY is written with `double` properties (exact).
// Binary STL is float32 by definition: writing it rounds every coordinate to float.
// (OpenMesh 9.0's readers and writers convert every coordinate to float32, and its OFF reader
// rejects a UTF-8 BOM and a header without the edge count, so the parsers here are our own.)
#pragma once
#include <string>

#include "bspcsg/mesh.h"

namespace bspcsg::io {

// Reads a mesh file. STL corners are welded where their coordinates are exactly equal (-0 == 0);
// other formats keep their own indices (unreferenced vertices stay). In every format a face's
// consecutive repeated corners are merged and faces left with fewer than 3 corners are dropped
// (they have no area). No closedness check here: see mesh_check.h.
// On failure returns false and sets *error to one line naming the file, e.g.
//   "tray.stl: error: cannot open file"
//   "x.foo: error: unknown mesh format '.foo' (expected .stl .off .obj .ply .3mf .amf)"
//   "empty.stl: error: file contains no triangles"
//   "nan.off: error: non-finite vertex coordinate (vertex 3)"   (0-based, in file order)
//   "bad.off:7: error: face index 12 out of range (4 vertices)"  (with a line for text syntax)
bool ReadMesh(const std::string& path, PolyMesh* out, std::string* error);

struct WriteOptions {
  bool asciiStl = false;  // .stl: ASCII instead of binary (binary rounds coordinates to float)
  bool asciiPly = false;  // .ply: ASCII instead of binary little-endian (both exact)
};

// True when `path` has an extension WriteMesh knows; otherwise sets *error like ReadMesh.
bool CheckMeshExtension(const std::string& path, std::string* error);

// Writes `mesh` (triangles only; materials are ignored) atomically (atomic_file.h): on failure
// no file is left behind and *error is one line naming the file.
bool WriteMesh(const std::string& path, const TriMesh& mesh, std::string* error,
               const WriteOptions& options = {});

// The file's contents for the format of `path`'s extension (what WriteMesh writes).
bool EncodeMesh(const std::string& path, const TriMesh& mesh, std::string* bytes,
                std::string* error, const WriteOptions& options = {});

}  // namespace bspcsg::io
