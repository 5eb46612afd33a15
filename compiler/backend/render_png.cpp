// render_png.cpp — headless PNG render of a TriMesh the way OpenSCAD's viewer shows it: camera
// (view.h), flat Lambert shading with OpenSCAD's fixed lights, z-buffer, transparent triangles
// blended back to front, optional polygon edges; encoded with stb_image_write.
#define STB_IMAGE_WRITE_IMPLEMENTATION
#define STB_IMAGE_WRITE_STATIC
#include <stb_image_write.h>

#include <algorithm>
#include <cmath>
#include <numeric>

#include "backend.h"
#include "output_file.h"
#include "rasterizer.h"
#include "view.h"

namespace bspcsg::backend {
namespace {

// OpenSCAD's lighting: ambient 0.2 plus two opposite white lights, so diffuse = |n · l|. The
// lights sit at (-1,-1,1) and (1,1,-1) after gluLookAt only, i.e. along (-1,1,1) in eye space.
// Checked against OpenSCAD 2021.01's own PNG of a cube (top 1.0, front 0.57, right 0.67).
constexpr double kAmbient = 0.2;
constexpr double kLight[3] = {-0.57735026918962573, 0.57735026918962573, 0.57735026918962573};
constexpr int kMaxSupersample = 4;             // 16 samples a pixel is plenty for a preview
constexpr size_t kMaxSamples = size_t{1} << 26;  // 16 bytes each: ~1 GiB of sample buffers
// Two faces meet at a drawn edge unless their normals agree to this (coplanar triangles of one
// polygon are not outlined, as in OpenSCAD).
constexpr double kCoplanarDot = 1.0 - 1e-9;

Float3 ToFloat3(const Color& c) { return {c.r, c.g, c.b}; }

// Clips an eye-space polygon to -z >= nearDepth (Sutherland–Hodgman on one plane).
std::vector<Vec3> ClipNear(const std::vector<Vec3>& in, double nearDepth) {
  std::vector<Vec3> out;
  for (size_t i = 0; i < in.size(); ++i) {
    const Vec3& a = in[i];
    const Vec3& b = in[(i + 1) % in.size()];
    const double da = -a[2] - nearDepth, db = -b[2] - nearDepth;
    if (da >= 0) out.push_back(a);
    if ((da >= 0) != (db >= 0)) {
      const double t = da / (da - db);
      out.push_back({a[0] + (b[0] - a[0]) * t, a[1] + (b[1] - a[1]) * t, a[2] + (b[2] - a[2]) * t});
    }
  }
  return out;
}

struct Drawable {
  std::array<Vec3, 3> eye;
  Float3 color;
  float alpha;
  double depth;  // centroid depth, for back-to-front blending
};

void Draw(const Drawable& d, const View& view, SampleBuffer* buffer) {
  std::vector<Vec3> poly(d.eye.begin(), d.eye.end());
  if (!view.Orthographic()) poly = ClipNear(poly, view.NearDepth());
  if (poly.size() < 3) return;
  const ScreenPoint first = view.Project(poly[0]);
  for (size_t i = 1; i + 1 < poly.size(); ++i) {
    buffer->FillTriangle(first, view.Project(poly[i]), view.Project(poly[i + 1]), d.color,
                         d.alpha);
  }
}

void DrawEdges(const TriMesh& mesh, const std::vector<Vec3>& normals, const View& view,
               const Float3& color, SampleBuffer* buffer) {
  // Undirected edges (low, high, triangle), sorted: the users of one edge are adjacent.
  struct EdgeUse {
    uint32_t low, high;
    uint32_t triangle;
    bool operator<(const EdgeUse& o) const {
      return low != o.low ? low < o.low : high != o.high ? high < o.high : triangle < o.triangle;
    }
  };
  std::vector<EdgeUse> uses;
  uses.reserve(mesh.triangles.size() * 3);
  for (size_t t = 0; t < mesh.triangles.size(); ++t) {
    const auto& tri = mesh.triangles[t];
    for (int k = 0; k < 3; ++k) {
      const uint32_t a = tri[k], b = tri[(k + 1) % 3];
      uses.push_back({std::min(a, b), std::max(a, b), static_cast<uint32_t>(t)});
    }
  }
  std::sort(uses.begin(), uses.end());
  for (size_t i = 0; i < uses.size();) {
    size_t end = i + 1;
    while (end < uses.size() && uses[end].low == uses[i].low && uses[end].high == uses[i].high) {
      ++end;
    }
    const EdgeUse edge = uses[i];
    bool feature = end - i != 2;
    if (!feature) {
      const Vec3& n0 = normals[uses[i].triangle];
      const Vec3& n1 = normals[uses[i + 1].triangle];
      feature = n0[0] * n1[0] + n0[1] * n1[1] + n0[2] * n1[2] < kCoplanarDot;
    }
    i = end;
    if (!feature) continue;
    std::vector<Vec3> seg{view.ToEye(mesh.vertices[edge.low]),
                          view.ToEye(mesh.vertices[edge.high])};
    if (!view.Orthographic()) {
      const double nearDepth = view.NearDepth();
      const double da = -seg[0][2] - nearDepth, db = -seg[1][2] - nearDepth;
      if (da < 0 && db < 0) continue;
      if ((da < 0) != (db < 0)) {
        const double t = da / (da - db);
        const Vec3 cut{seg[0][0] + (seg[1][0] - seg[0][0]) * t,
                       seg[0][1] + (seg[1][1] - seg[0][1]) * t,
                       seg[0][2] + (seg[1][2] - seg[0][2]) * t};
        seg[da < 0 ? 0 : 1] = cut;
      }
    }
    buffer->DrawLine(view.Project(seg[0]), view.Project(seg[1]), color);
  }
}

void AppendBytes(void* context, void* data, int size) {
  static_cast<std::string*>(context)->append(static_cast<const char*>(data), size);
}

}  // namespace

bool RenderPng(const TriMesh& mesh, const RenderOptions& options, const std::string& path,
               std::string* error) {
  auto fail = [&](const std::string& why) {
    *error = "cannot write '" + path + "': " + why;
    return false;
  };
  if (options.width < 1 || options.height < 1 ||
      static_cast<size_t>(options.width) * options.height > kMaxSamples) {
    return fail("image size " + std::to_string(options.width) + "x" +
                std::to_string(options.height) + " is out of range");
  }
  std::vector<Color> palette;  // the palette glTF would write
  std::string why;
  if (!CheckMesh(mesh, &palette, &why)) return fail(why);

  // Bounds of the vertices that triangles use.
  Vec3 lo{0, 0, 0}, hi{0, 0, 0};
  bool empty = true;
  for (const auto& tri : mesh.triangles) {
    for (uint32_t v : tri) {
      for (int k = 0; k < 3; ++k) {
        lo[k] = empty ? mesh.vertices[v][k] : std::min(lo[k], mesh.vertices[v][k]);
        hi[k] = empty ? mesh.vertices[v][k] : std::max(hi[k], mesh.vertices[v][k]);
      }
      empty = false;
    }
  }
  const View view(options, lo, hi, empty, options.width, options.height);

  int ss = std::clamp(options.supersample, 1, kMaxSupersample);
  while (ss > 1 && static_cast<size_t>(options.width) * options.height * ss * ss > kMaxSamples) {
    --ss;
  }
  SampleBuffer buffer(options.width, options.height, ss, ToFloat3(options.background));

  std::vector<Vec3> normals(mesh.triangles.size());
  std::vector<Drawable> opaque, transparent;
  for (size_t t = 0; t < mesh.triangles.size(); ++t) {
    const auto& tri = mesh.triangles[t];
    const Vec3& a = mesh.vertices[tri[0]];
    const Vec3& b = mesh.vertices[tri[1]];
    const Vec3& c = mesh.vertices[tri[2]];
    normals[t] = TriangleNormal(a, b, c);
    const Vec3 n = view.NormalToEye(normals[t]);
    const double diffuse = std::fabs(n[0] * kLight[0] + n[1] * kLight[1] + n[2] * kLight[2]);
    const float shade = static_cast<float>(std::min(1.0, kAmbient + diffuse));
    const uint32_t materialIndex = mesh.triangleMaterial.empty() ? 0 : mesh.triangleMaterial[t];
    const Color& material = options.defaultFace && palette[materialIndex] == Color{}
                                ? *options.defaultFace
                                : palette[materialIndex];
    Drawable d{{view.ToEye(a), view.ToEye(b), view.ToEye(c)},
               {material.r * shade, material.g * shade, material.b * shade},
               std::clamp(material.a, 0.0f, 1.0f),
               0};
    d.depth = -(d.eye[0][2] + d.eye[1][2] + d.eye[2][2]) / 3;
    if (d.alpha <= 0.0f) continue;
    (d.alpha < 1.0f ? transparent : opaque).push_back(d);
  }
  for (const Drawable& d : opaque) Draw(d, view, &buffer);
  std::stable_sort(transparent.begin(), transparent.end(),
                   [](const Drawable& x, const Drawable& y) { return x.depth > y.depth; });
  for (const Drawable& d : transparent) Draw(d, view, &buffer);
  if (options.edges) DrawEdges(mesh, normals, view, ToFloat3(options.edgeColor), &buffer);

  const std::vector<uint8_t> rgb = buffer.Resolve();
  std::string png;
  if (!stbi_write_png_to_func(AppendBytes, &png, options.width, options.height, 3, rgb.data(),
                              options.width * 3)) {
    return fail("PNG encoding failed");
  }
  return WriteOutputFile(path, png, error);
}

}  // namespace bspcsg::backend
