#include "holdfast/termination.h"

#include "holdfast/text_parsing.h"

#include <algorithm>
#include <climits>
#include <cmath>
#include <stdexcept>
#include <utility>

namespace holdfast {

const NameTable<Status>& status_names() {
  static const NameTable<Status> names("status", {{Status::exhausted, "exhausted"},
                                                  {Status::target_reached, "target-reached"},
                                                  {Status::stalled, "stalled"},
                                                  {Status::visit_limit, "visit-limit"},
                                                  {Status::time_limit, "time-limit"},
                                                  {Status::evaluation_limit, "evaluation-limit"},
                                                  {Status::proved_optimal, "proved-optimal"},
                                                  {Status::cancelled, "cancelled"},
                                                  {Status::skipped, "skipped"},
                                                  {Status::not_run, "not-run"}});
  return names;
}

std::string to_string(Status status) { return status_names().to_string(status); }

namespace {

// A ScopedLimitTable's table, while one is alive.
const LimitTable* scoped_table = nullptr;

[[noreturn]] void table_error(const std::string& problem) { throw std::logic_error("limit table: " + problem); }

std::int64_t as_integer(const SettingData& data) { return std::get<std::int64_t>(data); }
double as_number(const SettingData& data) {
  return std::holds_alternative<double>(data) ? std::get<double>(data) : static_cast<double>(as_integer(data));
}

// The entry's setting: parsed from its text, checked, read back, wherever its value lives.
Setting limit_setting(const LimitDeclaration& entry) {
  Setting setting;
  setting.name = entry.limit.name();
  setting.help = entry.help;
  setting.kind = entry.kind;
  if (entry.kind == SettingKind::integer) setting.minimum = SettingData(std::int64_t{1});
  setting.absent = entry.absent;
  return setting;
}

SettingsDeclaration<Termination> declaration_of(const std::vector<LimitDeclaration>& entries) {
  SettingsDeclaration<Termination> declared;
  for (const LimitDeclaration& entry : entries) {
    declared.custom(
        limit_setting(entry),
        [entry](Termination& limits, const Setting& setting, const std::string& text) {
          if (text == entry.absent) {
            entry.set(limits, std::nullopt);
          } else if (entry.kind == SettingKind::integer) {
            entry.set(limits, SettingData(settings_detail::parse_signed(setting, text, 1, LLONG_MAX)));
          } else {
            entry.set(limits, SettingData(settings_detail::parse_real(setting, text)));
          }
        },
        [entry](const Termination& limits) { return entry.value(limits).value_or(SettingData(entry.absent)); });
  }
  return declared;
}

NameTable<Limit> names_of(const std::vector<LimitDeclaration>& entries) {
  std::vector<NameTable<Limit>::Name> names;
  for (const auto& entry : entries) names.push_back({entry.limit, entry.limit.name()});
  return NameTable<Limit>("limit", names);
}

const std::vector<LimitDeclaration>& checked(const std::vector<LimitDeclaration>& entries) {
  for (std::size_t i = 0; i < entries.size(); ++i) {
    const LimitDeclaration& entry = entries[i];
    for (std::size_t j = 0; j < i; ++j) {
      if (entries[j].limit == entry.limit) table_error("'" + entry.limit.name() + "' is declared twice");
    }
    if (entry.kind != SettingKind::integer && entry.kind != SettingKind::number) {
      table_error(entry.limit.name() + ": a limit is an integer or a number");
    }
    if ((entry.integer_member && entry.kind != SettingKind::integer) ||
        (entry.number_member && entry.kind != SettingKind::number) || (entry.integer_member && entry.number_member)) {
      table_error(entry.limit.name() + ": its member is not of its kind");
    }
    if (entry.scope == LimitScope::solve && entry.bounds != Quantity::evaluations && entry.bounds != Quantity::seconds) {
      table_error(entry.limit.name() + ": a limit of the whole solve bounds evaluations or seconds");
    }
  }
  return entries;
}

// The first in Status's order of the limits of `scope` that are met.
std::optional<Status> first_met(const Termination& termination, const SearchState& state, LimitScope scope) {
  std::optional<Status> met;
  for (const auto& entry : limit_table().entries()) {
    if (entry.scope != scope || !entry.reached(termination, state)) continue;
    if (!met || entry.stops_with < *met) met = entry.stops_with;
  }
  return met;
}

}  // namespace

std::optional<SettingData> LimitDeclaration::value(const Termination& termination) const {
  if (integer_member) {
    const auto& value = termination.*integer_member;
    return value ? std::optional<SettingData>(SettingData(std::int64_t{*value})) : std::nullopt;
  }
  if (number_member) {
    const auto& value = termination.*number_member;
    return value ? std::optional<SettingData>(SettingData(*value)) : std::nullopt;
  }
  const auto it = termination.added.find(limit.name());
  return it != termination.added.end() ? std::optional<SettingData>(it->second) : std::nullopt;
}

void LimitDeclaration::set(Termination& termination, std::optional<SettingData> value) const {
  if (integer_member) {
    termination.*integer_member = value ? std::optional<long long>(as_integer(*value)) : std::nullopt;
  } else if (number_member) {
    termination.*number_member = value ? std::optional<double>(as_number(*value)) : std::nullopt;
  } else if (value) {
    termination.added[limit.name()] = *value;
  } else {
    termination.added.erase(limit.name());
  }
}

std::string LimitDeclaration::text(const Termination& termination) const {
  // Not set: 0, as a status message names a limit that stopped a search.
  const SettingData data = value(termination).value_or(kind == SettingKind::integer ? SettingData(std::int64_t{0})
                                                                                    : SettingData(0.0));
  return flag() + " " + (kind == SettingKind::integer ? std::to_string(as_integer(data)) : format_number(as_number(data)));
}

bool LimitDeclaration::reached(const Termination& termination, const SearchState& state) const {
  // Members are read directly, without a SettingData: should_stop runs at every visit.
  std::optional<long long> whole;
  std::optional<double> real;
  if (integer_member) {
    whole = termination.*integer_member;
  } else if (number_member) {
    real = termination.*number_member;
  } else if (const auto data = value(termination)) {
    if (std::holds_alternative<std::int64_t>(*data)) whole = as_integer(*data);
    else real = as_number(*data);
  }
  if (!whole && !real) return false;
  const double bound = real ? *real : static_cast<double>(*whole);
  if (bounds == Quantity::quality) return state.best_force_closure && state.best_measure >= bound;
  if (bounds == Quantity::seconds) return state.seconds >= bound;
  const long long quantity = bounds == Quantity::visits  ? state.visits
                             : bounds == Quantity::stall ? state.stall
                                                         : state.evaluations;
  return whole ? quantity >= *whole : static_cast<double>(quantity) >= bound;
}

LimitTable::LimitTable(std::vector<LimitDeclaration> entries)
    : entries_(std::move(entries)), declaration_(declaration_of(checked(entries_))), names_(names_of(entries_)) {}

const LimitDeclaration& LimitTable::entry(Limit limit) const {
  for (const auto& entry : entries_) {
    if (entry.limit == limit) return entry;
  }
  throw std::invalid_argument("'" + limit.name() + "' is not a limit (expected " + join_alternatives(names_.names()) + ")");
}

const LimitTable& production_limit_table() {
  static const LimitTable table({
      {Limit::target, SettingKind::number, "none", "stop once a force-closure set reaches quality Q", Quantity::quality,
       LimitScope::walk, Status::target_reached, false, "the target quality must be a finite number", nullptr,
       &Termination::target_quality},
      {Limit::max_visits, SettingKind::integer, "all",
       "stop each walk after N visited elements, the m initial ones included", Quantity::visits, LimitScope::walk,
       Status::visit_limit, false, "visits per walk", &Termination::max_visits, nullptr},
      {Limit::max_stall, SettingKind::integer, "none", "stop each walk after N visits without improvement",
       Quantity::stall, LimitScope::walk, Status::stalled, false, "visits without improvement", &Termination::max_stall,
       nullptr},
      {Limit::max_evaluations, SettingKind::integer, "none", "stop the whole search after N evaluations",
       Quantity::evaluations, LimitScope::solve, Status::evaluation_limit, false, "", &Termination::max_evaluations,
       nullptr},
      // Any number parses: validate() refuses one that is not positive, in its own words.
      {Limit::time_limit, SettingKind::number, "none", "stop the whole search after S seconds", Quantity::seconds,
       LimitScope::solve, Status::time_limit, true, "the time limit must be a positive number of seconds", nullptr,
       &Termination::time_limit},
  });
  return table;
}

const LimitTable& limit_table() { return scoped_table ? *scoped_table : production_limit_table(); }

const NameTable<Limit>& limit_names() { return limit_table().names(); }

ScopedLimitTable::ScopedLimitTable(std::vector<LimitDeclaration> entries)
    : table_(std::move(entries)), previous_(scoped_table) {
  scoped_table = &table_;
}

ScopedLimitTable::~ScopedLimitTable() { scoped_table = previous_; }

const SettingsDeclaration<Termination>& Termination::declaration() { return limit_table().declaration(); }

std::vector<Limit> Termination::given_limits() const {
  std::vector<Limit> given;
  for (const auto& entry : limit_table().entries()) {
    if (entry.value(*this)) given.push_back(entry.limit);
  }
  return given;
}

std::vector<Limit> walk_limits_and(const std::vector<Limit>& also) {
  std::vector<Limit> limits;
  for (const auto& entry : limit_table().entries()) {
    if (entry.scope == LimitScope::walk || std::find(also.begin(), also.end(), entry.limit) != also.end()) {
      limits.push_back(entry.limit);
    }
  }
  return limits;
}

void require_honoured_limits(const Termination& termination, const std::string& solver,
                             const std::vector<Limit>& honoured) {
  for (const Limit limit : termination.given_limits()) {
    if (std::find(honoured.begin(), honoured.end(), limit) != honoured.end()) continue;
    std::vector<std::string> flags;
    for (const Limit other : honoured) flags.push_back("--" + other.name());
    const std::string honours = flags.empty() ? "it honours no limit" : "it honours " + join_alternatives(flags, "and");
    throw std::invalid_argument("--" + limit.name() + " does not apply to --solver " + solver + " (" + honours + ")");
  }
}

// Messages name each limit by its flag, the word the user typed.
void Termination::validate() const {
  for (const auto& entry : limit_table().entries()) {
    const auto value = entry.value(*this);
    if (!value) continue;
    if (entry.kind == SettingKind::integer) {
      if (as_integer(*value) >= 1) continue;
      throw std::invalid_argument(entry.flag() + (entry.what.empty() ? "" : " (" + entry.what + ")") +
                                  " must be >= 1, got " + std::to_string(as_integer(*value)));
    }
    const double number = as_number(*value);
    if (std::isfinite(number) && (!entry.positive || number > 0.0)) continue;
    throw std::invalid_argument(entry.flag() + ": " + entry.what);
  }
}

std::optional<Status> Termination::budget_exhausted(long long evaluations, double seconds) const {
  if (cancel && cancel->load(std::memory_order_relaxed)) return Status::cancelled;
  SearchState spent;
  spent.evaluations = evaluations;
  spent.seconds = seconds;
  return first_met(*this, spent, LimitScope::solve);
}

std::optional<Status> Termination::should_stop(const SearchState& state) const {
  if (const auto met = first_met(*this, state, LimitScope::walk)) return met;
  return budget_exhausted(state.evaluations, state.seconds);
}

}  // namespace holdfast
