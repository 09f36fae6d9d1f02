#pragma once
// The paper's own figures (Tables 3, 5 and 6), to print beside ours.
#include <optional>
#include <string>
#include <vector>

namespace grasptune {

struct PaperRow {
  std::string grasp_class;
  double view = 0;
  double rms = 0;
  double enorm_mean = 0, enorm_std = 0;  // degrees
  std::optional<double> esel_pct;        // Table 6 reports no E_SEL
};

struct PaperTable {
  std::string experiment;  // "DA-TEST", "DV-TEST-1", "DV-TEST-2"
  std::string caption;     // "Table 3", ...
  std::vector<PaperRow> rows;
};

const std::vector<PaperTable>& PaperTables();
// nullptr when the paper has no such table or row.
const PaperTable* FindPaperTable(const std::string& experiment);
const PaperRow* FindPaperRow(const std::string& experiment, const std::string& grasp_class, double view);

}  // namespace grasptune
