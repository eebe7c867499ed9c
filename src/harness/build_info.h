// What an experiment header records about the program and the machine (OMPL's Benchmark log
// records the same): version, commit, compiler and build type, fixed when holdfast was built;
// host, CPU model, core count and the date, read when a sweep runs.
#pragma once

#include <nlohmann/json.hpp>

#include <string>

namespace holdfast::harness {

struct BuildInfo {
  std::string version;     // holdfast's, from CMake's project()
  std::string git_commit;  // `git rev-parse HEAD` when CMake configured; "unknown" outside a checkout
  std::string compiler;    // "GNU 12.2.0"
  std::string build_type;  // "Release"
};
const BuildInfo& build_info();

struct MachineInfo {
  std::string host;       // gethostname()
  std::string cpu_model;  // /proc/cpuinfo's first "model name"; "unknown" when there is none
  int cores = 0;          // hardware threads
};
MachineInfo machine_info();

// The current UTC time as ISO 8601: "2024-05-01T12:34:56Z".
std::string utc_now();

// {version, git_commit, compiler, build_type, host, cpu_model, cores}.
nlohmann::json build_and_machine_json();

}  // namespace holdfast::harness
