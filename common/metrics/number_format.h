// Numbers as text, in the shortest form that reads back as the same double
// (std::to_chars), e.g. "1.1" rather than "1.10000" or "1.1000000000000001":
// error messages, the CSV and the numbers the neuroaction tool prints.
#pragma once

#include <string>

#include "Eigen/Core"

namespace neuroaction::metrics {

std::string FormatNumber(double value);

// "(1.1, 2, 3)"
std::string FormatVector(const Eigen::Ref<const Eigen::VectorXd>& values);

}  // namespace neuroaction::metrics
