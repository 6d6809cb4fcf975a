#pragma once
// Documented limits on what the tools and nodes read (README, "Limits and exit codes"): every
// reader checks sizes against these before it allocates, so hostile or broken input ends in an
// InputError naming the field, never in a crash, a hang or a bare std::bad_alloc.

#include <cstdint>
#include <string>

namespace dtpp {

namespace limits {
inline constexpr std::uintmax_t kScenarioFileBytes = 16u << 20;  ///< scenario YAML
inline constexpr std::uintmax_t kInstanceFileBytes = 64u << 20;  ///< allocation instance JSON
inline constexpr std::uintmax_t kTraceFileBytes = 256u << 20;    ///< dtpp_run trace JSONL
inline constexpr int kJsonDepth = 64;                ///< nesting of JSON arrays and objects
inline constexpr std::int64_t kGridCells = 1 << 20;  ///< width * height of a scenario grid
inline constexpr int kTime = 1000000;                ///< largest t0, tf (steps)
inline constexpr int kTaskHorizon = 10000;           ///< largest tf - t0 (steps)
inline constexpr int kAllocationAgents = 100000;     ///< agents of an allocation instance
inline constexpr int kAllocationTasks = 100000;      ///< tasks of an allocation instance
inline constexpr int kRewardLength = 1000;           ///< entries of a reward vector r_0..r_n
}  // namespace limits

/// The whole content of `path`, reading at most `max_bytes` (works for pipes and devices such as
/// /dev/zero, whose size is unknown in advance). Throws InputError(path, "(file)", ...) when the
/// file cannot be opened or read, or is larger than `max_bytes` ("... is larger than the limit of
/// N MiB for WHAT").
std::string readInputFile(const std::string& path, std::uintmax_t max_bytes,
                          const std::string& what);

}  // namespace dtpp
