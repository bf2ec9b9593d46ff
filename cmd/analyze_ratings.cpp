// `facestudy analyze --ratings FILE`: a table of ratings (ACR, DCR, sliders) analysed as
// analysis/study/ratings.h describes.
#include <chrono>
#include <cstdio>
#include <set>

#include "analysis/report/mos_figure.h"
#include "analysis/study/rating_screening.h"
#include "analysis/study/ratings.h"
#include "cmd/commands.h"
#include "facestudy/common/atomic_output.h"

namespace facestudy::cli {

void AnalyzeRatings(const std::string& file, const std::string& out, bool exclusions) {
  const auto start = std::chrono::steady_clock::now();
  const study::RatingsTable all = study::ReadRatings(file);
  const std::vector<study::ObserverScreening> screening = study::ScreenObserversBt500(all);
  const study::RatingsTable t = exclusions ? study::WithoutRejected(all, screening) : all;
  const std::vector<study::Mos> mos = study::MeanOpinionScores(t);
  const std::vector<study::RatingsModel> models = study::FitRatingModels(t);
  AtomicFolder folder(out, "ratings.md");  // whole, or not at all
  const std::string screened = study::WriteScreening(screening, exclusions, folder.staging());
  const std::string text = study::WriteRatingsResults(t, mos, models, folder.staging(), screened);
  report::WriteMosFigure(t, mos, folder.staging() / "mos");
  folder.Commit();
  int rejected = 0;
  for (const study::ObserverScreening& x : screening) rejected += x.rejected;
  std::set<std::string> participants, items;
  for (const study::Rating& r : t.ratings) participants.insert(r.participant), items.insert(r.item);
  const double ms =
      std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - start).count();
  std::printf(
      "%zu ratings, %zu participants, %zu items, %zu conditions (BT.500 screening: %d "
      "observer(s) rejected%s)\n\n%s\nwrote mos.csv, mos_items.csv, model.csv, "
      "screening.csv, mos.png and ratings.md to %s in %.0f ms\n",
      t.ratings.size(), participants.size(), items.size(), t.conditions.size(), rejected,
      rejected == 0 ? ""
      : exclusions  ? ", left out"
                    : ", kept",
      text.c_str(), out.c_str(), ms);
}

}  // namespace facestudy::cli
