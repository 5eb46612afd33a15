// number_text.h — doubles as text for the XML/text writers: the shortest form that reads back
// to the same double (std::to_chars), "0" for -0.
#pragma once
#include <charconv>
#include <string>

namespace bspcsg::backend {

inline void AppendNumber(std::string* out, double v) {
  if (v == 0) v = 0;  // no "-0"
  char buf[32];
  auto r = std::to_chars(buf, buf + sizeof buf, v);
  out->append(buf, r.ptr);
}

// A float (colors) in its own shortest form (0.976, not 0.9760000109672546).
inline void AppendNumber(std::string* out, float v) {
  if (v == 0) v = 0;
  char buf[32];
  auto r = std::to_chars(buf, buf + sizeof buf, v);
  out->append(buf, r.ptr);
}

}  // namespace bspcsg::backend
