// eval/stack_guard.h — how much of the evaluation thread's stack is in use. kMaxCallDepth bounds
// the number of nested calls, but one call can itself nest up to kMaxNesting expressions or
// module instantiations deep (f(n) = 1+(1+(...f(n-1)...)) with 900 levels, 9,000 times, needed
// far more than kEvalStackBytes and crashed): every user function and module call also checks
// the stack itself, and the recursion is reported as such before the stack overflows.
#pragma once
#include <cstddef>

namespace bspcsg::eval {

// Stack kept free below the deepest call that may start: room for one call body at the deepest
// nesting the parser allows, and for recursing through a value nested kMaxVectorNesting deep
// (printing, comparing, freeing it), with a sanitizer's larger frames.
inline constexpr size_t kEvalStackReserve = size_t{256} << 20;

// The stack of the calling thread: its top (an address in the thread's first frame) and size.
inline thread_local const char* evalStackTop = nullptr;
inline thread_local size_t evalStackBytes = 0;

// Marks the current frame as the top of a stack of `bytes` bytes, for StackExhausted().
inline void SetEvalStack(size_t bytes) {
  evalStackTop = static_cast<const char*>(__builtin_frame_address(0));
  evalStackBytes = bytes;
}

// True when less than kEvalStackReserve of the stack is left (stacks grow down on every
// platform this builds on). False on a thread without SetEvalStack().
[[gnu::noinline]] inline bool StackExhausted() {
  if (!evalStackTop || evalStackBytes <= kEvalStackReserve) return false;
  const char* here = static_cast<const char*>(__builtin_frame_address(0));
  return size_t(evalStackTop - here) > evalStackBytes - kEvalStackReserve;
}

// Stack in use below the top set by SetEvalStack (0 on a thread without one).
[[gnu::noinline]] inline size_t EvalStackUsed() {
  if (!evalStackTop) return 0;
  return size_t(evalStackTop - static_cast<const char*>(__builtin_frame_address(0)));
}

// The exception that ends an aborted recursion is thrown from at most this much stack:
// AddressSanitizer reports false stack overflows when an exception leaves more than 64 MiB of
// frames (https://github.com/google/sanitizers/issues/189).
inline constexpr size_t kMaxThrowStackBytes = size_t{16} << 20;

}  // namespace bspcsg::eval
