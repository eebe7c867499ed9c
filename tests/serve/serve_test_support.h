// A server started in-process on a free loopback port for the tests, and small helpers.
#pragma once

#include <serve/server.h>

#include <httplib.h>
#include <nlohmann/json.hpp>

#include <filesystem>
#include <memory>
#include <string>
#include <thread>

namespace holdfast::serve::test {

// What every serve test names.
namespace fs = std::filesystem;
using nlohmann::json;

// A temporary folder removed at the end.
class TempFolder {
 public:
  TempFolder();
  ~TempFolder();
  const std::filesystem::path& path() const { return path_; }

 private:
  std::filesystem::path path_;
};

class RunningServer {
 public:
  explicit RunningServer(ServeOptions options);
  ~RunningServer();  // stops it
  Server& server() { return *server_; }
  int port() const { return server_->port(); }
  httplib::Client client() const;

 private:
  std::unique_ptr<Server> server_;
  std::thread thread_;
};

struct Answer {
  int status = 0;  // 0: no answer at all
  nlohmann::json body;
};
Answer get(httplib::Client& client, const std::string& path);
Answer post(httplib::Client& client, const std::string& path, const std::string& body);
Answer post(httplib::Client& client, const std::string& path, const nlohmann::json& body);
Answer del(httplib::Client& client, const std::string& path);

// Polls GET /api/jobs/ID until it is not running (at most `seconds`).
nlohmann::json wait_for_job(httplib::Client& client, const std::string& id, double seconds = 60);

// `holdfast ARGS` in-process: standard output and the exit status.
struct CliRun {
  int status = 0;
  std::string out, err;
};
CliRun run_cli(const std::vector<std::string>& args);

// The value after `label` in the command line's text output ("Q1             0.3535533906").
std::string text_field(const std::string& text, const std::string& label);

std::string datasets();

}  // namespace holdfast::serve::test
