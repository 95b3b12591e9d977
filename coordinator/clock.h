// The clock of the coordinator's scheduling (batch deadlines, worker
// backoffs, straggler estimates) and its conversions to and from seconds,
// the unit of options, statistics and log lines.
#pragma once

#include <chrono>

namespace neuroaction::coordinator {

// Monotonic: deadlines and rates must not jump with the wall clock.
using Clock = std::chrono::steady_clock;

inline double Seconds(Clock::duration duration) { return std::chrono::duration<double>(duration).count(); }

inline Clock::duration FromSeconds(double seconds) {
  return std::chrono::duration_cast<Clock::duration>(std::chrono::duration<double>(seconds));
}

}  // namespace neuroaction::coordinator
