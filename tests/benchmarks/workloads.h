#pragma once
// The benchmarked operations, shared by the Google Benchmark binary (time per op) and the
// instruction-count driver run under callgrind, so both measure exactly the same code on the
// same inputs. Each workload is set up once (loading, allocation allowed) and then stepped; a
// step is one operation on the next of a fixed cycle of pseudo-random inputs.

#include <cstddef>
#include <memory>
#include <string>
#include <vector>

namespace stiffis::bench {

class Workload {
 public:
  virtual ~Workload() = default;
  /// One operation on input number i (cycled); returns a value so it cannot be optimized away.
  virtual double step(std::size_t i) = 0;
};

struct WorkloadInfo {
  std::string item;  ///< what is measured, e.g. "fuzzy: shipped system, 101-point centroid"
  std::string impl;  ///< "stiffis" or the anchor's name ("fuzzylite", "KDL")
  std::string id;    ///< unique, command-line friendly: "fuzzy_shipped_centroid/stiffis"
  std::unique_ptr<Workload> (*make)();  ///< set-up; may allocate
};

/// Every workload, in report order; project items pair with the anchor of the same `item`.
const std::vector<WorkloadInfo>& workloads();

/// Pseudo-random inputs are drawn from this fixed cycle length.
inline constexpr std::size_t kInputCount = 256;

/// Bytes of the footprint figures the report prints (sizeof of the fixed structures).
struct Footprint {
  std::string what;   ///< e.g. "fuzzy System + Workspace"
  std::size_t bytes;  ///< sizeof
};
std::vector<Footprint> footprints();

}  // namespace stiffis::bench
