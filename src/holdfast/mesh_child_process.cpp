// The child process every OpenMesh read runs in (mesh_om.cpp).
#include "holdfast/errors.h"
#include "holdfast/mesh_formats.h"
#include "holdfast/text_parsing.h"

#include <fcntl.h>
#include <signal.h>
#include <sys/resource.h>
#include <sys/syscall.h>
#include <sys/time.h>
#include <sys/wait.h>
#include <unistd.h>

#include <array>
#include <cerrno>
#include <cmath>
#include <cstdint>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <stdexcept>

namespace holdfast::mesh_formats {
namespace {

// OpenMesh's readers trust their input: on malformed files they fail assertions (Debian builds
// keep them), or loop for billions of iterations on counts the file cannot hold. So every
// OpenMesh read runs in a child process, with limits on its time (half a second plus one per
// 20 MB of file) and its memory (4 GB more than the parent has mapped), and sends the mesh back
// through a pipe; a child that dies, overruns or sends more than the file could hold is a
// refusal. The child does only this: it has its own copy of OpenMesh's global streams and state.
void write_all(int fd, const std::string& bytes) {
  std::size_t done = 0;
  while (done < bytes.size()) {
    const ssize_t wrote = ::write(fd, bytes.data() + done, bytes.size() - done);
    if (wrote < 0 && errno == EINTR) continue;
    if (wrote <= 0) return;
    done += static_cast<std::size_t>(wrote);
  }
}

template <typename T>
void append(std::string& bytes, const T& value) {
  bytes.append(reinterpret_cast<const char*>(&value), sizeof value);
}

std::string serialize(const RawMesh& mesh) {
  std::string bytes;
  append(bytes, static_cast<std::uint64_t>(mesh.vertices.size()));
  for (const auto& v : mesh.vertices) append(bytes, std::array<double, 3>{v.x(), v.y(), v.z()});
  append(bytes, static_cast<std::uint64_t>(mesh.triangles.size()));
  for (const auto& t : mesh.triangles) append(bytes, t);
  return bytes;
}

RawMesh deserialize(const std::string& bytes, const std::string& path) {
  std::size_t at = 0;
  auto take = [&](void* out, std::size_t size) {
    if (bytes.size() - at < size) throw InputError(path, 0, "OpenMesh's reader sent back an incomplete mesh");
    std::memcpy(out, bytes.data() + at, size);
    at += size;
  };
  RawMesh mesh;
  std::uint64_t count = 0;
  take(&count, sizeof count);
  if (count > (bytes.size() - at) / 24) throw InputError(path, 0, "OpenMesh's reader sent back an incomplete mesh");
  mesh.vertices.resize(count);
  for (auto& v : mesh.vertices) {
    std::array<double, 3> p;
    take(p.data(), sizeof p);
    v = {p[0], p[1], p[2]};
  }
  take(&count, sizeof count);
  if (count != (bytes.size() - at) / 12 || (bytes.size() - at) % 12 != 0) {
    throw InputError(path, 0, "OpenMesh's reader sent back an incomplete mesh");
  }
  mesh.triangles.resize(count);
  for (auto& t : mesh.triangles) take(t.data(), sizeof t);
  mesh.triangle_lines.assign(count, 0);
  return mesh;
}

// rt_sigaction's kernel argument (the same layout on x86-64 and AArch64).
struct KernelSigaction {
  void (*handler)(int);
  unsigned long flags;
  void (*restorer)();
  unsigned long mask;
};

void reset_signal_to_default(int signal_number) {
  KernelSigaction action{SIG_DFL, 0, nullptr, 0};
  ::syscall(SYS_rt_sigaction, signal_number, &action, nullptr, sizeof action.mask);
}

// The bytes of address space the process has mapped (with a sanitizer, its shadow too).
std::uint64_t mapped_bytes() {
  std::ifstream statm("/proc/self/statm");
  std::uint64_t pages = 0;
  statm >> pages;
  return pages * static_cast<std::uint64_t>(::sysconf(_SC_PAGESIZE));
}

}  // namespace

RawMesh read_in_child_process(const std::string& path, const std::function<RawMesh()>& read) {
  std::error_code ignored;
  const std::uintmax_t size = std::filesystem::file_size(path, ignored);
  const std::uintmax_t file_bytes = size == static_cast<std::uintmax_t>(-1) ? 0 : size;
  // Processor time, not wall time: a reader running away burns it, while a loaded machine (or a
  // sanitizer build) only slows a good read down.
  const double seconds = 0.5 + static_cast<double>(file_bytes) / 20e6;
  const double wall_seconds = 20 * seconds;
  const std::uint64_t memory = mapped_bytes() + (4ull << 30);
  // A mesh as sent back takes 24 bytes per vertex and 12 per triangle: no format stores one in
  // fewer than a few bytes, so anything beyond this is a reader running away.
  const std::uintmax_t most = 64 * file_bytes + (1u << 20);

  int fds[2];
  if (::pipe(fds) != 0) throw std::runtime_error("cannot create a pipe to read " + path);
  const pid_t pid = ::fork();
  if (pid < 0) {
    ::close(fds[0]);
    ::close(fds[1]);
    throw std::runtime_error("cannot start a process to read " + path);
  }
  if (pid == 0) {
    ::close(fds[0]);
    const int null = ::open("/dev/null", O_WRONLY);
    if (null >= 0) {
      ::dup2(null, STDOUT_FILENO);
      ::dup2(null, STDERR_FILENO);
    }
    // The parent's handlers (a fuzzer's, a sanitizer's, holdfast's own) are not the child's: a
    // failure in OpenMesh must end the child, nothing else. Sanitizer runtimes intercept
    // signal() and sigaction() and keep their own handlers, so the system call is made directly.
    for (int signal_number : {SIGABRT, SIGSEGV, SIGBUS, SIGFPE, SIGILL, SIGPROF, SIGALRM, SIGINT, SIGTERM, SIGPIPE}) {
      reset_signal_to_default(signal_number);
    }
    const rlimit address_space{memory, memory};
    ::setrlimit(RLIMIT_AS, &address_space);
    const auto start_timer = [](int which, double limit) {
      itimerval timer{};
      timer.it_value.tv_sec = static_cast<time_t>(limit);
      timer.it_value.tv_usec = static_cast<suseconds_t>((limit - static_cast<double>(timer.it_value.tv_sec)) * 1e6);
      ::setitimer(which, &timer, nullptr);
    };
    start_timer(ITIMER_PROF, seconds);
    start_timer(ITIMER_REAL, wall_seconds);  // a reader that waits rather than computes
    int code = 4;
    std::string payload;
    try {
      payload = serialize(read());
      code = 0;
    } catch (const InputError& error) {
      payload = error.problem();
      code = 3;
    } catch (...) {
    }
    write_all(fds[1], payload);
    ::_exit(code);
  }

  ::close(fds[1]);
  std::string bytes;
  char buffer[1 << 16];
  bool overran = false;
  for (;;) {
    const ssize_t got = ::read(fds[0], buffer, sizeof buffer);
    if (got < 0 && errno == EINTR) continue;
    if (got <= 0) break;
    bytes.append(buffer, static_cast<std::size_t>(got));
    if (bytes.size() > most) {
      overran = true;
      ::kill(pid, SIGKILL);
      break;
    }
  }
  ::close(fds[0]);
  int status = 0;
  while (::waitpid(pid, &status, 0) < 0 && errno == EINTR) {
  }
  if (overran) throw InputError(path, 0, "OpenMesh's reader returned more than the file can hold");
  if (WIFSIGNALED(status)) {
    const int signal_number = WTERMSIG(status);
    throw InputError(path, 0,
                     signal_number == SIGPROF
                         ? "OpenMesh's reader did not finish in " + format_number(std::round(seconds * 10) / 10) +
                               " s of processor time on this file"
                     : signal_number == SIGALRM
                         ? "OpenMesh's reader did not finish in " + format_number(std::round(wall_seconds)) +
                               " s on this file"
                         : "OpenMesh's reader failed on this file (signal " + std::to_string(signal_number) + ")");
  }
  const int code = WIFEXITED(status) ? WEXITSTATUS(status) : 4;
  if (code == 3) throw InputError(path, 0, bytes);
  if (code != 0) throw InputError(path, 0, "OpenMesh could not read this file as a mesh");
  return deserialize(bytes, path);
}

}  // namespace holdfast::mesh_formats
