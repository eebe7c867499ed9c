// The report's CSV tables, one function per file (reports/README.md documents the columns).
#pragma once

#include "report/run_report.h"

#include <string>
#include <vector>

namespace holdfast::report {

std::string cases_csv(const std::vector<CaseRow>& cases);             // cases.csv
std::string labels_csv(const std::vector<LabelRow>& labels);          // table.csv
std::string drops_csv(const std::vector<Drop>& drops);                // monotonicity.csv
std::string gaps_csv(const std::vector<GapRow>& gaps);                // gaps.csv
std::string spread_csv(const std::vector<SpreadRow>& spread);         // across_models.csv
std::string starts_csv(const std::vector<StartWins>& starts);         // starts.csv
std::string targets_csv(const std::vector<TargetRow>& targets);       // time_to_target.csv
std::string baseline_csv(const std::vector<BaselineRow>& rows);       // baseline.csv
std::string findings_csv(const std::vector<Finding>& findings);       // findings.csv

}  // namespace holdfast::report
