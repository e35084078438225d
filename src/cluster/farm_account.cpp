#include "cluster/farm_account.h"

#include <fmt/format.h>

namespace snakebot::cluster {

std::string FarmAccount::line(int ranks, int slots) const {
  const auto per = [](double total, std::int64_t count) {
    return count > 0 ? total / static_cast<double>(count) : 0.0;
  };
  return fmt::format(
      "farm: {} ranks, {} trial slots: {} jobs ({} on other ranks), {:.0f} bytes out / {:.0f} back per remote job, "
      "{:.0f} us per remote job beyond its trial ({:.0f} of them on its rank), slots busy {:.1f}% of the batches' "
      "time",
      ranks, slots, jobs, remote_jobs, per(static_cast<double>(bytes_out), remote_jobs),
      per(static_cast<double>(bytes_back), remote_jobs), 1e6 * per(remote_turnaround - remote_run, remote_jobs),
      1e6 * per(remote_on_rank - remote_run, remote_jobs),
      slot_seconds > 0 ? 100.0 * trial_seconds / slot_seconds : 0.0);
}

}  // namespace snakebot::cluster
