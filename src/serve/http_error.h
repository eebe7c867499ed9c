// A refusal that is not bad input: an unknown name (404), a body too large (413), too many jobs
// (429). Bad input itself is std::invalid_argument or InputError, as everywhere (400).
#pragma once

#include <stdexcept>
#include <string>

namespace holdfast::serve {

class HttpError : public std::runtime_error {
 public:
  HttpError(int status, const std::string& message) : std::runtime_error(message), status_(status) {}
  int status() const { return status_; }

 private:
  int status_;
};

inline HttpError not_found(const std::string& what) { return HttpError(404, what); }

}  // namespace holdfast::serve
