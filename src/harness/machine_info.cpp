#include "harness/build_info.h"

#include <unistd.h>

#include <ctime>
#include <fstream>
#include <thread>

namespace holdfast::harness {

MachineInfo machine_info() {
  MachineInfo info;
  char host[256] = {};
  info.host = ::gethostname(host, sizeof host - 1) == 0 ? host : "unknown";
  info.cpu_model = "unknown";
  std::ifstream cpuinfo("/proc/cpuinfo");
  std::string line;
  while (std::getline(cpuinfo, line)) {
    if (line.rfind("model name", 0) != 0) continue;
    const auto colon = line.find(':');
    if (colon != std::string::npos && colon + 2 <= line.size()) info.cpu_model = line.substr(colon + 2);
    break;
  }
  info.cores = static_cast<int>(std::thread::hardware_concurrency());
  return info;
}

std::string utc_now() {
  const std::time_t now = std::time(nullptr);
  std::tm parts{};
  ::gmtime_r(&now, &parts);
  char text[32];
  std::strftime(text, sizeof text, "%Y-%m-%dT%H:%M:%SZ", &parts);
  return text;
}

nlohmann::json build_and_machine_json() {
  const BuildInfo& build = build_info();
  const MachineInfo machine = machine_info();
  return {{"version", build.version},        {"git_commit", build.git_commit}, {"compiler", build.compiler},
          {"build_type", build.build_type},  {"host", machine.host},           {"cpu_model", machine.cpu_model},
          {"cores", machine.cores}};
}

}  // namespace holdfast::harness
