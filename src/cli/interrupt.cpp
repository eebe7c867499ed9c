#include "interrupt.h"

#include <csignal>

#include <signal.h>  // sigaction (POSIX)

namespace holdfast::cli {
namespace {

// Set from the signal handler: lock-free atomics are the only state it may touch.
std::atomic<bool> interrupted_flag{false};
std::atomic<int> interrupt_signal{0};
static_assert(std::atomic<bool>::is_always_lock_free && std::atomic<int>::is_always_lock_free);
extern "C" void on_interrupt(int signal_number) {
  interrupt_signal.store(signal_number);
  interrupted_flag.store(true);
}

}  // namespace

struct InterruptGuard::Saved {
  struct sigaction interrupt {}, terminate {};
};

InterruptGuard::InterruptGuard() : saved_(new Saved) {
  interrupted_flag.store(false);
  interrupt_signal.store(0);
  struct sigaction action {};
  action.sa_handler = on_interrupt;
  sigemptyset(&action.sa_mask);
  action.sa_flags = SA_RESETHAND;
  sigaction(SIGINT, &action, &saved_->interrupt);
  sigaction(SIGTERM, &action, &saved_->terminate);
}

InterruptGuard::~InterruptGuard() {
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
