// The 2D polygon format (.xy / .csv). Internal to model_io; exposed for tests.
#pragma once

#include "holdfast/model.h"

#include <iosfwd>
#include <string>

namespace holdfast {

Model read_polygon(std::istream& in, const std::string& source);
void write_polygon(const Model& model, std::ostream& out, char separator);

}  // namespace holdfast
