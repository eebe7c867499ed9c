// The bad-input corpus (tests/bad-input/): every case of cases.txt runs the real program and must
// end with exit status 2 within a second (never a signal), print nothing on standard output and
// exactly one line on standard error, the one the case gives (or one containing its fragments).
#include "test_support.h"

#include <gtest/gtest.h>

#include <fcntl.h>
#include <signal.h>
#include <spawn.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <cctype>
#include <chrono>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <ostream>
#include <sstream>
#include <string>
#include <thread>
#include <vector>

extern char** environ;

namespace {

struct Case {
  int line = 0;                        // in cases.txt
  std::vector<std::string> args;       // after "holdfast", placeholders not yet replaced
  std::string exact;                   // "= LINE": standard error is exactly this line
  std::vector<std::string> fragments;  // "~ TEXT": standard error contains each
  std::string name;                    // for the test's name
};

// Splits at spaces; "..." groups words (for an empty or spaced argument).
// What gtest prints for a case: where it is and its arguments.
void PrintTo(const Case& c, std::ostream* out) {
  *out << "cases.txt:" << c.line << ":";
  for (const auto& arg : c.args) *out << " " << arg;
}

std::vector<std::string> split_args(const std::string& text) {
  std::vector<std::string> args;
  std::string current;
  bool quoted = false, started = false;
  for (char c : text) {
    if (c == '"') {
      quoted = !quoted;
      started = true;
    } else if (c == ' ' && !quoted) {
      if (started) args.push_back(current);
      current.clear();
      started = false;
    } else {
      current.push_back(c);
      started = true;
    }
  }
  if (started) args.push_back(current);
  return args;
}

std::string test_name(int index, const std::vector<std::string>& args) {
  std::string name = "c" + std::to_string(1000 + index).substr(1);
  for (const auto& arg : args) {
    const std::string word = arg.substr(arg.find_last_of('/') + 1);
    name += "_";
    for (char c : word) name += std::isalnum(static_cast<unsigned char>(c)) ? c : '_';
  }
  return name.substr(0, 80);
}

std::vector<Case> read_cases() {
  std::vector<Case> cases;
  std::ifstream in(std::string(HOLDFAST_BAD_INPUT_DIR) + "/cases.txt");
  std::string line;
  int number = 0;
  while (std::getline(in, line)) {
    ++number;
    if (line.rfind("$ ", 0) == 0) {
      Case c;
      c.line = number;
      c.args = split_args(line.substr(2));
      c.name = test_name(static_cast<int>(cases.size()) + 1, c.args);
      cases.push_back(c);
    } else if (line.rfind("= ", 0) == 0 && !cases.empty()) {
      cases.back().exact = line.substr(2);
    } else if (line.rfind("~ ", 0) == 0 && !cases.empty()) {
      cases.back().fragments.push_back(line.substr(2));
    }
  }
  return cases;
}

std::string replace_all(std::string text, const std::string& from, const std::string& to) {
  for (std::size_t at = text.find(from); at != std::string::npos; at = text.find(from, at + to.size())) {
    text.replace(at, from.size(), to);
  }
  return text;
}

// The time a case may take: a second, longer only under a sanitizer build's slowdown
// (HOLDFAST_BAD_INPUT_SECONDS, set by the asan and tsan test presets).
double time_limit() {
  const char* value = std::getenv("HOLDFAST_BAD_INPUT_SECONDS");
  return value ? std::atof(value) : 1.0;
}

class BadInput : public ::testing::TestWithParam<Case> {};

TEST_P(BadInput, ExitsWithStatus2AndOneLine) {
  const Case& c = GetParam();
  ASSERT_TRUE(!c.exact.empty() || !c.fragments.empty()) << "cases.txt:" << c.line << " gives no expected message";
  const std::string dir = holdfast::test::temp_dir();
  const std::string out_dir = dir + "/out";
  std::filesystem::create_directory(out_dir);
  auto expand = [&](const std::string& text) {
    return replace_all(replace_all(replace_all(text, "{files}", std::string(HOLDFAST_BAD_INPUT_DIR) + "/files"),
                                   "{datasets}", HOLDFAST_DATASETS_DIR),
                       "{out}", out_dir);
  };
  std::vector<std::string> words = {HOLDFAST_CLI};
  for (const auto& arg : c.args) words.push_back(expand(arg));
  std::string command = "holdfast";
  for (std::size_t i = 1; i < words.size(); ++i) command += " " + words[i];

  posix_spawn_file_actions_t files;
  posix_spawn_file_actions_init(&files);
  posix_spawn_file_actions_addopen(&files, 0, "/dev/null", O_RDONLY, 0);
  posix_spawn_file_actions_addopen(&files, 1, (dir + "/stdout").c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
  posix_spawn_file_actions_addopen(&files, 2, (dir + "/stderr").c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
  std::vector<char*> argv;
  for (auto& word : words) argv.push_back(word.data());
  argv.push_back(nullptr);
  pid_t pid = -1;
  const auto started = std::chrono::steady_clock::now();
  ASSERT_EQ(posix_spawn(&pid, HOLDFAST_CLI, &files, nullptr, argv.data(), environ), 0) << command;
  posix_spawn_file_actions_destroy(&files);
  int raw = 0;
  bool ended = false;
  double seconds = 0.0;
  while (!ended) {
    ended = waitpid(pid, &raw, WNOHANG) == pid;
    seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - started).count();
    if (!ended && seconds > time_limit()) {
      kill(pid, SIGKILL);
      waitpid(pid, &raw, 0);
      FAIL() << "cases.txt:" << c.line << ": " << command << " still ran after " << time_limit() << " s";
    }
    if (!ended) std::this_thread::sleep_for(std::chrono::milliseconds(2));
  }
  const std::string out = holdfast::test::read_text(dir + "/stdout");
  const std::string err = holdfast::test::read_text(dir + "/stderr");
  const std::string where = "cases.txt:" + std::to_string(c.line) + ": " + command + "\nstderr: " + err;
  ASSERT_FALSE(WIFSIGNALED(raw)) << where << "\nkilled by signal " << WTERMSIG(raw);
  EXPECT_EQ(WEXITSTATUS(raw), 2) << where;
  EXPECT_TRUE(out.empty()) << where << "\nstdout: " << out;
  ASSERT_FALSE(err.empty()) << where;
  EXPECT_EQ(std::count(err.begin(), err.end(), '\n'), 1) << where;
  EXPECT_EQ(err.back(), '\n') << where;
  const std::string message = err.substr(0, err.size() - 1);
  if (!c.exact.empty()) {
    EXPECT_EQ(message, expand(c.exact)) << where;
  }
  for (const auto& fragment : c.fragments) {
    EXPECT_TRUE(holdfast::test::contains(message, expand(fragment))) << where << "\nmissing: " << expand(fragment);
  }
  // Nothing is left behind in the output folder (no half-written or temporary file).
  EXPECT_TRUE(holdfast::test::list_dir(out_dir).empty()) << where;
}

INSTANTIATE_TEST_SUITE_P(Corpus, BadInput, ::testing::ValuesIn(read_cases()),
                         [](const ::testing::TestParamInfo<Case>& info) { return info.param.name; });

// The corpus is as large as it claims: at least 40 files, each used by a case, and 40 cases.
TEST(BadInputCorpus, EveryFileIsUsedAndThereAreEnough) {
  const auto cases = read_cases();
  EXPECT_GE(cases.size(), 40u);
  const auto files = holdfast::test::list_dir(std::string(HOLDFAST_BAD_INPUT_DIR) + "/files");
  EXPECT_GE(files.size(), 40u);
  for (const auto& file : files) {
    const bool used = std::any_of(cases.begin(), cases.end(), [&](const Case& c) {
      return std::any_of(c.args.begin(), c.args.end(),
                         [&](const std::string& arg) { return arg == "{files}/" + file; });
    });
    EXPECT_TRUE(used) << "tests/bad-input/files/" << file << " is in no case of cases.txt";
  }
}

}  // namespace
