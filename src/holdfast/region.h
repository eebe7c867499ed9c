// Regions of a model's surface that contacts may (--region) or may not (--exclude-region) touch:
// the faces a fixture can reach, chosen by their direction, their place or the file's groups.
//   normal:x,y[,z]:DEGREES     the element's outward normal within DEGREES of the direction
//                              (normal:0,0,-1:30 = the faces that look down, the base)
//   box:x0,y0[,z0],x1,y1[,z1]  the element's centre inside the box (its faces included)
//   group:NAME                 the element is in the file's group NAME (OBJ g/usemtl, PLY face
//                              properties as NAME=VALUE)
// A text holds one or more regions separated by commas ("normal:0,0,1:10,box:0,0,0,1,1,1"): each
// field that starts with a kind and a colon starts the next.
#pragma once

#include "holdfast/model.h"

#include <Eigen/Core>

#include <optional>
#include <string>
#include <vector>

namespace holdfast {

struct Region {
  enum class Kind { normal, box, group };
  Kind kind = Kind::normal;
  std::vector<double> numbers;  // normal: the direction; box: the low corner, then the high one
  double degrees = 0.0;         // normal only
  std::string group;            // group only

  std::string text() const;  // as typed, numbers in their shortest exact form
};

// The regions of `text`, checked for their own shape (not yet against a model); throws
// std::invalid_argument naming `flag` and the region at fault.
std::vector<Region> parse_regions(const std::string& text, const std::string& flag);
std::string regions_text(const std::vector<Region>& regions);

// Whether element `e` lies in `region`. The region must suit the model (check_region).
bool region_contains(const Region& region, const Model& model, int e);
// Throws std::invalid_argument naming `flag` when `region` cannot apply to `model`: a direction or
// box of the other dimension, a group the file does not have.
void check_region(const Region& region, const Model& model, const std::string& flag);

// The elements that may be chosen: those of `candidates` (every element when empty, in id order),
// kept when in one of `regions` (when any) and in none of `excluded`, in the candidates' order.
std::vector<int> select_elements(const Model& model, const std::optional<std::vector<int>>& candidates,
                                 const std::vector<Region>& regions, const std::vector<Region>& excluded);

}  // namespace holdfast
