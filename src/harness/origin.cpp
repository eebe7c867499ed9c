#include "harness/origin.h"

#include <holdfast/errors.h>

namespace holdfast::harness {

void Origin::refuse(const std::string& problem) const {
  throw InputError(file, line, field.empty() ? problem : field + ": " + problem);
}

std::string Origin::located(const std::string& problem) const {
  return InputError(file, line, field.empty() ? problem : field + ": " + problem).what();
}

Origin Origin::child(const std::string& name, long at_line) const {
  return {file, at_line >= 0 ? at_line : line, field.empty() ? name : field + "." + name};
}

}  // namespace holdfast::harness
