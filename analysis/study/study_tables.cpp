#include "analysis/study/study_tables.h"

#include "facestudy/formats/stimulus_manifest.h"
#include "facestudy/formats/weights_table.h"

namespace facestudy::study {

std::optional<WeightCourses> ReadWeightCourses(const std::filesystem::path& manifest,
                                               const std::string& expression) {
  const formats::StimulusManifest m = formats::ReadStimulusManifest(manifest);
  const formats::ManifestExpression* e = m.Find(expression);
  if (!e || e->weights.count("A") == 0 || e->weights.count("B") == 0) return std::nullopt;
  const std::string &file_a = e->weights.at("A"), &file_b = e->weights.at("B");
  const auto dir = manifest.parent_path();
  if (file_a.empty() || file_b.empty() || !std::filesystem::exists(dir / file_a) ||
      !std::filesystem::exists(dir / file_b))
    return std::nullopt;
  WeightCourses w;
  w.expression = expression;
  for (const bool is_a : {true, false}) {
    const formats::WeightsTable t = formats::ReadWeightsCsv(dir / (is_a ? file_a : file_b));
    (is_a ? w.labels_a : w.labels_b) = t.labels;
    auto& cols = is_a ? w.a : w.b;  // K x F, from the table's F x K
    cols.assign(t.labels.size(), std::vector<double>(t.weights.size()));
    for (size_t f = 0; f < t.weights.size(); ++f)
      for (size_t k = 0; k < t.labels.size(); ++k) cols[k][f] = t.weights[f][k];
    if (is_a) w.time_s = t.time_s;
  }
  return w;
}

}  // namespace facestudy::study
