// rasterizer.cpp — edge-function triangle fill (one consistent tie rule, so a shared edge is
// covered once), DDA lines, box resolve. Deterministic: plain double arithmetic, fixed order.
#include "rasterizer.h"

#include <algorithm>
#include <cmath>
#include <limits>

namespace bspcsg::backend {
namespace {

struct P2 {
  double x, y, c;
};

double RawEdge(const P2& a, const P2& b, double px, double py) {
  return (b.x - a.x) * (py - a.y) - (b.y - a.y) * (px - a.x);
}

// Edge function evaluated with the endpoints in one canonical order, so the two triangles of a
// shared edge get exactly opposite values (no cracks, no double coverage from rounding).
double Edge(const P2& a, const P2& b, double px, double py) {
  const bool ordered = a.y < b.y || (a.y == b.y && a.x < b.x);
  return ordered ? RawEdge(a, b, px, py) : -RawEdge(b, a, px, py);
}

// Tie rule for a sample exactly on an edge: owned by "top" and "left" edges only.
bool OwnsTie(const P2& a, const P2& b) {
  const double dy = b.y - a.y, dx = b.x - a.x;
  return dy < 0 || (dy == 0 && dx > 0);
}

}  // namespace

SampleBuffer::SampleBuffer(int width, int height, int supersample, const Float3& background)
    : width_(width),
      height_(height),
      ss_(supersample),
      sw_(width * supersample),
      sh_(height * supersample),
      color_(static_cast<size_t>(sw_) * sh_ * 3),
      closeness_(static_cast<size_t>(sw_) * sh_, -std::numeric_limits<double>::infinity()) {
  for (size_t i = 0; i < closeness_.size(); ++i) {
    for (int k = 0; k < 3; ++k) color_[3 * i + k] = background[k];
  }
}

void SampleBuffer::Shade(size_t index, double closeness, const Float3& color, float alpha) {
  if (!(closeness > closeness_[index])) return;
  float* dst = &color_[3 * index];
  if (alpha >= 1.0f) {
    closeness_[index] = closeness;
    for (int k = 0; k < 3; ++k) dst[k] = color[k];
  } else {
    for (int k = 0; k < 3; ++k) dst[k] = alpha * color[k] + (1 - alpha) * dst[k];
  }
}

void SampleBuffer::FillTriangle(const ScreenPoint& a, const ScreenPoint& b, const ScreenPoint& c,
                                const Float3& color, float alpha) {
  P2 p[3] = {{a.x * ss_, a.y * ss_, a.closeness},
             {b.x * ss_, b.y * ss_, b.closeness},
             {c.x * ss_, c.y * ss_, c.closeness}};
  double area = Edge(p[0], p[1], p[2].x, p[2].y);
  if (!(std::fabs(area) > 0) || !std::isfinite(area)) return;
  if (area < 0) {  // make the winding positive, so "inside" is E >= 0 for every edge
    std::swap(p[1], p[2]);
    area = -area;
  }
  const double minX = std::min({p[0].x, p[1].x, p[2].x});
  const double maxX = std::max({p[0].x, p[1].x, p[2].x});
  const double minY = std::min({p[0].y, p[1].y, p[2].y});
  const double maxY = std::max({p[0].y, p[1].y, p[2].y});
  const int x0 = std::max(0, static_cast<int>(std::floor(minX - 0.5)));
  const int x1 = std::min(sw_ - 1, static_cast<int>(std::ceil(maxX - 0.5)));
  const int y0 = std::max(0, static_cast<int>(std::floor(minY - 0.5)));
  const int y1 = std::min(sh_ - 1, static_cast<int>(std::ceil(maxY - 0.5)));
  const bool tie[3] = {OwnsTie(p[1], p[2]), OwnsTie(p[2], p[0]), OwnsTie(p[0], p[1])};
  for (int y = y0; y <= y1; ++y) {
    const double py = y + 0.5;
    for (int x = x0; x <= x1; ++x) {
      const double px = x + 0.5;
      const double w[3] = {Edge(p[1], p[2], px, py), Edge(p[2], p[0], px, py),
                           Edge(p[0], p[1], px, py)};
      bool inside = true;
      for (int k = 0; k < 3 && inside; ++k) inside = w[k] > 0 || (w[k] == 0 && tie[k]);
      if (!inside) continue;
      const double closeness = (w[0] * p[0].c + w[1] * p[1].c + w[2] * p[2].c) / area;
      Shade(static_cast<size_t>(y) * sw_ + x, closeness, color, alpha);
    }
  }
}

void SampleBuffer::DrawLine(const ScreenPoint& a, const ScreenPoint& b, const Float3& color) {
  const double ax = a.x * ss_, ay = a.y * ss_, bx = b.x * ss_, by = b.y * ss_;
  const double length = std::max(std::fabs(bx - ax), std::fabs(by - ay));
  if (!std::isfinite(length)) return;
  // Lines longer than the whole grid are clipped by the sample loop; cap the step count.
  const int steps = static_cast<int>(std::min(std::ceil(length), 4.0 * (sw_ + sh_))) + 1;
  const int half = ss_ / 2;
  for (int i = 0; i <= steps; ++i) {
    const double t = static_cast<double>(i) / steps;
    const double x = ax + (bx - ax) * t, y = ay + (by - ay) * t;
    const double c = a.closeness + (b.closeness - a.closeness) * t;
    const int cx = static_cast<int>(std::floor(x)), cy = static_cast<int>(std::floor(y));
    for (int sy = cy - half; sy < cy - half + ss_; ++sy) {
      if (sy < 0 || sy >= sh_) continue;
      for (int sx = cx - half; sx < cx - half + ss_; ++sx) {
        if (sx < 0 || sx >= sw_) continue;
        const size_t index = static_cast<size_t>(sy) * sw_ + sx;
        // Depth tolerance: an edge lies on its own faces; accept 0.1% of the depth measure.
        const double surface = closeness_[index];
        if (c + 1e-3 * std::fabs(surface) + 1e-12 < surface) continue;
        for (int k = 0; k < 3; ++k) color_[3 * index + k] = color[k];
      }
    }
  }
}

std::vector<uint8_t> SampleBuffer::Resolve() const {
  std::vector<uint8_t> rgb(static_cast<size_t>(width_) * height_ * 3);
  const double scale = 1.0 / (ss_ * ss_);
  for (int y = 0; y < height_; ++y) {
    for (int x = 0; x < width_; ++x) {
      double sum[3] = {0, 0, 0};
      for (int sy = 0; sy < ss_; ++sy) {
        for (int sx = 0; sx < ss_; ++sx) {
          const size_t index = static_cast<size_t>(y * ss_ + sy) * sw_ + (x * ss_ + sx);
          for (int k = 0; k < 3; ++k) sum[k] += color_[3 * index + k];
        }
      }
      for (int k = 0; k < 3; ++k) {
        const double v = std::clamp(sum[k] * scale, 0.0, 1.0);
        rgb[(static_cast<size_t>(y) * width_ + x) * 3 + k] =
            static_cast<uint8_t>(std::floor(v * 255.0 + 0.5));
      }
    }
  }
  return rgb;
}

}  // namespace bspcsg::backend
