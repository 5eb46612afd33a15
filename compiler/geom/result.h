// geom/result.h — the value-or-error type every fallible geometry function returns.
// Errors are plain messages for the caller's diagnostics path (the caller adds file:line:col).
#pragma once
#include <string>
#include <utility>

namespace bspcsg::geom {

template <class T>
struct Result {
  T value{};
  std::string error;  // empty: success
  bool Ok() const { return error.empty(); }
  static Result Fail(std::string message) {
    Result r;
    r.error = std::move(message);
    return r;
  }
};

template <class T>
Result<T> Success(T value) {
  Result<T> r;
  r.value = std::move(value);
  return r;
}

}  // namespace bspcsg::geom
