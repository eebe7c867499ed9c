#include "harness/origin.h"

#include <holdfast/errors.h>

namespace holdfast::harness {

void Origin::refuse(const std::string& problem) const {
  throw InputError(file, line, field.empty() ? problem : field + ": " + problem);
}

void Origin::refuse_unreadable(const std::string& problem, const std::string& unreadable) const {
  throw InputError::line_naming_unopened(file, line, field.empty() ? problem : field + ": " + problem, unreadable);
}

Origin Origin::child(const std::string& name, long at_line) const {
  return {file, at_line >= 0 ? at_line : line, field.empty() ? name : field + "." + name};
}

}  // namespace holdfast::harness
