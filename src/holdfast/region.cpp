#include "holdfast/region.h"

#include "holdfast/text_parsing.h"

#include <cmath>
#include <stdexcept>

namespace holdfast {
namespace {

constexpr double kPi = 3.14159265358979323846;

std::string join_numbers(const std::vector<double>& values) {
  std::string text;
  for (double value : values) text += (text.empty() ? "" : ",") + format_number(value);
  return text;
}

const char* const kUsage = "normal:x,y,z:degrees, box:x0,y0,z0,x1,y1,z1 or group:NAME (2D: normal:x,y:degrees, box:x0,y0,x1,y1)";

std::vector<double> numbers_of(const std::string& text, const std::string& flag, const std::string& region) {
  std::vector<double> numbers;
  const std::string what = flag + " " + region + ": a coordinate";
  for (const auto& field : split_fields(text, /*commas_separate=*/true)) {
    numbers.push_back(parse_number(field, "", 0, what.c_str()));
  }
  return numbers;
}

Region parse_region(const std::string& text, const std::string& flag) {
  const auto refuse = [&](const std::string& problem) -> std::invalid_argument {
    return std::invalid_argument(flag + " '" + text + "': " + problem);
  };
  const auto colon = text.find(':');
  const std::string kind = text.substr(0, colon), rest = colon == std::string::npos ? "" : text.substr(colon + 1);
  Region region;
  if (kind == "normal") {
    region.kind = Region::Kind::normal;
    const auto last = rest.rfind(':');
    if (last == std::string::npos) throw refuse("expected normal:x,y,z:degrees (or normal:x,y:degrees in 2D)");
    region.numbers = numbers_of(rest.substr(0, last), flag, "'" + text + "'");
    const std::string what = flag + " '" + text + "': the angle in degrees";
    region.degrees = parse_number(rest.substr(last + 1), "", 0, what.c_str());
    if (region.numbers.size() != 2 && region.numbers.size() != 3) {
      throw refuse("a direction has 2 or 3 coordinates, found " + std::to_string(region.numbers.size()));
    }
    double length = 0.0;
    for (double x : region.numbers) length += x * x;
    if (!(length > 0.0) || !std::isfinite(length)) throw refuse("the direction must be a nonzero vector");
    if (!(region.degrees >= 0.0 && region.degrees <= 180.0)) throw refuse("the angle must be from 0 to 180 degrees");
  } else if (kind == "box") {
    region.kind = Region::Kind::box;
    region.numbers = numbers_of(rest, flag, "'" + text + "'");
    if (region.numbers.size() != 4 && region.numbers.size() != 6) {
      throw refuse("a box has 4 (2D) or 6 (3D) coordinates, the low corner then the high one, found " +
                   std::to_string(region.numbers.size()));
    }
    const std::size_t axes = region.numbers.size() / 2;
    for (std::size_t i = 0; i < axes; ++i) {
      if (region.numbers[i] > region.numbers[i + axes]) {
        throw refuse("the low corner comes first: " + format_number(region.numbers[i]) + " > " +
                     format_number(region.numbers[i + axes]) + " on axis " + "xyz"[i]);
      }
    }
  } else if (kind == "group") {
    region.kind = Region::Kind::group;
    region.group = rest;
    if (region.group.empty()) throw refuse("expected group:NAME");
  } else {
    throw refuse(std::string("expected ") + kUsage);
  }
  return region;
}

bool starts_region(const std::string& field) {
  return field.rfind("normal:", 0) == 0 || field.rfind("box:", 0) == 0 || field.rfind("group:", 0) == 0;
}

}  // namespace

std::string Region::text() const {
  switch (kind) {
    case Kind::normal: return "normal:" + join_numbers(numbers) + ":" + format_number(degrees);
    case Kind::box: return "box:" + join_numbers(numbers);
    case Kind::group: return "group:" + group;
  }
  return {};
}

std::vector<Region> parse_regions(const std::string& text, const std::string& flag) {
  // Commas separate both the regions and their numbers: a field naming a kind starts a region.
  std::vector<std::string> pieces;
  std::size_t start = 0;
  while (start <= text.size()) {
    const auto comma = text.find(',', start);
    const std::string field = text.substr(start, comma == std::string::npos ? std::string::npos : comma - start);
    if (pieces.empty() || starts_region(field)) {
      pieces.push_back(field);
    } else {
      pieces.back() += "," + field;
    }
    if (comma == std::string::npos) break;
    start = comma + 1;
  }
  std::vector<Region> regions;
  for (const auto& piece : pieces) regions.push_back(parse_region(piece, flag));
  return regions;
}

std::string regions_text(const std::vector<Region>& regions) {
  std::string text;
  for (const auto& region : regions) text += (text.empty() ? "" : ",") + region.text();
  return text;
}

void check_region(const Region& region, const Model& model, const std::string& flag) {
  const int dimension = model.dimension();
  const auto refuse = [&](const std::string& problem) {
    throw std::invalid_argument(flag + " '" + region.text() + "': " + problem);
  };
  if (region.kind == Region::Kind::normal && static_cast<int>(region.numbers.size()) != dimension) {
    refuse("a " + std::to_string(dimension) + "D model takes " +
           (dimension == 2 ? "normal:x,y:degrees" : "normal:x,y,z:degrees"));
  }
  if (region.kind == Region::Kind::box && static_cast<int>(region.numbers.size()) != 2 * dimension) {
    refuse("a " + std::to_string(dimension) + "D model takes " + (dimension == 2 ? "box:x0,y0,x1,y1" : "box:x0,y0,z0,x1,y1,z1"));
  }
  if (region.kind == Region::Kind::group) {
    const FaceGroups& groups = model.groups();
    if (groups.names.empty()) {
      refuse(model.source() + " has no groups (OBJ 'g' or 'usemtl' lines, PLY integer face properties)");
    }
    if (groups.find(region.group) < 0) refuse(model.source() + " has no group '" + region.group + "' (its groups: " + groups.listed() + ")");
  }
}

bool region_contains(const Region& region, const Model& model, int e) {
  const int dimension = model.dimension();
  switch (region.kind) {
    case Region::Kind::normal: {
      // The outward normal: the side of the face a fixture comes from.
      const Eigen::Vector3d outward = -model.inward_normal(e);
      Eigen::Vector3d direction = Eigen::Vector3d::Zero();
      for (int i = 0; i < dimension; ++i) direction[i] = region.numbers[i];
      const double cosine = outward.dot(direction.normalized());
      // Within the angle, with rounding's allowance so that an exact boundary face is inside.
      return cosine >= std::cos(region.degrees * kPi / 180.0) - 1e-12;
    }
    case Region::Kind::box: {
      const Eigen::Vector3d& centre = model.centre(e);
      for (int i = 0; i < dimension; ++i) {
        if (centre[i] < region.numbers[i] || centre[i] > region.numbers[i + dimension]) return false;
      }
      return true;
    }
    case Region::Kind::group: return model.groups().element_has(e, model.groups().find(region.group));
  }
  return false;
}

std::vector<int> select_elements(const Model& model, const std::optional<std::vector<int>>& candidates,
                                 const std::vector<Region>& regions, const std::vector<Region>& excluded) {
  std::vector<int> from;
  if (candidates) {
    from = *candidates;
  } else {
    for (int e = 0; e < model.element_count(); ++e) from.push_back(e);
  }
  const auto in_any = [&model](const std::vector<Region>& list, int e) {
    for (const auto& region : list) {
      if (region_contains(region, model, e)) return true;
    }
    return false;
  };
  std::vector<int> selected;
  for (int e : from) {
    if ((regions.empty() || in_any(regions, e)) && !in_any(excluded, e)) selected.push_back(e);
  }
  return selected;
}

}  // namespace holdfast
