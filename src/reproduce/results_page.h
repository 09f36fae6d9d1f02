#pragma once
// results.md, the page of `grasptune reproduce` that docs/results.md is a
// copy of: how the run was made, what the methods and measures are, and per
// (data set, experiment) one row per method, means over the test sets. It
// depends only on the options and the code (no timings, no machine), so a
// rerun of the same commit writes the same bytes.
#include <string>
#include <vector>

#include "reproduce/reproduce_report.h"

namespace grasptune {

// The title and the parts that do not depend on the run's figures: what
// scripts/check_results_page.py compares with the committed copy.
std::string ResultsPageText(const ReportContext& ctx, const std::string& split,
                            const std::vector<ReproduceDataset>& datasets, const std::vector<ReproduceEntry>& entries);

}  // namespace grasptune
