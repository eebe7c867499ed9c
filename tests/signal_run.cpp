#include "signal_run.h"

#include "test_support.h"

#include <gtest/gtest.h>

#include <fcntl.h>
#include <signal.h>
#include <spawn.h>
#include <sys/wait.h>
#include <unistd.h>

#include <chrono>
#include <fstream>
#include <thread>

extern char** environ;

namespace holdfast::test {
namespace {

// Whether process `pid` has a handler installed for `signal_number` (Linux: /proc/PID/status,
// SigCgt), so that a test sends its signal only once the program is ready for it.
bool catches(pid_t pid, int signal_number) {
  std::ifstream status("/proc/" + std::to_string(pid) + "/status");
  std::string line;
  while (std::getline(status, line)) {
    if (line.rfind("SigCgt:", 0) == 0) {
      const unsigned long long mask = std::stoull(line.substr(7), nullptr, 16);
      return (mask >> (signal_number - 1)) & 1u;
    }
  }
  return false;
}

}  // namespace

Interrupted signal_run(const std::vector<std::string>& args, const std::vector<SignalAt>& signals,
                       const std::function<void()>& after_signals) {
  const std::string dir = temp_dir();
  const std::string out_path = dir + "/out", err_path = dir + "/err";
  posix_spawn_file_actions_t files;
  posix_spawn_file_actions_init(&files);
  posix_spawn_file_actions_addopen(&files, 0, "/dev/null", O_RDONLY, 0);
  posix_spawn_file_actions_addopen(&files, 1, out_path.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
  posix_spawn_file_actions_addopen(&files, 2, err_path.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
  // The child starts with the signals unblocked and at their defaults, whatever the runner set,
  // and leads a process group of its own, so that a signal to the group reaches it alone.
  posix_spawnattr_t attributes;
  posix_spawnattr_init(&attributes);
  sigset_t none, defaults;
  sigemptyset(&none);
  sigemptyset(&defaults);
  sigaddset(&defaults, SIGINT);
  sigaddset(&defaults, SIGTERM);
  posix_spawnattr_setsigmask(&attributes, &none);
  posix_spawnattr_setsigdefault(&attributes, &defaults);
  posix_spawnattr_setpgroup(&attributes, 0);
  posix_spawnattr_setflags(&attributes, POSIX_SPAWN_SETSIGMASK | POSIX_SPAWN_SETSIGDEF | POSIX_SPAWN_SETPGROUP);
  std::vector<std::string> words = {HOLDFAST_CLI};
  words.insert(words.end(), args.begin(), args.end());
  std::vector<char*> argv;
  for (auto& word : words) argv.push_back(word.data());
  argv.push_back(nullptr);
  pid_t pid = -1;
  const int spawned = posix_spawn(&pid, HOLDFAST_CLI, &files, &attributes, argv.data(), environ);
  posix_spawn_file_actions_destroy(&files);
  posix_spawnattr_destroy(&attributes);
  Interrupted result;
  if (spawned != 0) {
    ADD_FAILURE() << "cannot start " << HOLDFAST_CLI;
    return result;
  }
  using clock = std::chrono::steady_clock;
  const auto deadline = clock::now() + std::chrono::seconds(60);
  int raw = 0;
  bool ended = false;
  auto wait_for = [&](clock::time_point until) {
    while (!ended && clock::now() < until) {
      ended = waitpid(pid, &raw, WNOHANG) == pid;
      if (!ended) std::this_thread::sleep_for(std::chrono::milliseconds(2));
    }
  };
  while (!ended && !catches(pid, signals.empty() ? SIGTERM : signals.front().number) && clock::now() < deadline) {
    ended = waitpid(pid, &raw, WNOHANG) == pid;
    if (!ended) std::this_thread::sleep_for(std::chrono::milliseconds(5));
  }
  auto last = clock::now();
  for (const SignalAt& signal : signals) {
    wait_for(clock::now() + std::chrono::duration_cast<clock::duration>(std::chrono::duration<double>(signal.after)));
    if (ended) break;
    kill(signal.group ? -pid : pid, signal.number);
    last = clock::now();
  }
  if (after_signals) after_signals();
  wait_for(deadline);
  if (!ended) {
    kill(pid, SIGKILL);
    waitpid(pid, &raw, 0);
    ADD_FAILURE() << "the program did not stop within 60 s of the signal";
  }
  result.seconds_after_last_signal = std::chrono::duration<double>(clock::now() - last).count();
  result.exited = ended && WIFEXITED(raw);
  result.status = result.exited ? WEXITSTATUS(raw) : -1;
  result.out = holdfast::test::read_text(out_path);
  result.err = holdfast::test::read_text(err_path);
  return result;
}

Interrupted interrupt_run(const std::vector<std::string>& args, int signal_number, double delay) {
  return signal_run(args, {{signal_number, delay}});
}

}  // namespace holdfast::test
