#include "interrupt.h"

#include <chrono>
#include <condition_variable>
#include <csignal>
#include <mutex>
#include <optional>
#include <thread>

#include <signal.h>  // sigaction (POSIX)
#include <unistd.h>  // write, _exit

namespace holdfast::cli {
namespace {

// Set from the signal handler: lock-free atomics are the only state it may touch.
std::atomic<bool> interrupted_flag{false};
std::atomic<int> interrupt_signal{0};
std::atomic<int> signal_count{0};
static_assert(std::atomic<bool>::is_always_lock_free && std::atomic<int>::is_always_lock_free);

// The forced end, from the handler or the watchdog: write(2) and _exit(2) are async-signal-safe.
// _exit runs no destructors and flushes no stdio buffer: what was not yet written stays unwritten,
// and an output file being written stays a temporary file, never renamed into place.
[[noreturn]] void force_end(const char* line, std::size_t length) {
  const ssize_t ignored = ::write(2, line, length);
  (void)ignored;
  ::_exit(kForcedExitStatus);
}

template <std::size_t N>
[[noreturn]] void force_end(const char (&line)[N]) {
  force_end(line, N - 1);
}

extern "C" void on_interrupt(int signal_number) {
  // The first signal names the interruption (its exit status); later ones only count.
  int none = 0;
  interrupt_signal.compare_exchange_strong(none, signal_number);
  interrupted_flag.store(true);
  if (signal_count.fetch_add(1) + 1 >= 3) {
    force_end("holdfast: forced end: a third signal came before the interrupted command could stop; nothing more "
              "is written\n");
  }
}

}  // namespace

struct InterruptGuard::Saved {
  struct sigaction interrupt {}, terminate {};
  // The watchdog: wakes every 50 ms (a signal handler cannot notify a condition variable) and,
  // once a second signal came, ends the program when the grace period is over.
  std::mutex mutex;
  std::condition_variable stop_requested;
  bool stopping = false;
  std::thread watchdog;
};

namespace {

void watch(std::mutex& mutex, std::condition_variable& stop_requested, const bool& stopping) {
  using clock = std::chrono::steady_clock;
  std::optional<clock::time_point> deadline;
  std::unique_lock<std::mutex> lock(mutex);
  while (!stop_requested.wait_for(lock, std::chrono::milliseconds(50), [&] { return stopping; })) {
    if (signal_count.load() < 2) continue;
    if (!deadline) {
      deadline = clock::now() + std::chrono::duration_cast<clock::duration>(std::chrono::duration<double>(kGraceSeconds));
    } else if (clock::now() >= *deadline) {
      static_assert(kGraceSeconds == 5.0, "the line below names the grace period");
      force_end("holdfast: forced end: the interrupted command did not stop within 5 s of the second signal; "
                "nothing more is written\n");
    }
  }
}

}  // namespace

InterruptGuard::InterruptGuard() : saved_(new Saved) {
  interrupted_flag.store(false);
  interrupt_signal.store(0);
  signal_count.store(0);
  struct sigaction action {};
  action.sa_handler = on_interrupt;
  sigemptyset(&action.sa_mask);
  // Not SA_RESETHAND: a second signal must not kill the program while it writes the result.
  // SA_RESTART: a read or write under way when a signal comes goes on, rather than failing with
  // EINTR and passing for the end of a file, or a failed write of the result.
  action.sa_flags = SA_RESTART;
  sigaction(SIGINT, &action, &saved_->interrupt);
  sigaction(SIGTERM, &action, &saved_->terminate);
  saved_->watchdog = std::thread(watch, std::ref(saved_->mutex), std::ref(saved_->stop_requested),
                                 std::cref(saved_->stopping));
}

InterruptGuard::~InterruptGuard() {
  {
    std::lock_guard<std::mutex> lock(saved_->mutex);
    saved_->stopping = true;
  }
  saved_->stop_requested.notify_all();
  saved_->watchdog.join();
  sigaction(SIGINT, &saved_->interrupt, nullptr);
  sigaction(SIGTERM, &saved_->terminate, nullptr);
  delete saved_;
}

const std::atomic<bool>* InterruptGuard::flag() { return &interrupted_flag; }
bool InterruptGuard::interrupted() { return interrupted_flag.load(); }

int InterruptGuard::exit_status() {
  const int signal_number = interrupt_signal.load();
  return signal_number == 0 ? 0 : 128 + signal_number;
}

std::string InterruptGuard::signal_name() {
  switch (interrupt_signal.load()) {
    case 0: return "";
    case SIGTERM: return "SIGTERM";
    case SIGINT: return "SIGINT";
    default: return "signal " + std::to_string(interrupt_signal.load());
  }
}

}  // namespace holdfast::cli
