// summary.md: the report in Markdown, each table beside its figures.
#pragma once

#include "report/figures.h"
#include "report/run_report.h"

#include <harness/run_log.h>

#include <string>
#include <vector>

namespace holdfast::report {

// The summary's title: the sweep's name, or for a sweep of flags alone (no name) its models and
// solver labels ("square.xy, lshape.xy by swap, anneal").
std::string report_title(const harness::RunLog& log);

// `baseline_log` is null without a baseline.
std::string summary_markdown(const harness::RunLog& log, const harness::RunLog* baseline_log,
                             const ReportOptions& options, const ReportOutcome& outcome,
                             const std::vector<Figure>& figures);

}  // namespace holdfast::report
