#include "serve/server.h"

#include "serve/routes.h"

#include <httplib.h>

#include <chrono>
#include <stdexcept>
#include <system_error>
#include <thread>

namespace holdfast::serve {
namespace fs = std::filesystem;

namespace {

std::vector<fs::path> existing_folders(const std::vector<fs::path>& folders, const std::string& flag) {
  std::vector<fs::path> resolved;
  for (const auto& folder : folders) {
    std::error_code error;
    if (!fs::is_directory(folder, error)) {
      throw std::invalid_argument(flag + " " + folder.string() + ": not a folder");
    }
    resolved.push_back(fs::weakly_canonical(folder, error));
  }
  return resolved;
}

}  // namespace

fs::path default_models_folder() {
  std::error_code error;
  if (fs::is_directory(HOLDFAST_SERVE_DATASETS_DIR, error)) return HOLDFAST_SERVE_DATASETS_DIR;
  if (fs::is_directory(HOLDFAST_SERVE_INSTALLED_DATASETS_DIR, error)) return HOLDFAST_SERVE_INSTALLED_DATASETS_DIR;
  return "datasets";
}

bool is_loopback(const std::string& host) {
  return host == "localhost" || host == "::1" || host == "[::1]" || host.rfind("127.", 0) == 0;
}

std::string server_url(const std::string& host, int port) {
  const bool ipv6 = host.find(':') != std::string::npos && host.front() != '[';
  return "http://" + (ipv6 ? "[" + host + "]" : host) + ":" + std::to_string(port) + "/";
}

Server::Server(ServeOptions options) : options_(std::move(options)) {
  if (options_.models.empty()) options_.models.push_back(default_models_folder());
  models_ = std::make_unique<ModelCatalog>(existing_folders(options_.models, "--models"), options_.catalog);
  runs_ = std::make_unique<RunCatalog>(existing_folders(options_.runs, "--runs"));
  jobs_ = std::make_unique<JobTable>(options_.jobs);
  files_ = std::make_unique<StaticFiles>(options_.page_folder);
  http_ = std::make_unique<httplib::Server>();
  // Browsers keep connections open and poll; more workers than httplib's default keep a page
  // and a script answered together.
  http_->new_task_queue = [] { return new httplib::ThreadPool(16); };
  // httplib refuses larger bodies itself (413) before reading them; routes check their own.
  http_->set_payload_max_length(std::max(options_.max_body_bytes, options_.catalog.max_upload_bytes));
  http_->set_read_timeout(5, 0);
  http_->set_write_timeout(5, 0);
}

Server::~Server() { stop(); }

int Server::bind() {
  // The routes hold the services, which live as long as the server.
  services_ = std::make_unique<Services>(Services{*models_, *runs_, *jobs_, *files_, options_.max_body_bytes, &stopping_, options_.first_model,
                                                  options_.first_settings});
  add_routes(*http_, *services_);
  if (options_.port == 0) {
    port_ = http_->bind_to_any_port(options_.host);
  } else {
    port_ = http_->bind_to_port(options_.host, options_.port) ? options_.port : -1;
  }
  if (port_ < 0) {
    throw std::runtime_error("cannot listen on " + options_.host + " port " + std::to_string(options_.port) +
                             " (in use, or not an address of this machine)");
  }
  return port_;
}

// httplib's stop() does nothing before its listen loop runs, so a stop (a Ctrl-C just after the
// "serving" line) could be lost and listen() never return. Each side announces itself before
// looking at the other (both seq_cst): either listen() sees the stop and returns, or stop()
// sees the listen and waits for httplib's loop to run before stopping it.
bool Server::listen() {
  listening_ = true;
  if (stopping_) {
    listening_ = false;
    return true;
  }
  const bool listened = http_->listen_after_bind();
  listening_ = false;
  return listened;
}

void Server::stop() {
  stopping_ = true;
  if (http_) {
    while (listening_ && !http_->is_running()) std::this_thread::sleep_for(std::chrono::milliseconds(1));
    http_->stop();
  }
  if (jobs_) jobs_->cancel_all();
}

}  // namespace holdfast::serve
