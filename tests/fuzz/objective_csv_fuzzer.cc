// Fuzz target: the CSV file `neuroaction hv` reads (f1..fM columns), then,
// for small tables, the exact hypervolume the command prints, with the
// reference point just beyond every column's largest value.
#include <cmath>
#include <cstddef>
#include <cstdint>

#include "absl/strings/string_view.h"
#include "common/metrics/hypervolume.h"
#include "common/metrics/objective_csv.h"

namespace {

// Exact hypervolume is exponential in the objective count; the reader is
// the target, the hypervolume only sees tables it finishes in microseconds.
constexpr int kMaxHypervolumeRows = 64;
constexpr int kMaxHypervolumeObjectives = 5;

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  using namespace neuroaction;
  const absl::string_view text(reinterpret_cast<const char*>(data), size);
  absl::StatusOr<metrics::PointSet> points = metrics::ParseObjectiveCsv(text, "front.csv");
  if (!points.ok() || points->rows() > kMaxHypervolumeRows || points->cols() > kMaxHypervolumeObjectives) return 0;
  Eigen::VectorXd reference = points->colwise().maxCoeff().transpose();
  for (Eigen::Index k = 0; k < reference.size(); ++k) reference[k] = std::nextafter(reference[k], INFINITY);
  (void)metrics::Hypervolume(*points, reference);
  return 0;
}
