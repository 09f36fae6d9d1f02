#include "experiments/paper_results.h"

#include <cmath>

namespace grasptune {

const std::vector<PaperTable>& PaperTables() {
  // Transcribed from the paper: Table 3 (DA-TEST, view 0), Table 5 (DV-TEST
  // first phase, class PG) and Table 6 (DV-TEST second phase, no E_SEL).
  static const std::vector<PaperTable> tables = {
      {"DA-TEST", "Table 3", {{"PG", 0, 0.24, 20.1, 27, 3}, {"WH", 0, 0.12, 11.7, 19, 9}}},
      {"DV-TEST-1", "Table 5",
       {{"PG", -80, 0.03, 12.1, 14, 0},
        {"PG", -60, 0.08, 16.5, 23, 0},
        {"PG", -40, 0.19, 23.6, 37, 0},
        {"PG", -20, 0.06, 14.9, 21, 0},
        {"PG", 0, 0.02, 9.1, 9, 0},
        {"PG", 20, 0.04, 12.4, 15, 0},
        {"PG", 40, 0.2, 25.2, 38, 1},
        {"PG", 60, 0.08, 15.9, 24, 0},
        {"PG", 80, 0.13, 21.2, 30, 1}}},
      {"DV-TEST-2", "Table 6",
       {{"PG", -60, 1.47, 114.5, 46, std::nullopt},
        {"PG", -20, 0.42, 59.8, 28, std::nullopt},
        {"PG", 20, 1.69, 119, 58, std::nullopt},
        {"PG", 60, 2.22, 137.5, 65, std::nullopt}}},
  };
  return tables;
}

const PaperTable* FindPaperTable(const std::string& experiment) {
  for (const auto& t : PaperTables())
    if (t.experiment == experiment) return &t;
  return nullptr;
}

const PaperRow* FindPaperRow(const std::string& experiment, const std::string& grasp_class, double view) {
  const PaperTable* t = FindPaperTable(experiment);
  if (!t) return nullptr;
  for (const auto& r : t->rows)
    if (r.grasp_class == grasp_class && std::abs(r.view - view) < 1e-6) return &r;
  return nullptr;
}

}  // namespace grasptune
