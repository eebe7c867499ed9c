// The `holdfast` command line (SPEC section 5).
#pragma once

#include <iosfwd>

namespace holdfast::cli {

// Exit status: 0 success; 2 bad usage or bad input (one line on `err` naming the file, line
// and problem); 1 any other failure.
int run(int argc, const char* const* argv, std::ostream& out, std::ostream& err);

}  // namespace holdfast::cli
