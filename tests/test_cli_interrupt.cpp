// SPEC section 5 for the commands besides search, sweep and recommend: `check` and `evaluate
// --sets` stopped by SIGINT or SIGTERM exit 130 or 143 with their output whole and a line saying
// how far they got; a search stopped before its first set reports no quality and draws nothing.
// A model read from a pipe that delivers only after the signal makes "stopped before the work
// began" exact, with no race.
#include "signal_run.h"
#include "test_support.h"

#include <gtest/gtest.h>

#include <nlohmann/json.hpp>

#include <fcntl.h>
#include <signal.h>
#include <sys/stat.h>
#include <unistd.h>

#include <cstdint>
#include <filesystem>
#include <fstream>
#include <regex>
#include <sstream>
#include <string>
#include <vector>

using holdfast::test::contains;
using holdfast::test::dataset;
using holdfast::test::Interrupted;
using holdfast::test::read_text;
using holdfast::test::signal_run;
using holdfast::test::SignalAt;
using holdfast::test::temp_dir;
using nlohmann::json;

namespace {

// A pipe named `name` in a fresh folder, held open for writing so that the program's open succeeds
// and its read waits; deliver() writes `contents` and closes it, so the read ends.
class LatePipe {
 public:
  LatePipe(const std::string& name, std::string contents) : path_(temp_dir() + "/" + name), contents_(std::move(contents)) {
    EXPECT_EQ(mkfifo(path_.c_str(), 0600), 0);
    writer_ = open(path_.c_str(), O_RDWR | O_CLOEXEC);  // not inherited: the program sees the end
    EXPECT_GE(writer_, 0);
  }
  ~LatePipe() { deliver(); }
  LatePipe(const LatePipe&) = delete;
  LatePipe& operator=(const LatePipe&) = delete;

  const std::string& path() const { return path_; }
  void deliver() {
    if (writer_ < 0) return;
    EXPECT_EQ(write(writer_, contents_.data(), contents_.size()), static_cast<ssize_t>(contents_.size()));
    close(writer_);
    writer_ = -1;
  }

 private:
  std::string path_, contents_;
  int writer_ = -1;
};

std::vector<std::string> lines_of(const std::string& text) {
  std::vector<std::string> lines;
  std::istringstream in(text);
  for (std::string line; std::getline(in, line);) lines.push_back(line);
  return lines;
}

// `count` sets of `points` distinct element ids below `elements`, one a line, from a fixed LCG.
std::string random_sets(int count, int points, int elements) {
  std::uint64_t state = 12345;
  std::string text;
  for (int s = 0; s < count; ++s) {
    std::vector<int> set;
    while (static_cast<int>(set.size()) < points) {
      state = state * 6364136223846793005ULL + 1442695040888963407ULL;
      const int id = static_cast<int>((state >> 33) % static_cast<std::uint64_t>(elements));
      if (std::find(set.begin(), set.end(), id) == set.end()) set.push_back(id);
    }
    for (std::size_t i = 0; i < set.size(); ++i) text += (i ? "," : "") + std::to_string(set[i]);
    text += '\n';
  }
  return text;
}

// The number N of "N of M sets evaluated" in evaluate's interruption line; -1 when missing.
long long evaluated_count(const std::string& err, long long total, const std::string& signal_name) {
  const std::regex line("holdfast: evaluate interrupted by " + signal_name + ": ([0-9]+) of " + std::to_string(total) +
                        " sets evaluated, their rows written; the other ([0-9]+) were not written\n");
  std::smatch match;
  if (!std::regex_match(err, match, line)) return -1;
  const long long done = std::stoll(match[1]);
  EXPECT_EQ(done + std::stoll(match[2]), total);
  return done;
}

}  // namespace

// Interrupted while its model loads, the check has the kernel's Q1 and no LP: it prints the set,
// the kernel's Q1 and an interrupted verdict, says so on standard error, and exits 130 or 143,
// also when the second signal of GNU timeout follows at once.
TEST(CliInterrupt, ACheckStoppedBeforeItsLpsSaysWhatItHas) {
  const std::string square = read_text(dataset("square.xy"));
  {
    LatePipe model("square.xy", square);
    const Interrupted run = signal_run({"check", model.path(), "--elements", "0,1,2,3", "--mu", "0.3"},
                                       {{SIGINT, 0.2}}, [&] { model.deliver(); });
    ASSERT_TRUE(run.exited) << "killed by the signal\n" << run.err;
    EXPECT_EQ(run.status, 130) << run.err;
    EXPECT_TRUE(contains(run.out, "\nkernel Q1      ")) << run.out;
    EXPECT_TRUE(contains(run.out, "verdict        INTERRUPTED: Ipopt was still on the force-closure LP, and no ray "
                                  "was shot\n"))
        << run.out;
    EXPECT_FALSE(contains(run.out, "AGREE")) << run.out;
    EXPECT_TRUE(std::regex_match(run.err, std::regex("holdfast: check interrupted by SIGINT: the kernel's Q1 of the set "
                                                     "is [0-9.e-]+ \\(force closure\\); the LP check had not finished, "
                                                     "so it has no verdict \\(Ipopt was still on the force-closure "
                                                     "LP, and no ray was shot\\)\n")))
        << run.err;
  }
  LatePipe model("square.xy", square);
  const Interrupted run = signal_run({"check", model.path(), "--elements", "0,1,2,3", "--mu", "0.3", "--json"},
                                     {{SIGTERM, 0.2}, {SIGTERM, 0.0, true}}, [&] { model.deliver(); });
  ASSERT_TRUE(run.exited) << "killed by a signal\n" << run.err;
  EXPECT_EQ(run.status, 143) << run.err;
  json result;
  ASSERT_NO_THROW(result = json::parse(run.out)) << "not one whole JSON object\n" << run.out;
  EXPECT_EQ(result.at("cancelled"), true);
  EXPECT_EQ(result.at("agrees"), false);
  EXPECT_TRUE(result.at("kernel_q1").get<double>() > 0.0);
  EXPECT_TRUE(result.at("lp_q1").is_null());
  EXPECT_EQ(result.at("closure").at("status"), "cancelled");
  EXPECT_EQ(result.at("verdict"), "interrupted: Ipopt was still on the force-closure LP, and no ray was shot");
  EXPECT_TRUE(contains(run.err, "holdfast: check interrupted by SIGTERM: the kernel's Q1")) << run.err;
}

// evaluate --verify interrupted before its LPs: the quality whole, the check's verdict INTERRUPTED,
// a line on standard error, 130 or 143 (it ran its LPs to the end, or was killed, before).
TEST(CliInterrupt, AnEvaluateVerifyStoppedBeforeItsLpsWritesTheQuality) {
  const std::string square = read_text(dataset("square.xy"));
  {
    LatePipe model("square.xy", square);
    const Interrupted run = signal_run({"evaluate", model.path(), "--elements", "0,1,2,3", "--mu", "0.3", "--verify"},
                                       {{SIGINT, 0.2}}, [&] { model.deliver(); });
    ASSERT_TRUE(run.exited) << "killed by the signal\n" << run.err;
    EXPECT_EQ(run.status, 130) << run.err;
    EXPECT_TRUE(contains(run.out, "\nQ1             ")) << run.out;
    EXPECT_TRUE(contains(run.out, "verdict        INTERRUPTED: ")) << run.out;
    EXPECT_FALSE(contains(run.out, "AGREE")) << run.out;
    EXPECT_EQ(run.err, "holdfast: evaluate interrupted by SIGINT: the quality above is complete; the LP check of "
                       "--verify had not finished, so it has no verdict\n");
  }
  LatePipe model("square.xy", square);
  const Interrupted run = signal_run(
      {"evaluate", model.path(), "--elements", "0,1,2,3", "--mu", "0.3", "--verify", "--gravity", "0,-1", "--json"},
      {{SIGTERM, 0.2}, {SIGTERM, 0.0, true}}, [&] { model.deliver(); });
  ASSERT_TRUE(run.exited) << "killed by a signal\n" << run.err;
  EXPECT_EQ(run.status, 143) << run.err;
  json result;
  ASSERT_NO_THROW(result = json::parse(run.out)) << "not one whole JSON object\n" << run.out;
  EXPECT_GT(result.at("q1").get<double>(), 0.0);
  EXPECT_GT(result.at("task_factor").get<double>(), 0.0);
  EXPECT_EQ(result.at("verify").at("cancelled"), true);
  EXPECT_EQ(result.at("verify").at("agrees"), false);
  EXPECT_FALSE(result.at("verify").contains("task_check"));
}

// Interrupted within its LPs (27 s uninterrupted, 156 contacts of 8 cone edges), the check stops
// at Ipopt's next iteration, its JSON whole.
TEST(CliInterrupt, ACheckStoppedWithinItsLpsEndsAtOnce) {
  std::string elements;
  for (int id = 0; id < 1248; id += 8) elements += (elements.empty() ? "" : ",") + std::to_string(id);
  const Interrupted run =
      signal_run({"check", dataset("pawn-1248.off"), "--elements", elements, "--mu", "0.2", "--json"}, {{SIGINT, 1.0}});
  ASSERT_TRUE(run.exited) << "killed by the signal\n" << run.err;
  EXPECT_EQ(run.status, 130) << run.err;
  EXPECT_LT(run.seconds_after_last_signal, 10.0);  // not the 27 s of the whole check
  json result;
  ASSERT_NO_THROW(result = json::parse(run.out)) << "not one whole JSON object\n" << run.out;
  EXPECT_EQ(result.at("cancelled"), true);
  EXPECT_EQ(result.at("agrees"), false);
  EXPECT_TRUE(contains(result.at("verdict").get<std::string>(), "interrupted: ")) << result.at("verdict");
  EXPECT_TRUE(contains(run.err, "holdfast: check interrupted by SIGINT: the kernel's Q1 of the set is ")) << run.err;
}

// evaluate --sets stops between two rows: every row so far whole, in input order, and standard
// error says how many; under SIGTERM, and under SIGINT twice at once (GNU timeout -s INT). The
// sets take minutes uninterrupted (every measure: the hull's volume for Q2 and Q3).
TEST(CliInterrupt, EvaluateSetsStopsAtARowAndSaysHowMany) {
  const int total = 20000;
  const std::string sets = temp_dir() + "/sets.txt";
  {
    std::ofstream(sets) << random_sets(total, 7, 1248);
  }
  const Interrupted csv = signal_run({"evaluate", dataset("pawn-1248.off"), "--sets", sets}, {{SIGTERM, 1.0}});
  ASSERT_TRUE(csv.exited) << "killed by the signal\n" << csv.err;
  EXPECT_EQ(csv.status, 143) << csv.err;
  const long long done = evaluated_count(csv.err, total, "SIGTERM");
  ASSERT_GT(done, 0) << csv.err;  // about 50 sets a second
  EXPECT_LT(done, total);
  EXPECT_EQ(csv.out.back(), '\n');
  const std::vector<std::string> rows = lines_of(csv.out);
  ASSERT_EQ(static_cast<long long>(rows.size()), done + 1) << "a header and one row per set evaluated";
  EXPECT_EQ(rows.front().rfind("set,line,elements,", 0), 0u) << rows.front();
  for (std::size_t i = 1; i < rows.size(); ++i) {
    ASSERT_EQ(std::count(rows[i].begin(), rows[i].end(), ','), 9) << "row " << i << ": " << rows[i];
    ASSERT_EQ(rows[i].rfind(std::to_string(i) + "," + std::to_string(i) + ",", 0), 0u) << rows[i];
  }

  const Interrupted lines = signal_run({"evaluate", dataset("pawn-1248.off"), "--sets", sets, "--json"},
                                       {{SIGINT, 0.5}, {SIGINT, 0.0, true}});
  ASSERT_TRUE(lines.exited) << "killed by a signal\n" << lines.err;
  EXPECT_EQ(lines.status, 130) << lines.err;
  const long long lines_done = evaluated_count(lines.err, total, "SIGINT");
  ASSERT_GE(lines_done, 0) << lines.err;
  const std::vector<std::string> objects = lines_of(lines.out);
  ASSERT_EQ(static_cast<long long>(objects.size()), lines_done);
  for (std::size_t i = 0; i < objects.size(); ++i) {
    json row;
    ASSERT_NO_THROW(row = json::parse(objects[i])) << "line " << i + 1 << ": " << objects[i];
    ASSERT_EQ(row.at("set"), i + 1);
  }
}

// Stopped before it evaluated a set, a search reports no quality (null, not 0), draws no picture
// and says so; the exit status is still 130.
TEST(CliInterrupt, ASearchStoppedBeforeItsFirstSetReportsNoQuality) {
  LatePipe model("square.xy", read_text(dataset("square.xy")));
  const std::string svg = temp_dir() + "/result.svg";
  const Interrupted run = signal_run({"search", model.path(), "--points", "3", "--json", "--svg", svg}, {{SIGINT, 0.2}},
                                     [&] { model.deliver(); });
  ASSERT_TRUE(run.exited) << "killed by the signal\n" << run.err;
  EXPECT_EQ(run.status, 130) << run.err;
  json result;
  ASSERT_NO_THROW(result = json::parse(run.out)) << run.out;
  EXPECT_EQ(result.at("status"), "cancelled");
  EXPECT_EQ(result.at("message"), "cancelled before any set was evaluated");
  EXPECT_TRUE(result.at("elements").empty());
  for (const char* key : {"q1", "q2", "q3", "signed_q1", "force_closure"}) {
    EXPECT_TRUE(result.at(key).is_null()) << key << " is " << result.at(key);
  }
  EXPECT_FALSE(std::filesystem::exists(svg));
  EXPECT_EQ(run.err, "holdfast: no set was evaluated, so " + svg +
                         " was not written\nholdfast: search interrupted by SIGINT before it evaluated a set: no set "
                         "is printed, status cancelled\n");
}
