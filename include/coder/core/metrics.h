#pragma once

#include <cstdint>
#include <map>
#include <string>

namespace coder {
namespace core {

/// Named scalars an update or an episode reports for the caller to log.
using Metrics = std::map<std::string, double>;

/// The value of `key` in `metrics`, or NaN when the metrics lack it (a
/// phase that does not measure it, or an update that did not report it).
double metric(const Metrics& metrics, const char* key);

/// The columns of train.csv, which the learner node and coder_experiment both
/// write, one row per few SAC updates: the update count, those updates'
/// metrics, the seconds since the run started, and columns added later at
/// the end (CsvLog gives an older log "nan" in them).
constexpr const char* kTrainLogColumns =
    "updates,critic_loss,actor_loss,alpha,entropy,mean_q,bc_loss,elapsed,policy_entropy,"
    "max_target,actor_bc_share";

/// One train.csv row, newline included: each of kTrainLogColumns in its
/// order, `updates` and `elapsed` [s] from the arguments, every other column
/// the metric of that name (nan where `metrics` lacks it).
std::string trainLogRow(std::int64_t updates, const Metrics& metrics, double elapsed);

}  // namespace core
}  // namespace coder
