// Result of a solve: a value, or the reason no value exists.
#pragma once

#include <string>
#include <utility>
#include <variant>

namespace uam {

/// Why a motion does not exist (the `reason` field of `uam eval`).
enum class Reason {
  kNoRealSolution,  // an eigenvalue lies on the branch cut (or at the branch point)
  kDegeneratePose,  // collinear (2D) or coplanar (3D) vertices, or a non-invertible frame
  kInvalidInput,    // malformed or non-finite input
  kIllConditioned,  // no evaluation path reproduces the poses within their conditioning
};

/// The wire name of a reason, as `uam eval` prints it.
const char* reason_name(Reason r);

struct Failure {
  Reason reason;
  std::string message;  // says, in words, what is wrong (which eigenvalue, which cut)
};

/// Either a T or a Failure. A small stand-in for C++23 std::expected.
template <class T>
class Result {
 public:
  // (T by reference: a Motion is a few KB, and moving it twice per solve showed in profiles.)
  Result(T&& value) : v_(std::in_place_index<0>, std::move(value)) {}  // NOLINT: implicit
  Result(const T& value) : v_(std::in_place_index<0>, value) {}        // NOLINT: implicit
  Result(Failure failure) : v_(std::move(failure)) {}                  // NOLINT: implicit by design

  bool ok() const { return v_.index() == 0; }
  explicit operator bool() const { return ok(); }
  const T& value() const { return std::get<0>(v_); }
  T& value() { return std::get<0>(v_); }
  const T& operator*() const { return value(); }
  const T* operator->() const { return &value(); }
  const Failure& failure() const { return std::get<1>(v_); }

 private:
  std::variant<T, Failure> v_;
};

}  // namespace uam
