// Shared by the fuzz targets: the input written to a file (the readers take paths), and the one
// rule every target checks: bad input may only raise the errors the command line turns into
// exit status 2 (InputError, std::invalid_argument). Anything else escaping (another exception,
// a crash, a sanitizer report, a leak, a timeout) is a finding.
#pragma once

#include <holdfast/errors.h>

#include <unistd.h>

#include <cstddef>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <stdexcept>
#include <string>

namespace holdfast::fuzz {

// A private folder for this process, removed at exit.
inline const std::string& scratch_dir() {
  static const std::string dir = [] {
    std::string pattern = (std::filesystem::temp_directory_path() / "holdfast-fuzz-XXXXXX").string();
    if (::mkdtemp(pattern.data()) == nullptr) {
      std::perror("mkdtemp");
      std::abort();
    }
    static const std::string removed_at_exit = pattern;
    std::atexit([] {
      std::error_code ignored;
      std::filesystem::remove_all(removed_at_exit, ignored);
    });
    return pattern;
  }();
  return dir;
}

// Writes the input to scratch_dir()/input.EXTENSION and returns the path.
inline std::string write_input(const std::uint8_t* data, std::size_t size, const std::string& extension) {
  const std::string path = scratch_dir() + "/input." + extension;
  std::ofstream out(path, std::ios::binary | std::ios::trunc);
  out.write(reinterpret_cast<const char*>(data), static_cast<std::streamsize>(size));
  out.close();
  if (!out) {
    std::perror(path.c_str());
    std::abort();
  }
  return path;
}

// Runs `read`; the refusals of bad input are expected and must say what is wrong. Any other
// exception propagates to libFuzzer, which reports it.
template <typename Read>
void expect_only_input_errors(Read&& read) {
  try {
    read();
  } catch (const InputError& error) {
    if (std::string(error.what()).empty()) std::abort();
  } catch (const std::invalid_argument& error) {
    if (std::string(error.what()).empty()) std::abort();
  }
}

}  // namespace holdfast::fuzz
