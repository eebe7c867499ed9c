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

  const std::string& file() const { return file_; }
  long line() const { return line_; }
  const std::string& problem() const { return problem_; }

 private:
  std::string file_;
  long line_ = 0;
  std::string problem_;
};

// A file that cannot be read at all (missing, a folder, no permission), as against one that holds
// bad data: a reader's InputError of the file alone.
class UnreadableFile : public InputError {
 public:
  UnreadableFile(std::string file, std::string problem) : InputError(std::move(file), 0, std::move(problem)) {}
};

// An InputError (file:line: problem) whose problem is that a file it names cannot be read: a
// sweep config's line naming a task file that is missing. Python raises OSError for it, as for
// any file it cannot read.
class UnreadableNamedFile : public InputError {
 public:
  UnreadableNamedFile(std::string file, long line, std::string problem, std::string unreadable)
      : InputError(std::move(file), line, std::move(problem)), unreadable_(std::move(unreadable)) {}
  const std::string& unreadable() const { return unreadable_; }

 private:
  std::string unreadable_;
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
