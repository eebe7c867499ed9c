#pragma once

// What the user typed wrong, in the user's words: CLI11's parse errors reworded so that they
// name the flag and the value, and an unknown flag named before anything else, with the
// closest known one.

#include <CLI/CLI.hpp>

#include <optional>
#include <string>

namespace holdfast::cli {

// The first word after the command that looks like a flag (`--name` or `--name=value`, or `-x`)
// and that `command` does not know, as a message with the closest known flag when one is near:
// "unknown option '--point' (did you mean '--points'?)". Values of options are skipped only by
// their form: a word starting with "--" is always taken for a flag.
std::optional<std::string> unknown_flag(const CLI::App& command, int argc, const char* const* argv, int first);

// The message of a CLI11 parse error, reworded where CLI11's own is parser talk ("Could not
// convert", "At Most 1 required"), for the options of `command` (may be null).
std::string reworded(const CLI::ParseError& error, const CLI::App* command);

}  // namespace holdfast::cli
