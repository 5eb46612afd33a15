// camera.cpp — --camera / --imgsize parsing and OpenSCAD's gimbal and vector cameras, viewall
// and autocenter (the view is fixed by object_rot, object_trans and the viewer distance).
#include <cerrno>
#include <cmath>
#include <cstdlib>
#include <string>
#include <vector>

#include "view.h"

namespace bspcsg::backend {
namespace {

constexpr double kPi = 3.14159265358979323846;
constexpr double kFovDegrees = 22.5;      // OpenSCAD's default field of view ($vpf)
constexpr double kDefaultDistance = 140;  // OpenSCAD's default $vpd (used for an empty mesh)
// Keeps one image's sample buffers (16 bytes a sample) around 1 GiB at most.
constexpr int kMaxImageSide = 8192;

double Radians(double degrees) { return degrees * kPi / 180.0; }
double Degrees(double radians) { return radians * 180.0 / kPi; }

bool ParseNumbers(std::string_view text, std::vector<double>* out) {
  out->clear();
  std::string s(text);
  const char* p = s.c_str();
  while (true) {
    char* end = nullptr;
    errno = 0;
    const double v = std::strtod(p, &end);
    if (end == p || errno == ERANGE || !std::isfinite(v)) return false;
    out->push_back(v);
    p = end;
    if (*p == '\0') return true;
    if (*p != ',') return false;
    ++p;
  }
}

// Row-major 3x3 product.
std::array<double, 9> Multiply(const std::array<double, 9>& a, const std::array<double, 9>& b) {
  std::array<double, 9> r{};
  for (int i = 0; i < 3; ++i)
    for (int j = 0; j < 3; ++j)
      for (int k = 0; k < 3; ++k) r[3 * i + j] += a[3 * i + k] * b[3 * k + j];
  return r;
}

// glRotated(angle, axis) for a coordinate axis (0 = x, 1 = y, 2 = z).
std::array<double, 9> AxisRotation(int axis, double degrees) {
  const double c = std::cos(Radians(degrees)), s = std::sin(Radians(degrees));
  switch (axis) {
    case 0: return {1, 0, 0, 0, c, -s, 0, s, c};
    case 1: return {c, 0, s, 0, 1, 0, -s, 0, c};
    default: return {c, -s, 0, s, c, 0, 0, 0, 1};
  }
}

}  // namespace

bool ParseCamera(std::string_view text, Camera* camera, std::string* error) {
  std::vector<double> v;
  if (!ParseNumbers(text, &v) || (v.size() != 6 && v.size() != 7)) {
    *error = "--camera needs 7 numbers (translate x,y,z, rotate x,y,z, distance) or 6 (eye x,y,z, "
             "center x,y,z), got '" + std::string(text) + "'";
    return false;
  }
  Camera c;
  if (v.size() == 7) {
    c.kind = Camera::Kind::kGimbal;
    c.translate = {v[0], v[1], v[2]};
    c.rotate = {v[3], v[4], v[5]};
    c.distance = v[6];
  } else {
    c.kind = Camera::Kind::kVector;
    c.eye = {v[0], v[1], v[2]};
    c.center = {v[3], v[4], v[5]};
  }
  *camera = c;
  return true;
}

bool ParseImageSize(std::string_view text, int* width, int* height, std::string* error) {
  std::vector<double> v;
  const bool ok = ParseNumbers(text, &v) && v.size() == 2 && v[0] == std::floor(v[0]) &&
                  v[1] == std::floor(v[1]) && v[0] >= 1 && v[1] >= 1 && v[0] <= kMaxImageSide &&
                  v[1] <= kMaxImageSide;
  if (!ok) {
    *error = "--imgsize needs two whole numbers W,H in 1.." + std::to_string(kMaxImageSide) +
             " (kMaxImageSide), got '" + std::string(text) + "'";
    return false;
  }
  *width = static_cast<int>(v[0]);
  *height = static_cast<int>(v[1]);
  return true;
}

View::View(const RenderOptions& options, const Vec3& boundsMin, const Vec3& boundsMax,
           bool empty, int width, int height)
    : width_(width), height_(height), orthographic_(options.orthographic) {
  const Camera camera = options.camera.value_or(Camera{});
  const bool viewAll = !options.camera || options.viewAll;
  const bool autoCenter = !options.camera || options.autoCenter;
  Vec3 objectRot;
  if (camera.kind == Camera::Kind::kGimbal) {
    objectRot = {90 - camera.rotate[0], -camera.rotate[1], -camera.rotate[2]};
    objectTrans_ = {-camera.translate[0], -camera.translate[1], -camera.translate[2]};
    distance_ = camera.distance;
  } else {
    const Vec3 dir{camera.center[0] - camera.eye[0], camera.center[1] - camera.eye[1],
                   camera.center[2] - camera.eye[2]};
    objectTrans_ = {-camera.center[0], -camera.center[1], -camera.center[2]};
    const double flat = std::hypot(dir[0], dir[1]);
    distance_ = std::sqrt(flat * flat + dir[2] * dir[2]);
    objectRot[2] = (dir[0] == 0 && dir[1] == 0) ? (dir[2] < 0 ? 0 : 180)
                                                : -Degrees(std::atan2(dir[1], dir[0])) + 90;
    objectRot[1] = 0;
    objectRot[0] = -Degrees(std::atan2(dir[2], flat));
  }
  if (viewAll) {
    if (empty) {
      objectTrans_ = {0, 0, 0};
      distance_ = kDefaultDistance;
    } else {
      const Vec3 center{(boundsMin[0] + boundsMax[0]) / 2, (boundsMin[1] + boundsMax[1]) / 2,
                        (boundsMin[2] + boundsMax[2]) / 2};
      if (autoCenter) objectTrans_ = {-center[0], -center[1], -center[2]};
      const double bboxRadius = std::hypot(boundsMax[0] - boundsMin[0],
                                           boundsMax[1] - boundsMin[1],
                                           boundsMax[2] - boundsMin[2]) / 2;
      const double radius = std::hypot(center[0] + objectTrans_[0], center[1] + objectTrans_[1],
                                       center[2] + objectTrans_[2]) + bboxRadius;
      distance_ = radius / std::sin(Radians(kFovDegrees / 2));
    }
  }
  if (!(distance_ > 0)) distance_ = kDefaultDistance;  // a zero distance has no view
  // gluLookAt((0,-d,0) → 0, up z): eye x = x, eye y = z, eye z = -y (then - d).
  const std::array<double, 9> lookAt{1, 0, 0, 0, 0, 1, 0, -1, 0};
  rotation_ = Multiply(lookAt, Multiply(AxisRotation(0, objectRot[0]),
                                        Multiply(AxisRotation(1, objectRot[1]),
                                                 AxisRotation(2, objectRot[2]))));
  tanHalfFov_ = std::tan(Radians(kFovDegrees / 2));
  aspect_ = static_cast<double>(width) / height;
  nearDepth_ = 0.1 * distance_;  // OpenSCAD's perspective near plane
}

Vec3 View::NormalToEye(const Vec3& n) const {
  const auto& r = rotation_;
  return {r[0] * n[0] + r[1] * n[1] + r[2] * n[2], r[3] * n[0] + r[4] * n[1] + r[5] * n[2],
          r[6] * n[0] + r[7] * n[1] + r[8] * n[2]};
}

Vec3 View::ToEye(const Vec3& p) const {
  Vec3 e = NormalToEye({p[0] + objectTrans_[0], p[1] + objectTrans_[1], p[2] + objectTrans_[2]});
  e[2] -= distance_;
  return e;
}

ScreenPoint View::Project(const Vec3& e) const {
  double ndcX, ndcY, closeness;
  if (orthographic_) {
    const double halfHeight = distance_ * tanHalfFov_;
    ndcX = e[0] / (halfHeight * aspect_);
    ndcY = e[1] / halfHeight;
    closeness = e[2];  // -depth
  } else {
    const double depth = -e[2];
    ndcX = e[0] / (depth * tanHalfFov_ * aspect_);
    ndcY = e[1] / (depth * tanHalfFov_);
    closeness = 1.0 / depth;
  }
  return {(ndcX + 1) * 0.5 * width_, (1 - ndcY) * 0.5 * height_, closeness};
}

}  // namespace bspcsg::backend
