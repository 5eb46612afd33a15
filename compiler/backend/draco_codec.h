// draco_codec.h — one Primitive → one Draco bitstream (positions, optional normals), checked by
// decoding it again: glTF accessors must describe the decoded data, and Draco's edgebreaker may
// renumber or split points, so counts and bounds come from the decoded mesh, not the input.
#pragma once
#include <string>

#include "backend.h"
#include "primitives.h"

namespace bspcsg::backend {

struct DracoBlob {
  std::string bytes;        // the bitstream
  size_t points = 0;        // decoded point count
  size_t faces = 0;         // decoded triangle count
  Float3 min{}, max{};      // decoded position bounds
  int positionId = -1;      // attribute unique ids inside the bitstream
  int normalId = -1;        // -1 without normals
};

// Encodes positions and, when prim.normals is not empty, normals.
bool EncodeDraco(const Primitive& prim, const DracoOptions& options, DracoBlob* out,
                 std::string* error);

// Checks the option ranges; message names the option (--draco-bits).
bool CheckDracoOptions(const DracoOptions& options, std::string* error);

}  // namespace bspcsg::backend
