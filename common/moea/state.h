// Conversions between Eigen values and the generic AlgorithmState proto,
// with errors that name the missing or malformed entry. Shared by every
// algorithm's SaveState / RestoreState.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include "Eigen/Core"
#include "absl/status/status.h"
#include "absl/status/statusor.h"
#include "absl/strings/string_view.h"
#include "proto/moea_state.pb.h"

namespace neuroaction::moea {

void ToProto(const Eigen::MatrixXd& matrix, neuroaction::proto::RealMatrix* out);
absl::StatusOr<Eigen::MatrixXd> FromProto(const neuroaction::proto::RealMatrix& matrix);

void PutMatrix(neuroaction::proto::AlgorithmState& state, absl::string_view name, const Eigen::MatrixXd& matrix);
void PutVector(neuroaction::proto::AlgorithmState& state, absl::string_view name, const Eigen::VectorXd& vector);
void PutIntegers(neuroaction::proto::AlgorithmState& state, absl::string_view name,
                 const std::vector<int>& values);

absl::StatusOr<Eigen::MatrixXd> GetMatrix(const neuroaction::proto::AlgorithmState& state, absl::string_view name);
absl::StatusOr<Eigen::VectorXd> GetVector(const neuroaction::proto::AlgorithmState& state, absl::string_view name);
absl::StatusOr<std::vector<int>> GetIntegers(const neuroaction::proto::AlgorithmState& state,
                                             absl::string_view name);
absl::StatusOr<int64_t> GetInteger(const neuroaction::proto::AlgorithmState& state, absl::string_view name);

// OK when state.algorithm() == expected.
absl::Status CheckAlgorithmName(const neuroaction::proto::AlgorithmState& state, absl::string_view expected);

}  // namespace neuroaction::moea
