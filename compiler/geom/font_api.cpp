// geom/font_api.cpp — dlopen of FreeType, HarfBuzz and fontconfig by their Debian 12 sonames,
// and dlsym of the functions font_api.h lists.
#include "geom/font_api.h"

#include <dlfcn.h>

#include <mutex>

namespace bspcsg::geom {

namespace {
constexpr const char* kLibraries[3] = {"libfreetype.so.6", "libharfbuzz.so.0",
                                       "libfontconfig.so.1"};

struct Loaded {
  FontApi api;
  bool ok = false;
  std::string why;
};

Loaded Load() {
  Loaded r;
  void* handles[3] = {nullptr, nullptr, nullptr};
  for (int i = 0; i < 3; ++i) {
    // Kept open for the life of the process: faces and configurations outlive any caller.
    handles[i] = dlopen(kLibraries[i], RTLD_NOW | RTLD_LOCAL);
    if (!handles[i]) {
      const char* e = dlerror();
      r.why = e ? e : kLibraries[i];
      return r;
    }
  }
#define BSPCSG_FONT_LOAD(lib, name)                                                 \
  r.api.name = reinterpret_cast<decltype(&::name)>(dlsym(handles[lib], #name));     \
  if (!r.api.name) {                                                                \
    r.why = std::string(kLibraries[lib]) + " has no " #name;                        \
    return r;                                                                       \
  }
  BSPCSG_FONT_FUNCTIONS(BSPCSG_FONT_LOAD)
#undef BSPCSG_FONT_LOAD
  r.ok = true;
  return r;
}
}  // namespace

const FontApi* LoadFontApi(std::string* why) {
  static const Loaded loaded = Load();
  if (!loaded.ok && why) *why = loaded.why;
  return loaded.ok ? &loaded.api : nullptr;
}

}  // namespace bspcsg::geom
