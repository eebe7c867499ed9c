// A case: how contacts behave and what a search looks for, as one typed value declared once
// (SettingsDeclaration): the command line's flags, the sweep config's keys, the Python module's
// keywords and the server's JSON keys all come from this declaration, with its defaults, help
// and checks.
#pragma once

#include "holdfast/contact.h"
#include "holdfast/model.h"
#include "holdfast/problem.h"
#include "holdfast/quality.h"
#include "holdfast/region.h"
#include "holdfast/settings.h"

#include <Eigen/Core>

#include <map>
#include <memory>
#include <optional>
#include <vector>

namespace holdfast {

// A task file (--task) as read: its wrenches, physical, 3 or 6 components each (task_factor.h).
struct TaskFile {
  std::string path;
  std::vector<std::vector<double>> wrenches;
};

struct CaseSettings {
  double mu = 0.1;
  int cone_edges = 8;                            // 3D only; refused as given for a 2D model
  ConeNorm cone_norm = ConeNorm::unit_normal;
  std::optional<double> lambda;                  // empty: auto = 1 / rho
  std::optional<std::vector<double>> torque_origin;  // empty: the centroid; else 2 or 3 coordinates
  Kernel kernel = Kernel::fast;
  ForceNorm force_norm = ForceNorm::l1;
  QualityParts quality = QualityParts::all;      // q1: Q2 and Q3 (the volume) are not computed
  std::optional<TaskFile> task;                  // empty: no task wrenches from a file
  std::optional<std::vector<double>> gravity;    // empty: no weight; else 2 or 3 components
  int points = 0;                                // searches only: the number of contacts m; 0 = not given
  Measure measure = Measure::q1;
  NonClosureRanking rank_nonclosure = NonClosureRanking::signed_q1;
  std::optional<std::vector<int>> candidates;    // empty: every element; ids in the order given
  bool allow_open = false;                       // an open surface is taken (else refused, naming the flag)
  bool flip_normals = false;                     // an open surface's normals turned (only with allow_open)
  std::optional<std::vector<Region>> regions;    // empty: no restriction; else the union of the regions
  std::optional<std::vector<Region>> excluded_regions;  // elements in none of these
  // Settings a declaration adds beyond the members above, by name: a test's fake one
  // (ScopedCaseDeclarations); the production declarations add none.
  std::map<std::string, SettingData> added;
  bool cone_edges_given = false;                 // set by take(): --cone-edges typed
  std::string candidates_file;                   // set by take(): the file the candidates came from, for messages

  // mu, cone-edges, cone-norm, lambda, torque-origin, kernel, force-norm, quality, task, gravity,
  // allow-open, flip-normals: what evaluating a set needs.
  static const SettingsDeclaration<CaseSettings>& production_contact_declaration();
  // points, measure, rank-nonclosure, candidates, region, exclude-region: what a search adds.
  static const SettingsDeclaration<CaseSettings>& production_search_declaration();
  // The declarations in effect, which every front end reads (flags, help, sweep keys, JSON,
  // the Python module's keywords, the server's listings): the production ones, or those of the
  // ScopedCaseDeclarations alive.
  static const SettingsDeclaration<CaseSettings>& contact_declaration();
  static const SettingsDeclaration<CaseSettings>& search_declaration();
  // Both, in that order.
  static std::vector<Setting> settings();
  // allow-open, flip-normals, region, exclude-region: what describing a model (info) takes.
  static std::vector<Setting> surface_settings();

  // The settings of `given` that belong to the case, parsed and checked; the others are left in
  // `given` for the solver, run and limit declarations.
  static CaseSettings take(ParamMap& given, bool search);

  // The contact settings against `model` (dimension checks with the command line's messages).
  ContactSettings contact(const Model& model) const;
  // The surface the case sees: `model`, its normals flipped when flip_normals (which a closed
  // model refuses).
  std::shared_ptr<const Model> surface(std::shared_ptr<const Model> model) const;
  // The elements a search may choose: the candidates (checked, ids of the model refined `refine`
  // times) within the regions and outside the excluded ones; empty when every element may be.
  // Throws std::invalid_argument when the regions leave none, or do not suit the model.
  std::vector<int> selection(const Model& model, int refine = 0) const;
  // The search's problem (points and candidates checked against the model, refined `refine`
  // times, which messages mention).
  std::unique_ptr<Problem> problem(std::shared_ptr<const Model> model, int refine = 0) const;
  // The settings in effect, in declaration order (the search's only when `search`).
  SettingValues values(bool search) const;
  // One setting's value as its flag takes it ("none" or "all" when not given).
  std::string printed(const std::string& name) const;
};

// For its lifetime, `contact` and `search` are the case's declarations in effect: how a test
// adds a fake setting (bound to CaseSettings::added with SettingsDeclaration::custom, over a
// copy of a production declaration) and sees every front end take it. Not thread-safe: made
// before any run starts, on one thread; scopes nest.
class ScopedCaseDeclarations {
 public:
  ScopedCaseDeclarations(SettingsDeclaration<CaseSettings> contact, SettingsDeclaration<CaseSettings> search);
  ~ScopedCaseDeclarations();
  ScopedCaseDeclarations(const ScopedCaseDeclarations&) = delete;
  ScopedCaseDeclarations& operator=(const ScopedCaseDeclarations&) = delete;

 private:
  SettingsDeclaration<CaseSettings> contact_, search_;
  const SettingsDeclaration<CaseSettings>* previous_contact_;
  const SettingsDeclaration<CaseSettings>* previous_search_;
};

}  // namespace holdfast
