// Searches run as jobs, each on its own thread, so that a request returns at once with the job's
// id and the page polls for progress. Jobs are bounded: at most `max_running` at once (the next
// is refused, 429) and at most `max_kept` finished ones remembered (the oldest finished are
// dropped). Cancelling sets the job's flag: the solver stops at its next step and keeps its best
// set so far (state "cancelled", with that result).
#pragma once

#include <api/requests.h>
#include <holdfast/progress.h>

#include <nlohmann/json.hpp>

#include <atomic>
#include <condition_variable>
#include <functional>
#include <map>
#include <memory>
#include <mutex>
#include <optional>
#include <string>
#include <thread>

namespace holdfast::serve {

struct JobLimits {
  std::size_t max_running = 4;
  std::size_t max_kept = 64;
};

// The work of a job: returns the result object, throws for a failure.
using JobWork = std::function<nlohmann::json(const api::RunCallbacks&)>;

class JobTable {
 public:
  explicit JobTable(JobLimits limits = {});
  ~JobTable();  // cancels every job and waits for them
  JobTable(const JobTable&) = delete;
  JobTable& operator=(const JobTable&) = delete;

  // Starts `work` and returns its id. Throws HttpError 429 when `max_running` jobs are running.
  std::string start(JobWork work);

  // {"job", "state": running|done|cancelled|failed, "progress": {...} or null, "result", "error"};
  // empty for an unknown id.
  std::optional<nlohmann::json> status(const std::string& id) const;

  // Asks the job to stop; false for an unknown id. A finished job stays as it was.
  bool cancel(const std::string& id);

  // Cancels every job and waits until each has stopped.
  void cancel_all();

  // Waits until job `id` is no longer running (for tests); false for an unknown id or when
  // `seconds` passed first.
  bool wait(const std::string& id, double seconds) const;

  // Waits until job `id` reports progress or finishes, at most `seconds`.
  void wait_started(const std::string& id, double seconds) const;

  // The message of a job that failed on bad input (a setting refused), or empty.
  std::optional<std::string> input_failure(const std::string& id) const;

  // Drops a finished job.
  void forget(const std::string& id);

  const JobLimits& limits() const { return limits_; }

 private:
  struct Job {
    std::atomic<bool> cancel{false};
    std::string state = "running";
    std::optional<Progress> progress;
    nlohmann::json result;
    std::string error;
    bool bad_input = false;  // failed with std::invalid_argument or InputError
    std::thread thread;
    long long order = 0;  // start order, for pruning the oldest
  };
  void prune();  // with mutex_ held

  JobLimits limits_;
  mutable std::mutex mutex_;
  mutable std::condition_variable finished_;
  std::map<std::string, std::shared_ptr<Job>> jobs_;
  long long started_ = 0;
  bool closing_ = false;
};

// The progress event as the page reads it.
nlohmann::json progress_json(const Progress& progress);

}  // namespace holdfast::serve
