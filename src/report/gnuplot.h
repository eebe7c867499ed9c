// Running gnuplot on the figures' scripts (find_program is declared in run_report.h).
#pragma once

#include <filesystem>
#include <string>

namespace holdfast::report {

// Runs `program render.gp` in `dir`; its messages go to `log`. Returns the exit status.
int run_gnuplot(const std::string& program, const std::filesystem::path& dir, const std::filesystem::path& log);

}  // namespace holdfast::report
