// The flags that choose where a run's candidates are evaluated, defined once
// for neuroaction-coordinator and `neuroaction experiment`: --local-workers,
// --workers, --worker-timeout, --batch-timeout, --dns-refresh (with the
// security flags of common/service/security_flags.h for the channels to
// workers).
#pragma once

#include "absl/status/statusor.h"
#include "common/service/transport_security.h"
#include "coordinator/run_evaluator.h"

namespace neuroaction::coordinator {

// The flags checked, before any run directory is touched: InvalidArgument
// naming the flag for a value out of range, --local-workers with --workers,
// a malformed --workers entry, or --workers registered when the process does
// not `listen` (where workers would register).
absl::StatusOr<EvaluationChoice> EvaluationChoiceFromFlags(const service::TransportSecurity& security, bool listen);

}  // namespace neuroaction::coordinator
