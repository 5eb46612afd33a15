// view.h — OpenSCAD's camera model turned into one world → screen mapping for the rasterizer.
// Notation: object_rot / object_trans are OpenSCAD's internal gimbal values
// (object_rot = (90 - vpr.x, -vpr.y, -vpr.z), object_trans = -vpt); eye space is OpenGL's
// (x right, y up, looking down -z) after gluLookAt((0,-dist,0) → origin, up +z).
#pragma once
#include <array>

#include "backend.h"

namespace bspcsg::backend {

struct ScreenPoint {
  double x, y;       // pixels, (0,0) top-left corner of the image
  double closeness;  // larger is nearer; linear in screen space (1/depth, or -depth if ortho)
};

class View {
 public:
  // Resolves the camera (or OpenSCAD's default view) against the mesh bounds.
  View(const RenderOptions& options, const Vec3& boundsMin, const Vec3& boundsMax, bool empty,
       int width, int height);

  Vec3 ToEye(const Vec3& world) const;          // position
  Vec3 NormalToEye(const Vec3& normal) const;   // direction (rotation only)
  ScreenPoint Project(const Vec3& eye) const;   // eye space → pixels
  bool Orthographic() const { return orthographic_; }
  double NearDepth() const { return nearDepth_; }  // perspective clip: keep -eye.z >= this

 private:
  std::array<double, 9> rotation_{};  // row-major, world → eye (lookAt · Rx · Ry · Rz)
  Vec3 objectTrans_{};
  double distance_ = 140;
  double tanHalfFov_ = 0;
  double aspect_ = 1;
  int width_ = 1, height_ = 1;
  bool orthographic_ = false;
  double nearDepth_ = 0;
};

}  // namespace bspcsg::backend
