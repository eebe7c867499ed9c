// The program: `holdfast serve --port 0` prints "serving http://127.0.0.1:PORT/" first, answers
// there, and SIGTERM stops it (status 143, SPEC section 5) with its upload folder removed.
#include "serve_test_support.h"

#include <gtest/gtest.h>

#include <csignal>
#include <cstdio>
#include <regex>
#include <spawn.h>
#include <sys/wait.h>
#include <unistd.h>

extern char** environ;

namespace holdfast::serve::test {
namespace {

struct Child {
  pid_t pid = -1;
  FILE* out = nullptr;
};

Child spawn(const std::vector<std::string>& args) {
  int pipe_fds[2];
  if (::pipe(pipe_fds) != 0) return {};
  posix_spawn_file_actions_t files;
  posix_spawn_file_actions_init(&files);
  posix_spawn_file_actions_adddup2(&files, pipe_fds[1], STDOUT_FILENO);
  posix_spawn_file_actions_addclose(&files, pipe_fds[0]);
  std::vector<char*> argv;
  for (const auto& arg : args) argv.push_back(const_cast<char*>(arg.c_str()));
  argv.push_back(nullptr);
  Child child;
  if (posix_spawn(&child.pid, args[0].c_str(), &files, nullptr, argv.data(), environ) != 0) child.pid = -1;
  posix_spawn_file_actions_destroy(&files);
  ::close(pipe_fds[1]);
  child.out = ::fdopen(pipe_fds[0], "r");
  return child;
}

std::string first_line(FILE* out) {
  char line[512] = {0};
  if (!std::fgets(line, sizeof line, out)) return "";
  std::string text(line);
  if (!text.empty() && text.back() == '\n') text.pop_back();
  return text;
}

int stop(Child& child, int signal_number) {
  ::kill(child.pid, signal_number);
  int status = 0;
  ::waitpid(child.pid, &status, 0);
  std::fclose(child.out);
  return WIFEXITED(status) ? WEXITSTATUS(status) : -WTERMSIG(status);
}

TEST(ServeProgram, FirstLineIsTheAddressAndSigtermStopsIt) {
  Child child = spawn({HOLDFAST_CLI, "serve", "--port", "0", "--models", datasets()});
  ASSERT_GT(child.pid, 0);
  const std::string line = first_line(child.out);
  std::smatch match;
  ASSERT_TRUE(std::regex_match(line, match, std::regex(R"(serving http://127\.0\.0\.1:(\d+)/)"))) << line;
  const int port = std::stoi(match[1]);
  EXPECT_GT(port, 0);
  httplib::Client http("127.0.0.1", port);
  EXPECT_EQ(get(http, "/api/models").status, 200);
  const Answer started = post(http, "/api/search", nlohmann::json{{"model", "pawn-1248.off"}, {"points", 7},
                                                                  {"solver", "anneal"}, {"max-evaluations", 50'000'000}});
  EXPECT_EQ(started.status, 200);
  // A running search does not hold the server up: it is cancelled.
  EXPECT_EQ(stop(child, SIGTERM), 143);
}

TEST(ServeProgram, CtrlCStopsItToo) {
  Child child = spawn({HOLDFAST_CLI, "serve", "--port", "0"});
  ASSERT_GT(child.pid, 0);
  ASSERT_EQ(first_line(child.out).rfind("serving http://127.0.0.1:", 0), 0u);
  EXPECT_EQ(stop(child, SIGINT), 130);
}

// A stop that comes at once, before the listening loop has started (Ctrl-C just after the
// "serving" line): httplib's own stop() does nothing then, so the stop was lost and listen()
// never returned (CtrlCStopsItToo timed out in 2 of 8 runs). Each RunningServer's destructor
// stops it and joins its listening thread: a lost stop hangs here until ctest's timeout.
TEST(ServeProgram, AStopRightAfterTheStartIsNeverLost) {
  TempFolder models;
  ServeOptions options;
  options.models = {models.path()};
  for (int i = 0; i < 200; ++i) RunningServer server(options);
  // And a stop before listen() is called at all: listen() returns at once.
  options.port = 0;
  Server unlistened(options);
  unlistened.bind();
  unlistened.stop();
  EXPECT_TRUE(unlistened.listen());
}

// Off loopback the program warns, naming what it exposes. 192.0.2.1 (TEST-NET-1, RFC 5737) is
// no address of this machine: the warning comes, then the bind fails (exit 1), and nothing is
// ever exposed by the test.
TEST(ServeProgram, WarnsOffLoopback) {
  const CliRun run = run_cli({"serve", "--host", "192.0.2.1", "--port", "0", "--models", datasets()});
  EXPECT_EQ(run.status, 1) << run.err;
  EXPECT_NE(run.err.find("warning: listening on 192.0.2.1, not loopback"), std::string::npos) << run.err;
  EXPECT_NE(run.err.find(datasets()), std::string::npos) << run.err;
  EXPECT_EQ(run.out, "");
  EXPECT_NE(run.err.find("cannot listen on 192.0.2.1"), std::string::npos) << run.err;
}

TEST(ServeProgram, AMissingFolderIsBadUsage) {
  const CliRun run = run_cli({"serve", "--models", "/nonexistent-folder-for-holdfast", "--port", "0"});
  EXPECT_EQ(run.status, 2);
  EXPECT_NE(run.err.find("/nonexistent-folder-for-holdfast"), std::string::npos) << run.err;
  EXPECT_EQ(run_cli({"serve", "--port", "70000"}).status, 2);
}

}  // namespace
}  // namespace holdfast::serve::test
