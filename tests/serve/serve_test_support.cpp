#include "serve_test_support.h"

#include <app.h>

#include <chrono>
#include <cstdlib>
#include <sstream>
#include <stdexcept>
#include <unistd.h>

namespace holdfast::serve::test {

TempFolder::TempFolder() {
  std::string pattern = (fs::temp_directory_path() / "holdfast-serve-test-XXXXXX").string();
  if (::mkdtemp(pattern.data()) == nullptr) throw std::runtime_error("mkdtemp failed");
  path_ = pattern;
}

TempFolder::~TempFolder() {
  std::error_code error;
  fs::remove_all(path_, error);
}

RunningServer::RunningServer(ServeOptions options) {
  options.port = 0;
  options.host = "127.0.0.1";
  server_ = std::make_unique<Server>(std::move(options));
  server_->bind();
  thread_ = std::thread([this] { server_->listen(); });
}

RunningServer::~RunningServer() {
  server_->stop();
  thread_.join();
}

httplib::Client RunningServer::client() const {
  httplib::Client client("127.0.0.1", port());
  client.set_read_timeout(120, 0);
  return client;
}

namespace {

Answer answer(const httplib::Result& result) {
  Answer out;
  if (!result) return out;
  out.status = result->status;
  out.body = nlohmann::json::parse(result->body, nullptr, false);
  return out;
}

}  // namespace

Answer get(httplib::Client& client, const std::string& path) {
  return answer(client.Get(path.c_str()));
}
Answer post(httplib::Client& client, const std::string& path, const std::string& body) {
  return answer(client.Post(path.c_str(), body, "application/json"));
}
Answer post(httplib::Client& client, const std::string& path, const nlohmann::json& body) {
  return post(client, path, body.dump());
}
Answer del(httplib::Client& client, const std::string& path) {
  return answer(client.Delete(path.c_str()));
}

nlohmann::json wait_for_job(httplib::Client& client, const std::string& id, double seconds) {
  const auto end = std::chrono::steady_clock::now() + std::chrono::duration<double>(seconds);
  nlohmann::json status;
  while (std::chrono::steady_clock::now() < end) {
    status = get(client, "/api/jobs/" + id).body;
    if (status.value("state", "") != "running") return status;
    std::this_thread::sleep_for(std::chrono::milliseconds(20));
  }
  return status;
}

CliRun run_cli(const std::vector<std::string>& args) {
  std::vector<const char*> argv{"holdfast"};
  for (const auto& arg : args) argv.push_back(arg.c_str());
  std::ostringstream out, err;
  CliRun run;
  run.status = holdfast::cli::run(static_cast<int>(argv.size()), argv.data(), out, err);
  run.out = out.str();
  run.err = err.str();
  return run;
}

std::string text_field(const std::string& text, const std::string& label) {
  std::istringstream lines(text);
  std::string line;
  while (std::getline(lines, line)) {
    if (line.rfind(label + " ", 0) == 0) {
      const auto start = line.find_first_not_of(' ', label.size());
      return start == std::string::npos ? "" : line.substr(start);
    }
  }
  return "";
}

std::string datasets() { return HOLDFAST_DATASETS_DIR; }

}  // namespace holdfast::serve::test
