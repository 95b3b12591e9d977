// A value or an error message. The random layer may depend on the standard
// library only (the simulator links it), so it cannot return absl::StatusOr;
// the simulator (common/highway) uses it for the same reason, and callers at
// module boundaries (scenario, problem, render, baseline) convert the message
// into an absl::Status.
#pragma once

#include <cstdio>
#include <cstdlib>
#include <string>
#include <utility>
#include <variant>

namespace neuroaction::random {

template <typename T>
class Result {
 public:
  // Implicit, so that functions can `return value;`.
  Result(T value) : content_(std::move(value)) {}  // NOLINT(google-explicit-constructor)

  static Result Error(std::string message) { return Result(ErrorTag{std::move(message)}); }

  bool ok() const { return std::holds_alternative<T>(content_); }

  // Precondition: ok(). Reading the value of an error is a programming error;
  // it aborts with the message instead of returning garbage.
  const T& value() const& {
    CheckOk();
    return std::get<T>(content_);
  }
  T& value() & {
    CheckOk();
    return std::get<T>(content_);
  }
  T&& value() && {
    CheckOk();
    return std::get<T>(std::move(content_));
  }

  // Empty when ok().
  const std::string& error() const {
    static const std::string kNoError;
    return ok() ? kNoError : std::get<ErrorTag>(content_).message;
  }

 private:
  struct ErrorTag {
    std::string message;
  };
  explicit Result(ErrorTag error) : content_(std::move(error)) {}

  void CheckOk() const {
    if (!ok()) {
      std::fprintf(stderr, "neuroaction::random::Result::value() on error: %s\n", error().c_str());
      std::abort();
    }
  }

  std::variant<T, ErrorTag> content_;
};

// Success without a value, or an error message: Result<void>{} is success.
template <>
class Result<void> {
 public:
  Result() = default;

  static Result Error(std::string message) {
    Result result;
    result.error_ = std::move(message);
    result.ok_ = false;
    return result;
  }

  bool ok() const { return ok_; }
  // Empty when ok().
  const std::string& error() const { return error_; }

 private:
  bool ok_ = true;
  std::string error_;
};

}  // namespace neuroaction::random
