// winding.h — the winding number of a triangle surface on the integer grid at a point, by an
// exact ray cast (used to label the cells of a tree built from a snapped, self-intersecting
// mesh by the surface rather than by the faces that happen to end its path).
#pragma once
#include <array>
#include <cstdint>
#include <vector>

namespace bspcsg::kernel {

class WindingOracle {
 public:
  using Tri = std::array<std::array<int64_t, 3>, 3>;  // grid coordinates, |x| < 2^26
  explicit WindingOracle(std::vector<Tri> tris);
  // Signed crossings of the ray from p along +x with the triangles (counter-clockwise seen from
  // outside: 1 inside a closed outward surface, 0 outside). Exact for p rounded to 2^-20 grid
  // steps; a ray through an edge or vertex is decided by a symbolic perturbation of p.
  int Winding(const double p[3]) const;

 private:
  std::vector<Tri> tris_;
  std::vector<int64_t> maxX_;            // per triangle (ray filter)
  int64_t lo_[2] = {0, 0};               // (y, z) bucket grid origin ...
  double cell_[2] = {1, 1};              // ... cell size ...
  int cells_[2] = {1, 1};                // ... and cell counts
  std::vector<uint32_t> start_, items_;  // triangles by bucket (CSR)
};

}  // namespace bspcsg::kernel
