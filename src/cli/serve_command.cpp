#include "serve_command.h"

#include "interrupt.h"

#include <serve/server.h>

#include <fmt/format.h>

#include <chrono>
#include <csignal>
#include <ostream>
#include <stdexcept>
#include <thread>

namespace holdfast::cli {

CLI::App* add_serve_command(CLI::App& app, ServeCommandOptions& options) {
  auto* command = app.add_subcommand(
      "serve", "the browser front end: a page and a JSON API over the models of some folders and the run logs of "
               "others (README, \"Browser\"); stops on Ctrl-C");
  command->add_option("--models", options.models,
                      "a folder of models to offer, searched recursively (repeatable; default: the bundled datasets/)")
      ->type_name("DIR");
  command->add_option("--runs", options.runs,
                      "a folder of run logs of 'holdfast sweep' to offer, searched recursively (repeatable)")
      ->type_name("DIR");
  command->add_option("--port", options.port, "the port to listen on; 0 picks a free one (printed)")
      ->type_name("N")
      ->check(CLI::Range(0, 65535))
      ->capture_default_str();
  command->add_option("--host", options.host,
                      "the address to listen on; anything but loopback exposes the models, the run logs and the "
                      "searches to the network")
      ->type_name("ADDR")
      ->capture_default_str();
  return command;
}

int serve_command(const ServeCommandOptions& options, std::ostream& out, std::ostream& err) {
  serve::ServeOptions settings;
  for (const auto& folder : options.models) settings.models.emplace_back(folder);
  for (const auto& folder : options.runs) settings.runs.emplace_back(folder);
  settings.port = options.port;
  settings.host = options.host;
  serve::Server server(settings);

  // Said before binding, so that it is said even when the address cannot be bound.
  if (!serve::is_loopback(options.host)) {
    std::string models;
    for (const auto& folder : server.options().models) models += (models.empty() ? "" : ", ") + folder.string();
    std::string runs;
    for (const auto& folder : server.options().runs) runs += (runs.empty() ? "" : ", ") + folder.string();
    err << fmt::format("holdfast serve: warning: listening on {}, not loopback: anyone who reaches this machine "
                       "can read the models under {}{}, upload models and run searches on it\n",
                       options.host, models, runs.empty() ? "" : " and the run logs under " + runs);
  }
  int port = 0;
  try {
    port = server.bind();
  } catch (const std::runtime_error& error) {
    // Not an internal error: the address is taken or not this machine's (exit 1, as the SPEC's
    // "any other failure").
    err << "holdfast serve: " << error.what() << '\n';
    return 1;
  }

  // A client that goes away mid-answer must not end the program.
  std::signal(SIGPIPE, SIG_IGN);
  InterruptGuard guard;
  out << "serving " << serve::server_url(options.host, port) << std::endl;  // flushed: scripts wait for it

  // The signal handler only sets a flag; this thread turns it into a stop.
  std::atomic<bool> done{false};
  std::thread watcher([&server, &done] {
    while (!done.load() && !InterruptGuard::interrupted()) std::this_thread::sleep_for(std::chrono::milliseconds(50));
    server.stop();
  });
  const bool listened = server.listen();
  done = true;
  watcher.join();
  if (InterruptGuard::interrupted()) {
    err << "holdfast serve: stopped by " << InterruptGuard::signal_name() << '\n';
    return InterruptGuard::exit_status();
  }
  if (!listened) throw std::runtime_error("the server stopped listening");
  return 0;
}

}  // namespace holdfast::cli
