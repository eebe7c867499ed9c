// `holdfast serve`: the HTTP server over the models of some folders, the run logs of others,
// and the page. Loopback by default; port 0 picks a free port. The command line (src/cli/
// serve_command.cpp) binds, prints the address, and stops it on Ctrl-C or SIGTERM; tests run it
// in-process the same way.
#pragma once

#include "serve/job_table.h"
#include "serve/routes.h"
#include "serve/model_catalog.h"
#include "serve/run_catalog.h"
#include "serve/static_files.h"

#include <atomic>
#include <filesystem>
#include <memory>
#include <string>
#include <vector>

namespace holdfast::serve {

struct ServeOptions {
  std::vector<std::filesystem::path> models;  // empty: the bundled datasets/ (default_models_folder())
  std::vector<std::filesystem::path> runs;
  std::string host = "127.0.0.1";
  int port = 8765;
  std::size_t max_body_bytes = 1u << 20;  // every request body but an upload (CatalogLimits)
  CatalogLimits catalog;
  JobLimits jobs;
  std::filesystem::path page_folder;      // empty: default_page_folder()
  // What the page shows when its URL names no model, when that model is served: the README's main
  // job (its model, and its settings as a URL query, filled in but not run).
  std::string first_model = "pawn-1248.off";
  std::string first_settings = "points=7&mu=0.1&max-visited=300";
};

// The bundled datasets/ folder configured at build time when it exists, its installed copy
// next, else ./datasets.
std::filesystem::path default_models_folder();

// True for 127.0.0.0/8, ::1 and "localhost".
bool is_loopback(const std::string& host);

// "http://127.0.0.1:8765/" ("http://[::1]:8765/" for IPv6).
std::string server_url(const std::string& host, int port);

class Server {
 public:
  // Throws std::invalid_argument for a folder that does not exist.
  explicit Server(ServeOptions options);
  ~Server();
  Server(const Server&) = delete;
  Server& operator=(const Server&) = delete;

  // Binds to the host and port (0: any free port) and returns the port. Throws
  // std::runtime_error when it cannot.
  int bind();
  // Answers requests until stop(). Returns false when listening failed; true at once when
  // stop() came first.
  bool listen();
  // From any thread, before or during listen(): stops listening, cancels the running jobs and
  // waits for them.
  void stop();

  int port() const { return port_; }
  std::string url() const { return server_url(options_.host, port_); }
  const ServeOptions& options() const { return options_; }
  JobTable& jobs() { return *jobs_; }
  ModelCatalog& models() { return *models_; }

 private:
  ServeOptions options_;
  std::unique_ptr<ModelCatalog> models_;
  std::unique_ptr<RunCatalog> runs_;
  std::unique_ptr<JobTable> jobs_;
  std::unique_ptr<StaticFiles> files_;
  std::unique_ptr<Services> services_;
  std::unique_ptr<httplib::Server> http_;
  std::atomic<bool> stopping_{false};
  std::atomic<bool> listening_{false};  // listen() has begun and not returned
  int port_ = -1;
};

}  // namespace holdfast::serve
