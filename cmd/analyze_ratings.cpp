// `facestudy analyze --ratings FILE`: a table of ratings (ACR, DCR, sliders) analysed as
// analysis/study/ratings.h describes.
#include <chrono>
#include <cstdio>
#include <set>

#include "analysis/study/ratings.h"
#include "cmd/commands.h"
#include "facestudy/common/atomic_output.h"

namespace facestudy::cli {

void AnalyzeRatings(const std::string& file, const std::string& out) {
  const auto start = std::chrono::steady_clock::now();
  const study::RatingsTable t = study::ReadRatings(file);
  const std::vector<study::Mos> mos = study::MeanOpinionScores(t);
  const std::vector<study::RatingsModel> models = study::FitRatingModels(t);
  AtomicFolder folder(out, "ratings.md");  // whole, or not at all
  const std::string text = study::WriteRatingsResults(t, mos, models, folder.staging());
  folder.Commit();
  std::set<std::string> participants, items;
  for (const study::Rating& r : t.ratings) participants.insert(r.participant), items.insert(r.item);
  const double ms =
      std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - start).count();
  std::printf(
      "%zu ratings, %zu participants, %zu items, %zu conditions\n\n%s\nwrote mos.csv, "
      "mos_items.csv, model.csv and ratings.md to %s in %.0f ms\n",
      t.ratings.size(), participants.size(), items.size(), t.conditions.size(), text.c_str(),
      out.c_str(), ms);
}

}  // namespace facestudy::cli
