// How the report writes numbers and names: the text of every table, figure and summary goes
// through these, so that the same value reads the same everywhere.
#pragma once

#include <holdfast/text_parsing.h>

#include <optional>
#include <string>

namespace holdfast::report {

// `digits` significant digits: the kernel's (holdfast/text_parsing.h), as every front end prints.
using holdfast::significant;

// CSV numbers and the figures' data: ten significant digits; empty for none.
std::string number(double value);
std::string number(const std::optional<double>& value);
// What a person reads in the summary and the figures' titles: four significant digits; — for none.
std::string short_number(double value);
std::string short_number(const std::optional<double>& value);
// A fraction as a percentage, three significant digits: "12.5 %".
std::string percent(double fraction);

// "1 seed", "2 seeds".
std::string plural(int count, const char* noun);

// A file-name part: letters, digits and dots kept (lower case), anything else a dash.
std::string slug(const std::string& text);

// The file name of a path, without its folder.
std::string basename_of(const std::string& path);

}  // namespace holdfast::report
