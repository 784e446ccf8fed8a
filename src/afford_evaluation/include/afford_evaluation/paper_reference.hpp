// The paper's Table of labeling results on CAD-120 with ground-truth segmentation (paper.tex,
// "max class" .. "full model"), to print beside ours. Columns: affordance micro P/R, macro P,
// macro R; sub-activity the same; high-level the same. "-" where the paper has no value.
#pragma once

#include <array>
#include <optional>
#include <string>

namespace afford::evaluation {

using PaperRow = std::array<const char*, 9>;

inline std::optional<PaperRow> paper_row(const std::string& name) {
  struct Entry { const char* name; PaperRow values; };
  static const Entry table[] = {
      {"max class", {"65.7 ± 1.0", "65.7 ± 1.0", "8.3 ± 0.0", "29.2 ± 0.2", "29.2 ± 0.2",
                     "10.0 ± 0.0", "10.0 ± 0.0", "10.0 ± 0.0", "10.0 ± 0.0"}},
      {"SVM multiclass (nodes only)", {"75.6 ± 1.8", "40.6 ± 2.4", "37.9 ± 2.0", "58.0 ± 1.2",
                                       "47.0 ± 0.6", "41.6 ± 2.6", "30.6 ± 3.5", "27.4 ± 3.6",
                                       "31.2 ± 3.7"}},
      {"object only", {"86.9 ± 1.0", "72.7 ± 3.8", "63.1 ± 4.3", "-", "-", "-", "59.7 ± 1.8",
                       "56.3 ± 2.2", "58.3 ± 1.9"}},
      {"sub-activity only", {"-", "-", "-", "71.9 ± 0.8", "60.9 ± 2.2", "51.9 ± 0.9",
                             "27.4 ± 5.2", "31.8 ± 6.3", "27.7 ± 5.3"}},
      {"no temporal interactions", {"87.0 ± 0.8", "79.8 ± 3.6", "66.1 ± 1.5", "76.0 ± 0.6",
                                    "74.5 ± 3.5", "66.7 ± 1.4", "81.4 ± 1.3", "83.2 ± 1.2",
                                    "80.8 ± 1.4"}},
      {"no object interactions", {"88.4 ± 0.9", "75.5 ± 3.7", "63.3 ± 3.4", "85.3 ± 1.0",
                                  "79.6 ± 2.4", "74.6 ± 2.8", "80.6 ± 2.6", "81.9 ± 2.2",
                                  "80.0 ± 2.6"}},
      {"full model", {"91.8 ± 0.4", "90.4 ± 2.5", "74.2 ± 3.1", "86.0 ± 0.9", "84.2 ± 1.3",
                      "76.9 ± 2.6", "84.7 ± 2.4", "85.3 ± 2.0", "84.2 ± 2.5"}},
  };
  for (const auto& e : table)
    if (name == e.name) return e.values;
  return std::nullopt;
}

}  // namespace afford::evaluation
