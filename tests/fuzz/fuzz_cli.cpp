// The command line in-process: each line of the input is one argument of `holdfast`, run by
// holdfast::cli::run with string streams, in a scratch folder holding files that arguments can
// name: a few datasets (square.xy, cube.off, ...), every file of tests/bad-input/files and
// contacts-2d.csv, contacts-3d.csv, candidates.txt, open-tetrahedron.off.
//
// Checked: the exit status is 0 or 2 (bad usage or input), or 1 where the README documents it as
// an answer (the LP check disagrees: check, --verify; rows moved: sweep --check; no m reaches the
// target: recommend) and nothing says "internal error" or "out of memory"; with 2, nothing on
// standard output and exactly one line on standard error; with 0 and --json, standard output is
// one JSON value.
//
// Kept out, so that a slow but legitimate run is not taken for a hang: arguments naming files
// outside the scratch folder (a '/' anywhere: the fuzzer must not read or write elsewhere),
// refinements above 3 levels, cones above 64 edges, more than 16 points or element ids; a
// search without --time-limit gets --time-limit 1, and one above 2 seconds is skipped.
#include "fuzz_support.h"

#include "app.h"

#include <nlohmann/json.hpp>

#include <fcntl.h>
#include <unistd.h>

#include <algorithm>
#include <cstdlib>
#include <filesystem>
#include <set>
#include <sstream>
#include <string>
#include <vector>

namespace fs = std::filesystem;

namespace {

const std::vector<std::string> kDatasets = {"square.xy",       "triangle.xy",    "lshape.xy",    "cube.off",
                                            "tetrahedron.off", "octahedron.off", "pawn-312.off", "pawn-1248.off"};

// The scratch folder with its fixed files (some datasets, every bad-input file and a few more);
// returns their names.
const std::set<std::string>& fixtures() {
  static const std::set<std::string> names = [] {
    const std::string dir = holdfast::fuzz::scratch_dir();
    std::set<std::string> made;
    for (const auto& name : kDatasets) {
      fs::copy_file(std::string(HOLDFAST_DATASETS_DIR) + "/" + name, dir + "/" + name);
      made.insert(name);
    }
    for (const auto& entry : fs::directory_iterator(HOLDFAST_BAD_INPUT_DIR "/files")) {
      fs::copy_file(entry.path(), dir + "/" + entry.path().filename().string());
      made.insert(entry.path().filename().string());
    }
    const std::vector<std::pair<std::string, std::string>> files = {
        {"contacts-2d.csv", "x,y,nx,ny\n0.5,0,0,1\n1,0.5,-1,0\n0.5,1,0,-1\n0,0.5,1,0\n"},
        {"contacts-3d.csv", "1,0,0,-1,0,0\n-1,0,0,1,0,0\n0,1,0,0,-1,0\n0,-1,0,0,1,0\n0,0,1,0,0,-1\n0,0,-1,0,0,1\n"},
        {"candidates.txt", "# ids\n0 1\n2,3\n"},
        {"open-tetrahedron.off", "OFF\n4 3 0\n1 1 1\n1 -1 -1\n-1 1 -1\n-1 -1 1\n3 0 1 2\n3 0 3 1\n3 0 2 3\n"},
    };
    for (const auto& [name, text] : files) {
      std::ofstream(dir + "/" + name) << text;
      made.insert(name);
    }
    return made;
  }();
  return names;
}

// The value of `flag` given as "FLAG VALUE" or "FLAG=VALUE", when present.
std::vector<std::string> values_of(const std::vector<std::string>& args, const std::string& flag) {
  std::vector<std::string> values;
  for (std::size_t i = 0; i < args.size(); ++i) {
    if (args[i] == flag && i + 1 < args.size()) values.push_back(args[i + 1]);
    if (args[i].rfind(flag + "=", 0) == 0) values.push_back(args[i].substr(flag.size() + 1));
  }
  return values;
}

bool any_above(const std::vector<std::string>& args, const std::string& flag, double limit) {
  for (const auto& value : values_of(args, flag)) {
    if (std::strtod(value.c_str(), nullptr) > limit) return true;
  }
  return false;
}

bool too_slow(std::vector<std::string>& args) {
  if (any_above(args, "--refine", 3) || any_above(args, "--times", 3) || any_above(args, "--cone-edges", 64) ||
      any_above(args, "--points", 16) || any_above(args, "--time-limit", 2)) {
    return true;
  }
  for (const auto& list : values_of(args, "--elements")) {
    if (std::count_if(list.begin(), list.end(), [](char c) { return c == ',' || c == ' '; }) >= 16) return true;
  }
  const auto search = std::find(args.begin(), args.end(), "search");
  if (search != args.end() && values_of(args, "--time-limit").empty()) {
    args.insert(search + 1, {"--time-limit", "1"});
  }
  return false;
}

bool has(const std::vector<std::string>& args, const std::string& word) {
  return std::find(args.begin(), args.end(), word) != args.end();
}

// Whether exit status 1 can be this command line's answer rather than a failure.
bool may_answer_one(const std::vector<std::string>& args) {
  const bool sweep_check = has(args, "sweep") && (has(args, "--check") || !values_of(args, "--check").empty());
  return has(args, "check") || has(args, "--verify") || has(args, "recommend") || sweep_check;
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  std::vector<std::string> args;
  std::string current;
  for (std::size_t i = 0; i < size; ++i) {
    const char c = static_cast<char>(data[i]);
    if (c == '\n') {
      args.push_back(current);
      current.clear();
    } else {
      current.push_back(c);
    }
  }
  if (!current.empty()) args.push_back(current);
  for (const auto& arg : args) {
    if (arg.find('/') != std::string::npos || arg.find('\0') != std::string::npos) return 0;
  }
  if (too_slow(args)) return 0;
  // refine -o must not replace a fixed file: later inputs would see another model.
  const auto& names = fixtures();
  for (std::size_t i = 0; i < args.size(); ++i) {
    std::string output;
    if ((args[i] == "-o" || args[i] == "--output") && i + 1 < args.size()) output = args[i + 1];
    if (args[i].rfind("--output=", 0) == 0) output = args[i].substr(9);
    if (args[i].size() > 2 && args[i].rfind("-o", 0) == 0) output = args[i].substr(2);
    if (names.count(output)) return 0;
  }

  std::vector<const char*> argv = {"holdfast"};
  for (const auto& arg : args) argv.push_back(arg.c_str());
  std::ostringstream out, err;

  // Relative paths resolve in the scratch folder (and refine -o writes there); the working folder
  // is restored at once, since libFuzzer writes its corpus and findings relative to it.
  const int home = ::open(".", O_RDONLY | O_DIRECTORY);
  if (home < 0 || ::chdir(holdfast::fuzz::scratch_dir().c_str()) != 0) std::abort();
  const int status = holdfast::cli::run(static_cast<int>(argv.size()), argv.data(), out, err);
  if (::fchdir(home) != 0) std::abort();
  ::close(home);
  // Files written by this input (refine -o) must not change what later inputs see.
  for (const auto& entry : fs::directory_iterator(holdfast::fuzz::scratch_dir())) {
    if (!names.count(entry.path().filename().string())) fs::remove_all(entry.path());
  }

  const std::string out_text = out.str(), err_text = err.str();
  if (status == 2) {
    if (!out_text.empty() || err_text.empty() || err_text.back() != '\n' ||
        std::count(err_text.begin(), err_text.end(), '\n') != 1) {
      std::fprintf(stderr, "exit status 2 without exactly one line on stderr:\n%s", err_text.c_str());
      std::abort();
    }
  } else if (status == 0) {
    // --help and --version print text whatever else is given (also as -h inside a group of
    // short flags such as "-hx").
    const bool help = out_text.find("Usage:") != std::string::npos || out_text.rfind("holdfast ", 0) == 0;
    if (has(args, "--json") && !help && !nlohmann::json::accept(out_text)) {
      std::fprintf(stderr, "--json printed something that is not JSON:\n%s", out_text.c_str());
      std::abort();
    }
  } else if (status == 1 && may_answer_one(args) && err_text.find("internal error") == std::string::npos &&
             err_text.find("out of memory") == std::string::npos) {
    // A documented answer (the target not reached, a disagreement, rows that moved).
  } else {
    std::fprintf(stderr, "exit status %d (expected 0 or 2):\n%s", status, err_text.c_str());
    std::abort();
  }
  return 0;
}
