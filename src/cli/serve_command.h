// `holdfast serve [--models DIR]... [--runs DIR]... [--port N] [--host ADDR]`: the browser front
// end (src/serve/, SPEC section 5, README "Browser").
#pragma once

#include <CLI/CLI.hpp>

#include <iosfwd>
#include <string>
#include <vector>

namespace holdfast::cli {

struct ServeCommandOptions {
  std::vector<std::string> models;
  std::vector<std::string> runs;
  int port = 8765;
  std::string host = "127.0.0.1";
};

// Adds the subcommand to the program's parser.
CLI::App* add_serve_command(CLI::App& app, ServeCommandOptions& options);

// Prints "serving http://HOST:PORT/" as its first line and answers until SIGINT or SIGTERM,
// then cancels the running searches and returns 128 + the signal (SPEC section 5). A folder
// that does not exist is std::invalid_argument (exit 2); a port that cannot be bound,
// std::runtime_error (exit 1).
int serve_command(const ServeCommandOptions& options, std::ostream& out, std::ostream& err);

}  // namespace holdfast::cli
