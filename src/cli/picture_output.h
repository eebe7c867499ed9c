// --svg, --ply and --distance-map: what the commands draw with holdfast::report, and where.
#pragma once

#include "commands.h"

#include <holdfast/contact.h>
#include <holdfast/model.h>
#include <holdfast/result.h>
#include <report/pictures.h>

#include <nlohmann/json_fwd.hpp>

#include <iosfwd>
#include <string>
#include <vector>

namespace holdfast::cli {

// "lshape.xy refined 2 times": the file's name, as a picture's title names the model.
std::string model_label(const ModelOptions& options);

// Throws std::invalid_argument when --svg is given for a 3D model or --ply for a 2D one, or a
// picture's file does not end in its format's extension (--ply x.png would be a PLY named as a
// PNG); called before any work, so that a refused picture costs nothing.
void refuse_wrong_dimension(const PictureOptions& pictures, const Model& model);

// search/evaluate --distance-map: the map from `pictures.from`, or from `default_from` when it is
// not given (a search's start element, an evaluated set's first element; -1 when there is none,
// which asks for --from). The search's neighbourhood and distance, as their names.
// Each file written is named on `notes` (standard error): "wrote FILE: what it holds".
void write_result_distance_map(const PictureOptions& pictures, const ModelOptions& model_options, const Model& model,
                               int default_from, const std::string& neighborhood, const std::string& distance,
                               std::ostream& notes);

// Writes the pictures asked for, each through a temporary file renamed at the end, and names
// each on `notes`.
void write_pictures(const PictureOptions& pictures, const Model& model, const report::ResultPicture& picture,
                    std::ostream& notes);

// --contacts-out: the contacts in the --contacts format, named on `notes`.
void write_contacts_file(const std::string& path, const std::vector<Contact>& contacts, int dimension,
                         std::ostream& notes);

// The picture of a search's result: its contacts, its candidates and the elements it visited.
report::ResultPicture result_picture(const ModelOptions& model, const Result& result, double mu,
                                     const std::vector<int>& candidates, const std::string& how);

// info --distance-map: checks the options (before anything is computed when `model` is null),
// then draws the map. Returns what info --json reports of it.
void check_distance_map_options(const InfoOptions& options, const Model* model);
nlohmann::json write_distance_map(const InfoOptions& options, const Model& model);

}  // namespace holdfast::cli
