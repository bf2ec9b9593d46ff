#pragma once
// A simulated study's model checked against a published one: for each statistic the
// published value, the value of this study, and the 95 % range of the same statistic
// over many simulated studies of the same model and design (the demo's check of the
// observer model against Curio et al. 2006). A table and a figure in the report, and
// `observer_check` in results.json.

#include <filesystem>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "analysis/report/report_document.h"

namespace facestudy::report {

struct ModelCheckRow {
  std::string key, label;                // results.json key; for people
  double paper = 0, ours = 0;            // the published value; this study's (NaN: undefined)
  double low = 0, median = 0, high = 0;  // 2.5 %, 50 %, 97.5 % over the simulated studies
  int studies = 0;                       // simulated studies with a finite value
  bool inside = false;                   // paper in [low, high]
  bool fitted = false;                   // a target of the model's fit
};

struct ModelCheck {
  std::string model;     // what was simulated, one sentence
  std::string compared;  // the source of the published values
  std::vector<ModelCheckRow> rows;
};

nlohmann::json ModelCheckJson(const ModelCheck& check);

// The check as plain text: one line per statistic, and how many lie inside.
std::string ModelCheckText(const ModelCheck& check);

// A section of `doc` (a table and model_check.png / .svg, written to `dir`).
void AddModelCheckReport(const ModelCheck& check, const std::filesystem::path& dir, Document& doc,
                         int* files);

}  // namespace facestudy::report
