// backend.h — the one public header of bspcsg_backend: output formats by name/extension, and the
// writers this library owns: glTF 2.0 (.gltf + .bin, .glb, optionally KHR_draco_mesh_compression),
// Draco (.drc), 3MF, AMF, a headless PNG render and SVG/DXF of a 2D object. STL/OFF/OBJ/PLY are io's
// (compiler/io/mesh_io.h).
// Every writer is deterministic (same mesh and options: same bytes) and replaces the output file
// atomically (temp + rename), so a failed run never leaves a half-written file.
#pragma once
#include <array>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "bspcsg/mesh.h"

namespace bspcsg::backend {

enum class Format {
  kStl, kOff, kObj, kPly, kGltf, kGlb, kDrc, kPng, kCsg, kEcho, kSvg, kDxf, k3mf, kAmf
};
// The formats of a 2D top-level object (WriteSvg, WriteDxf); every other one needs 3D.
inline bool Is2dFormat(Format f) { return f == Format::kSvg || f == Format::kDxf; }

// By extension, case-insensitive (".glb", ".GLTF", ...). nullopt for unknown or missing.
std::optional<Format> FormatFromPath(std::string_view path);
// By --export-format name, case-insensitive: "stl" (also "asciistl", "binstl"), "off", "obj",
// "ply", "gltf", "glb", "drc" (also "draco"), "png", "3mf", "amf", "svg", "dxf", "csg", "echo".
// nullopt for unknown.
std::optional<Format> FormatFromName(std::string_view name);
// Canonical lower-case name ("glb") and extension without dot ("glb").
std::string_view FormatName(Format format);

// ---- Draco ----------------------------------------------------------------------------------
struct DracoOptions {
  int positionBits = 14;      // --draco-bits N; 1..30 (Draco's quantization limit)
  int normalBits = 10;        // 1..30
  bool normals = false;       // store flat NORMALs (vertices split per face plane)
  int compressionLevel = 7;   // 0 (fastest) .. 10 (smallest); Draco speed = 10 - level
};

// Writes a .drc file: one Draco mesh of all triangles (materials are not stored).
bool WriteDraco(const TriMesh& mesh, const DracoOptions& options, const std::string& path,
                std::string* error);

// ---- glTF -----------------------------------------------------------------------------------
struct GltfOptions {
  // nullopt: from the path (".gltf" → JSON + separate ".bin", anything else → GLB).
  std::optional<bool> binary;
  bool normals = true;  // flat NORMALs; without them viewers must shade flat (glTF 2.0 §3.7.2.1)
  bool draco = false;   // KHR_draco_mesh_compression (extensionsRequired)
  DracoOptions dracoOptions;  // used when draco is set; .normals is taken from `normals`
  std::string generator;      // empty: "bspcsg <version>"
};

// One mesh, one primitive per material (first-use order). For "x.gltf" also writes "x.bin"
// (uri "x.bin", relative). An empty mesh gives a scene with one node and no mesh.
bool WriteGltf(const TriMesh& mesh, const GltfOptions& options, const std::string& path,
               std::string* error);

// ---- PNG ------------------------------------------------------------------------------------
// OpenSCAD's cameras. Gimbal: --camera=tx,ty,tz,rx,ry,rz,dist ($vpt, $vpr, $vpd).
// Vector: --camera=eye_x,eye_y,eye_z,center_x,center_y,center_z.
struct Camera {
  enum class Kind { kGimbal, kVector } kind = Kind::kGimbal;
  std::array<double, 3> translate{0, 0, 0};  // gimbal: the point looked at ($vpt)
  std::array<double, 3> rotate{55, 0, 25};   // gimbal: degrees ($vpr)
  double distance = 140;                     // gimbal ($vpd)
  std::array<double, 3> eye{0, 0, 0};        // vector
  std::array<double, 3> center{0, 0, 0};     // vector
};

// Parses the value of --camera (6 or 7 comma-separated numbers).
bool ParseCamera(std::string_view text, Camera* camera, std::string* error);
// Parses the value of --imgsize ("W,H", each 1..kMaxImageSide).
bool ParseImageSize(std::string_view text, int* width, int* height, std::string* error);

struct RenderOptions {
  int width = 800;   // --imgsize=W,H
  int height = 600;
  // nullopt: OpenSCAD's default view (rotate 55,0,25, centered on and fitted to the bounding
  // box). With a camera, viewAll/autoCenter behave as OpenSCAD's --viewall/--autocenter
  // (autoCenter acts only together with viewAll, as in OpenSCAD 2021.01).
  std::optional<Camera> camera;
  bool viewAll = false;
  bool autoCenter = false;
  bool orthographic = false;  // --projection=o (default perspective, fov 22.5°)
  bool edges = false;         // draw polygon edges (between non-coplanar triangles)
  Color background{1.0f, 1.0f, 229 / 255.0f, 1.0f};  // OpenSCAD "Cornfield" #ffffe5
  Color edgeColor{1.0f, 236 / 255.0f, 94 / 255.0f, 1.0f};  // Cornfield edge #ffec5e
  // Color of faces left at OpenSCAD's default material (Color{}): nullopt keeps it (Cornfield).
  std::optional<Color> defaultFace;
  int supersample = 2;  // samples per pixel side (anti-aliasing), 1..4
};

bool RenderPng(const TriMesh& mesh, const RenderOptions& options, const std::string& path,
               std::string* error);

// OpenSCAD 2021.01's render color schemes (--colorscheme=NAME; its color-schemes/render files:
// background, cgal-face-front, cgal-edge-front): sets options' background, defaultFace and
// edgeColor. False for an unknown name ("Cornfield" is the defaults).
bool ApplyColorScheme(std::string_view name, RenderOptions* options);
// "Cornfield, Metallic, Sunset, ..." for messages.
std::string ColorSchemeNames();

// ---- 3MF and AMF ---------------------------------------------------------------------------
// 3MF: a ZIP package with one mesh object in millimetres; colors (when the mesh has any other
// than OpenSCAD's default) as one <basematerials> group. AMF: plain XML, one <volume> per color.
std::string Encode3mfModel(const TriMesh& mesh);  // the package's 3D/3dmodel.model
bool Write3mf(const TriMesh& mesh, const std::string& path, std::string* error);
std::string EncodeAmf(const TriMesh& mesh);
bool WriteAmf(const TriMesh& mesh, const std::string& path, std::string* error);

// ---- 2D: SVG and DXF --------------------------------------------------------------------------
// One outline of a 2D shape, closed implicitly; outer outlines counter-clockwise, holes clockwise.
using Outline2 = std::vector<std::array<double, 2>>;
// The file contents (deterministic; coordinates in shortest round-trip form).
std::string EncodeSvg(const std::vector<Outline2>& outlines);
std::string EncodeDxf(const std::vector<Outline2>& outlines);
// Atomic writes; false with *error set for a non-finite coordinate or a failed write.
bool WriteSvg(const std::vector<Outline2>& outlines, const std::string& path, std::string* error);
bool WriteDxf(const std::vector<Outline2>& outlines, const std::string& path, std::string* error);

// ---- one entry for the driver -------------------------------------------------------------
struct ExportOptions {
  GltfOptions gltf;      // kGltf / kGlb (binary is taken from the format)
  DracoOptions draco;    // kDrc
  RenderOptions render;  // kPng
};

// True for the formats this library writes: kGltf, kGlb, kDrc, kPng, k3mf, kAmf. (kStl/kOff/kObj/kPly are
// io::WriteMesh's; kCsg and kEcho are the driver's.)
bool IsBackendFormat(Format format);
// Writes `mesh` to `path` in `format` (one of IsBackendFormat), whatever the path's extension.
bool WriteBackendFormat(const TriMesh& mesh, Format format, const ExportOptions& options,
                        const std::string& path, std::string* error);

}  // namespace bspcsg::backend
