// format.cpp — output formats by file extension and by --export-format name.
#include <algorithm>
#include <cctype>
#include <string>

#include "backend.h"

namespace bspcsg::backend {
namespace {

struct FormatEntry {
  std::string_view name;
  Format format;
};

// First entry of each format is its canonical name (and extension).
constexpr FormatEntry kFormats[] = {
    {"stl", Format::kStl},   {"asciistl", Format::kStl}, {"binstl", Format::kStl},
    {"off", Format::kOff},   {"obj", Format::kObj},      {"ply", Format::kPly},
    {"gltf", Format::kGltf}, {"glb", Format::kGlb},      {"drc", Format::kDrc},
    {"draco", Format::kDrc}, {"png", Format::kPng},      {"csg", Format::kCsg},
    {"echo", Format::kEcho}, {"svg", Format::kSvg},     {"dxf", Format::kDxf},
    {"3mf", Format::k3mf},   {"amf", Format::kAmf},
};

std::string Lower(std::string_view text) {
  std::string out(text);
  std::transform(out.begin(), out.end(), out.begin(),
                 [](unsigned char c) { return static_cast<char>(std::tolower(c)); });
  return out;
}

}  // namespace

std::optional<Format> FormatFromName(std::string_view name) {
  const std::string lower = Lower(name);
  for (const FormatEntry& entry : kFormats) {
    if (entry.name == lower) return entry.format;
  }
  return std::nullopt;
}

std::optional<Format> FormatFromPath(std::string_view path) {
  const size_t slash = path.find_last_of('/');
  const std::string_view base = slash == std::string_view::npos ? path : path.substr(slash + 1);
  const size_t dot = base.find_last_of('.');
  if (dot == std::string_view::npos || dot == 0) return std::nullopt;  // "x", ".glb"
  const std::string ext = Lower(base.substr(dot + 1));
  if (ext == "asciistl" || ext == "binstl" || ext == "draco") return std::nullopt;  // names only
  return FormatFromName(ext);
}

std::string_view FormatName(Format format) {
  for (const FormatEntry& entry : kFormats) {
    if (entry.format == format) return entry.name;
  }
  return "";
}

bool IsBackendFormat(Format format) {
  return format == Format::kGltf || format == Format::kGlb || format == Format::kDrc ||
         format == Format::kPng || format == Format::k3mf || format == Format::kAmf;
}

bool WriteBackendFormat(const TriMesh& mesh, Format format, const ExportOptions& options,
                        const std::string& path, std::string* error) {
  switch (format) {
    case Format::kGltf:
    case Format::kGlb: {
      GltfOptions gltf = options.gltf;
      gltf.binary = format == Format::kGlb;
      return WriteGltf(mesh, gltf, path, error);
    }
    case Format::kDrc:
      return WriteDraco(mesh, options.draco, path, error);
    case Format::kPng:
      return RenderPng(mesh, options.render, path, error);
    case Format::k3mf:
      return Write3mf(mesh, path, error);
    case Format::kAmf:
      return WriteAmf(mesh, path, error);
    default:
      *error = "cannot write '" + path + "': format '" + std::string(FormatName(format)) +
               "' is not written by the backend";
      return false;
  }
}

}  // namespace bspcsg::backend
