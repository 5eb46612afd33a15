// color_schemes.cpp — OpenSCAD 2021.01's render color schemes for --colorscheme: the three
// colors a rendered PNG uses (background, cgal-face-front for faces without a color(),
// cgal-edge-front for --view=edges), as its color-schemes/render/*.json files give them.
#include <cstdint>
#include <string>

#include "backend.h"

namespace bspcsg::backend {
namespace {

struct Scheme {
  std::string_view name;
  uint32_t background, face, edge;  // 0xRRGGBB
};

constexpr Scheme kSchemes[] = {
    {"Cornfield", 0xffffe5, 0xf9d72c, 0xffec5e},  {"Metallic", 0xaaaaff, 0xddddff, 0xff0000},
    {"Sunset", 0xaa4444, 0xffaaaa, 0xff0000},     {"Starnight", 0x000000, 0xffffe0, 0x0000ff},
    {"BeforeDawn", 0x333333, 0xcccccc, 0xff0000}, {"Nature", 0xfafafa, 0x16a085, 0xff0000},
    {"DeepOcean", 0x333333, 0xeeeeee, 0x0000ff},  {"Solarized", 0xfdf6e3, 0xb58800, 0xb58800},
    {"Tomorrow", 0xf8f8f8, 0x3e999f, 0x4d4d4c},   {"Tomorrow Night", 0x1d1f21, 0x8abeb7, 0xc5c8c6},
    {"Monotone", 0xffffe5, 0xf9d72c, 0xff0000},
};

Color FromHex(uint32_t rgb) {
  return {float((rgb >> 16) & 0xff) / 255.0f, float((rgb >> 8) & 0xff) / 255.0f,
          float(rgb & 0xff) / 255.0f, 1.0f};
}

}  // namespace

bool ApplyColorScheme(std::string_view name, RenderOptions* options) {
  for (const Scheme& s : kSchemes) {
    if (s.name != name) continue;
    options->background = FromHex(s.background);
    options->edgeColor = FromHex(s.edge);
    if (s.name == "Cornfield") options->defaultFace.reset();  // Color{} is exactly its face
    else options->defaultFace = FromHex(s.face);
    return true;
  }
  return false;
}

std::string ColorSchemeNames() {
  std::string names;
  for (const Scheme& s : kSchemes) names += (names.empty() ? "" : ", ") + std::string(s.name);
  return names;
}

}  // namespace bspcsg::backend
