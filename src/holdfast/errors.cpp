#include "holdfast/errors.h"

namespace holdfast {
namespace {

std::string format_message(const std::string& file, long line, const std::string& problem) {
  if (file.empty()) return problem;
  if (line > 0) return file + ":" + std::to_string(line) + ": " + problem;
  return file + ": " + problem;
}

}  // namespace

InputError::InputError(std::string file, long line, std::string problem)
    : std::runtime_error(format_message(file, line, problem)),
      file_(std::move(file)),
      line_(line),
      problem_(std::move(problem)) {}

InputError::InputError(std::string problem)
    : std::runtime_error(problem), problem_(std::move(problem)) {}

InputError InputError::cannot_open(std::string file, std::string problem) {
  std::string unopened = file;
  return line_naming_unopened(std::move(file), 0, std::move(problem), std::move(unopened));
}

InputError InputError::line_naming_unopened(std::string file, long line, std::string problem, std::string unopened) {
  InputError error(std::move(file), line, std::move(problem));
  error.unopened_file_ = std::move(unopened);
  return error;
}

}  // namespace holdfast
