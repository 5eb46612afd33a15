// io/mesh_io_internal.h — what the mesh reader and writer share: format from the extension.
#pragma once
#include <string>

namespace bspcsg::io {

enum class MeshFormat { kStl, kOff, kObj, kPly, kUnknown };

// Format from the extension, case-insensitive; *ext gets the extension as written (".STL").
MeshFormat FormatOfPath(const std::string& path, std::string* ext);
// "unknown mesh format '.foo' (expected .stl .off .obj .ply)"
std::string UnknownFormatProblem(const std::string& ext);

}  // namespace bspcsg::io
