// tinygltf_impl.cpp: the one translation unit that compiles tinygltf (Debian's libtinygltf-dev
// header, the library itself) into bspcsg instead of linking its shared object: loading
// libtinygltf.so and the libstb.so it needs cost every run ~0.2 ms of symbol relocation before
// main. Same configuration macros as every includer (none), so the class layouts agree; its
// image codecs come from Debian's static libstb.a.
#define TINYGLTF_IMPLEMENTATION
#include <tiny_gltf.h>
