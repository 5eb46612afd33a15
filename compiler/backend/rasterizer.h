// rasterizer.h — a software z-buffer over a supersampled grid: filled triangles (opaque or
// alpha-blended), depth-tested lines, and a box-filter resolve to 8-bit RGB.
// Coordinates are image pixels ((0,0) top-left); each pixel holds supersample² samples.
#pragma once
#include <cstdint>
#include <vector>

#include "primitives.h"
#include "view.h"

namespace bspcsg::backend {

class SampleBuffer {
 public:
  SampleBuffer(int width, int height, int supersample, const Float3& background);

  // alpha 1: opaque, writes depth. alpha < 1: blends over what is nearer-tested, no depth write.
  void FillTriangle(const ScreenPoint& a, const ScreenPoint& b, const ScreenPoint& c,
                    const Float3& color, float alpha);
  // A line one pixel wide, drawn where it is not behind the surface (small depth tolerance).
  void DrawLine(const ScreenPoint& a, const ScreenPoint& b, const Float3& color);
  // Row-major RGB, 3 bytes a pixel.
  std::vector<uint8_t> Resolve() const;

 private:
  void Shade(size_t index, double closeness, const Float3& color, float alpha);

  int width_, height_, ss_, sw_, sh_;  // sw_/sh_: sample grid size
  std::vector<float> color_;           // 3 per sample
  std::vector<double> closeness_;      // per sample, -inf = empty
};

}  // namespace bspcsg::backend
