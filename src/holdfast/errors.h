// Errors a user can act on. Bad input files raise InputError (file, line, problem); bad settings
// raise std::invalid_argument naming the value. The command line maps both to exit status 2.
#pragma once

#include <stdexcept>
#include <string>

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

}  // namespace holdfast
