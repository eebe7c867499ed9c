// Errors a user can act on. Bad input files raise InputError (file, line, problem); bad settings
// raise std::invalid_argument naming the value. The command line maps both to exit status 2.
#pragma once

#include <stdexcept>
#include <string>
#include <utility>

namespace holdfast {

class InputError : public std::runtime_error {
 public:
  // line 0 means the problem has no single line (a count of open edges, say).
  InputError(std::string file, long line, std::string problem);
  explicit InputError(std::string problem);
  // A file that cannot be opened to read at all (missing, a folder, no permission), as against
  // one that holds bad data: the error of `file` alone. (An output that cannot be written is a
  // plain InputError: whether the file exists says nothing of why.)
  static InputError cannot_open(std::string file, std::string problem);
  // file:line: problem, where the problem is that the file the line names, `unopened`, cannot be
  // opened (a sweep config's line naming a missing task file).
  static InputError line_naming_unopened(std::string file, long line, std::string problem, std::string unopened);

  const std::string& file() const { return file_; }
  long line() const { return line_; }
  const std::string& problem() const { return problem_; }
  // The file that could not be opened (of cannot_open() or line_naming_unopened()), else empty:
  // Python raises OSError for it, ValueError for every other InputError.
  const std::string& unopened_file() const { return unopened_file_; }

 private:
  std::string file_;
  long line_ = 0;
  std::string problem_;
  std::string unopened_file_;
};

// A setting that names a file the program cannot read (--task FILE): a bad setting, so an
// std::invalid_argument naming the flag (a sweep's config then adds its line), that still tells
// which file, so that Python raises OSError for it as for a model file.
class UnreadableSettingFile : public std::invalid_argument {
 public:
  UnreadableSettingFile(const std::string& message, std::string file)
      : std::invalid_argument(message), file_(std::move(file)) {}
  const std::string& file() const { return file_; }

 private:
  std::string file_;
};

}  // namespace holdfast
