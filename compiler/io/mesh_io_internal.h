// io/mesh_io_internal.h — what the mesh readers and the writer share: format from the
// extension, the parse error, the 3MF/AMF readers (mesh_read_xml.cpp; their XML scanner is
// xml_scan.h, shared with the SVG reader).
#pragma once
#include <cstddef>
#include <string>
#include <string_view>
#include <utility>

#include "bspcsg/mesh.h"

namespace bspcsg::io {

enum class MeshFormat { kStl, kOff, kObj, kPly, k3mf, kAmf, kUnknown };

// Format from the extension, case-insensitive; *ext gets the extension as written (".STL").
MeshFormat FormatOfPath(const std::string& path, std::string* ext);
// "unknown mesh format '.foo' (expected .stl .off .obj .ply .3mf .amf)"; for writing, the
// formats io writes (.stl .off .obj .ply).
std::string UnknownFormatProblem(const std::string& ext, bool reading = true);

// Text from a file for a one-line message: at most `max` bytes (then "..."), control bytes and
// bytes that are not valid UTF-8 shown as '?'.
std::string Printable(std::string_view s, size_t max);

// Thrown by the parsers; ReadMesh turns it into the one error line.
struct ParseError {
  size_t line;  // 0: no line
  std::string message;
  size_t at = std::string::npos;  // byte offset of the problem, when known (the XML scanner)
};

// 1-based line and column (in bytes) of byte offset `at` of `s`.
std::pair<size_t, size_t> LineColumn(std::string_view s, size_t at);

// .3mf: the ZIP package's model part, every <object>'s <mesh> (vertices, triangles) in file
// order, components and build transforms ignored (as OpenSCAD 2021.01's import). .amf: XML, or a
// ZIP holding it; every <object>'s <mesh>, all of its <volume>s. Both throw ParseError.
void Parse3mf(std::string_view data, PolyMesh* mesh);
void ParseAmf(std::string_view data, PolyMesh* mesh);

}  // namespace bspcsg::io
