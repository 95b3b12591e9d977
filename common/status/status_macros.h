// Early returns on an error status, as abseil-based projects write them:
//
//   RETURN_IF_ERROR(WriteFile(path, text));
//   ASSIGN_OR_RETURN(const std::string text, ReadFile(path));
//   ASSIGN_OR_RETURN(settings.population, CheckedPopulation(config));
//
// RETURN_IF_ERROR(expr): expr is an absl::Status; a non-OK one is returned
// from the enclosing function. ASSIGN_OR_RETURN(lhs, expr): expr is an
// absl::StatusOr<T>; its error is returned, otherwise its value is moved
// into lhs (a declaration or an existing variable). The enclosing function
// returns absl::Status or any absl::StatusOr<U>. Each expression is
// evaluated exactly once. ASSIGN_OR_RETURN expands to more than one
// statement: do not use it as the body of an unbraced if or for.
//
// Every layer that speaks absl::Status may include this (the simulator,
// common/highway, does not use abseil).
#pragma once

#include <utility>

#include "absl/status/status.h"
#include "absl/status/statusor.h"

#define RETURN_IF_ERROR(expr)                                                           \
  do {                                                                                  \
    if (::absl::Status status_macros_status = (expr); !status_macros_status.ok()) {     \
      return status_macros_status;                                                      \
    }                                                                                   \
  } while (false)

#define ASSIGN_OR_RETURN(lhs, expr) \
  STATUS_MACROS_ASSIGN_OR_RETURN_IMPL(STATUS_MACROS_CONCAT(status_macros_value_, __LINE__), lhs, expr)

#define STATUS_MACROS_ASSIGN_OR_RETURN_IMPL(statusor, lhs, expr) \
  auto statusor = (expr);                                        \
  if (!statusor.ok()) return std::move(statusor).status();       \
  lhs = *std::move(statusor)

#define STATUS_MACROS_CONCAT(a, b) STATUS_MACROS_CONCAT_INNER(a, b)
#define STATUS_MACROS_CONCAT_INNER(a, b) a##b
