// Reading and writing models. The format follows the file's extension:
//   .xy, .csv                 2D polygon, one vertex "x y" (or "x,y") per line, '#' comments
//   .off .obj .ply .stl .om   3D triangle mesh (polygons are split into a fan, in file order)
// Every failure raises InputError naming the file, the line where there is one, and the problem.
#pragma once

#include "holdfast/model.h"

#include <functional>
#include <iosfwd>
#include <string>

namespace holdfast {

Model load_model(const std::string& path);

// Writes `model` in the format of `path`'s extension (.xy/.csv, or .off/.obj/.ply/.stl, all as
// text with round-trip precision), through a temporary file renamed at the end.
void save_model(const Model& model, const std::string& path);

// Writes through `path`.tmp-<pid> and renames it to `path` only when `write` succeeded, so a
// failure never leaves a half-written file behind.
void write_file_atomically(const std::string& path, const std::function<void(std::ostream&)>& write);

// Lower-case extension without the dot ("off" for "a/b.OFF"), empty when there is none.
std::string file_extension(const std::string& path);

}  // namespace holdfast
