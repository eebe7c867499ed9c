#include "serve/job_table.h"

#include "serve/http_error.h"

#include <holdfast/errors.h>

#include <algorithm>
#include <chrono>
#include <new>
#include <vector>

namespace holdfast::serve {

nlohmann::json progress_json(const Progress& progress) {
  return {{"solver", progress.solver},
          {"done", progress.done},
          {"total", progress.total},
          {"fraction", progress.fraction() >= 0.0 ? nlohmann::json(progress.fraction()) : nlohmann::json()},
          {"unit", progress.unit},
          {"best", progress.best ? nlohmann::json(*progress.best) : nlohmann::json()},
          {"best_force_closure", progress.best_force_closure},
          {"evaluations", progress.evaluations},
          {"seconds", progress.seconds},
          {"detail", progress.detail},
          {"line", progress_line(progress)}};
}

JobTable::JobTable(JobLimits limits) : limits_(limits) {}

JobTable::~JobTable() { cancel_all(); }

std::string JobTable::start(JobWork work) {
  std::lock_guard<std::mutex> lock(mutex_);
  if (closing_) throw HttpError(503, "the server is stopping");
  std::size_t running = 0;
  for (const auto& entry : jobs_) running += entry.second->state == "running" ? 1 : 0;
  if (running >= limits_.max_running) {
    throw HttpError(429, "at most " + std::to_string(limits_.max_running) +
                             " searches run at once; wait for one to finish or cancel one (DELETE /api/jobs/ID)");
  }
  prune();
  auto job = std::make_shared<Job>();
  job->order = ++started_;
  const std::string id = std::to_string(job->order);
  jobs_[id] = job;
  // The thread holds the job, not the table's entry: a pruned job's thread may still be ending.
  job->thread = std::thread([this, job, work = std::move(work)]() {
    api::RunCallbacks callbacks;
    callbacks.cancel = &job->cancel;
    callbacks.progress = [this, job](const Progress& progress) {
      std::lock_guard<std::mutex> lock(mutex_);
      job->progress = progress;
      finished_.notify_all();
    };
    nlohmann::json result;
    std::string error, state;
    bool bad_input = false;
    try {
      result = work(callbacks);
      state = job->cancel.load() ? "cancelled" : "done";
    } catch (const InputError& bad) {
      error = bad.what(), state = "failed", bad_input = true;
    } catch (const std::invalid_argument& bad) {
      error = bad.what(), state = "failed", bad_input = true;
    } catch (const std::bad_alloc&) {
      error = "out of memory", state = "failed";
    } catch (const std::exception& bad) {
      error = std::string("internal error: ") + bad.what(), state = "failed";
    } catch (...) {
      error = "internal error", state = "failed";
    }
    std::lock_guard<std::mutex> lock(mutex_);
    job->result = std::move(result);
    job->error = std::move(error);
    job->state = state;
    job->bad_input = bad_input;
    finished_.notify_all();
  });
  return id;
}

void JobTable::prune() {
  std::vector<std::pair<long long, std::string>> finished;
  for (const auto& [id, job] : jobs_) {
    if (job->state != "running") finished.emplace_back(job->order, id);
  }
  std::sort(finished.begin(), finished.end());
  // Room for the job about to start: at most max_kept - 1 finished ones stay.
  const std::size_t excess = finished.size() >= limits_.max_kept ? finished.size() - limits_.max_kept + 1 : 0;
  for (std::size_t i = 0; i < excess; ++i) {
    auto& job = jobs_[finished[i].second];
    // Finished: its thread has set the state and is returning (joining waits no longer than that).
    if (job->thread.joinable()) job->thread.join();
    jobs_.erase(finished[i].second);
  }
}

std::optional<nlohmann::json> JobTable::status(const std::string& id) const {
  std::lock_guard<std::mutex> lock(mutex_);
  const auto it = jobs_.find(id);
  if (it == jobs_.end()) return std::nullopt;
  const Job& job = *it->second;
  return nlohmann::json{{"job", id},
                        {"state", job.state},
                        {"progress", job.progress ? progress_json(*job.progress) : nlohmann::json()},
                        {"result", job.result},
                        {"error", job.error.empty() ? nlohmann::json() : nlohmann::json(job.error)}};
}

bool JobTable::cancel(const std::string& id) {
  std::lock_guard<std::mutex> lock(mutex_);
  const auto it = jobs_.find(id);
  if (it == jobs_.end()) return false;
  if (it->second->state == "running") it->second->cancel = true;
  return true;
}

bool JobTable::wait(const std::string& id, double seconds) const {
  std::unique_lock<std::mutex> lock(mutex_);
  const auto it = jobs_.find(id);
  if (it == jobs_.end()) return false;
  const auto job = it->second;
  return finished_.wait_for(lock, std::chrono::duration<double>(seconds), [&job] { return job->state != "running"; });
}

void JobTable::wait_started(const std::string& id, double seconds) const {
  std::unique_lock<std::mutex> lock(mutex_);
  const auto it = jobs_.find(id);
  if (it == jobs_.end()) return;
  const auto job = it->second;
  finished_.wait_for(lock, std::chrono::duration<double>(seconds),
                     [&job] { return job->state != "running" || job->progress.has_value(); });
}

std::optional<std::string> JobTable::input_failure(const std::string& id) const {
  std::lock_guard<std::mutex> lock(mutex_);
  const auto it = jobs_.find(id);
  if (it == jobs_.end() || it->second->state != "failed" || !it->second->bad_input) return std::nullopt;
  return it->second->error;
}

void JobTable::forget(const std::string& id) {
  std::lock_guard<std::mutex> lock(mutex_);
  const auto it = jobs_.find(id);
  if (it == jobs_.end() || it->second->state == "running") return;
  if (it->second->thread.joinable()) it->second->thread.join();
  jobs_.erase(it);
}

void JobTable::cancel_all() {
  std::map<std::string, std::shared_ptr<Job>> jobs;
  {
    std::lock_guard<std::mutex> lock(mutex_);
    closing_ = true;
    for (auto& entry : jobs_) entry.second->cancel = true;
    jobs = jobs_;
  }
  for (auto& entry : jobs) {
    if (entry.second->thread.joinable()) entry.second->thread.join();
  }
}

}  // namespace holdfast::serve
