// The settings of the element-graph paths a solver measures (farthest-point sequences, moves):
// declared alike by every solver that takes them, with one help text.
#pragma once

#include "holdfast/element_graph.h"
#include "holdfast/model.h"
#include "holdfast/settings.h"

#include <functional>
#include <string>

namespace holdfast {

// Something done after each of the two settings; named apart so that Options is deduced from the
// other arguments alone (a lambda is no std::function to deduce from).
template <typename Options>
struct PathSettingRestriction {
  using type = std::function<void(SettingsDeclaration<Options>&)>;
};

// Declares "distance" and "neighborhood" on `declaring`; `distance_use` begins the distance's
// help (what the solver measures with it), and `restrict`, when given, follows each of the two
// (an only_with, say).
template <typename Options>
SettingsDeclaration<Options>& declare_path_settings(
    SettingsDeclaration<Options>& declaring, DistanceKind Options::*distance, Neighborhood Options::*neighborhood,
    const std::string& distance_use, const typename PathSettingRestriction<Options>::type& restrict = {}) {
  declaring.choice("distance", distance, distance_kind_names(),
                   distance_use +
                       ": shortest paths over neighbours, each step the distance between centres (euclidean) or 1 "
                       "(discrete)");
  if (restrict) restrict(declaring);
  declaring.choice("neighborhood", neighborhood, neighborhood_names(),
                   "3D neighbours for those paths: triangles sharing an edge (standard) or a vertex (extended)");
  if (restrict) restrict(declaring);
  return declaring;
}

}  // namespace holdfast
