// `facestudy analyze --ratings FILE`: a table of ratings (ACR, DCR, sliders) analysed as
// analysis/study/ratings.h describes.
#include <algorithm>
#include <chrono>
#include <cstdio>
#include <set>

#include "analysis/report/mos_figure.h"
#include "analysis/study/rating_screening.h"
#include "analysis/study/ratings.h"
#include "cmd/commands.h"
#include "facestudy/common/atomic_output.h"
#include "facestudy/common/input_error.h"

namespace facestudy::cli {

namespace {

// BT.500's screening, and with a reference on a 0-100 scale MUSHRA's too.
std::vector<study::ObserverScreening> Screen(const study::RatingsTable& t,
                                             const std::string& reference) {
  std::vector<study::ObserverScreening> s = study::ScreenObserversBt500(t);
  double lo = 1e300, hi = -1e300;
  for (const study::Rating& r : t.ratings) lo = std::min(lo, r.value), hi = std::max(hi, r.value);
  if (!reference.empty() && lo >= 0 && hi <= 100 && hi - lo > 10) {
    const std::vector<study::ObserverScreening> m = study::ScreenObserversMushra(t, reference);
    s.insert(s.end(), m.begin(), m.end());
  }
  return s;
}

}  // namespace

void AnalyzeRatings(const std::string& file, const std::string& reference, const std::string& out,
                    bool exclusions) {
  const auto start = std::chrono::steady_clock::now();
  const study::RatingsTable all = study::ReadRatings(file);
  if (!reference.empty() &&
      std::find(all.conditions.begin(), all.conditions.end(), reference) == all.conditions.end())
    throw InputError("--reference", 0, "'" + reference + "' is no condition of " + file);
  const std::vector<study::ObserverScreening> screening = Screen(all, reference);
  const study::RatingsTable t = exclusions ? study::WithoutRejected(all, screening) : all;
  const std::vector<study::Mos> mos = study::MeanOpinionScores(t);
  const std::vector<study::RatingsModel> models = study::FitRatingModels(t);
  AtomicFolder folder(out, "ratings.md");  // whole, or not at all
  std::string screened = study::WriteScreening(screening, exclusions, folder.staging());
  if (!reference.empty())
    screened = study::WriteDifferences(study::DifferencesToReference(t, reference), reference,
                                       folder.staging()) +
               screened;
  const std::string text = study::WriteRatingsResults(t, mos, models, folder.staging(), screened);
  report::WriteMosFigure(t, mos, folder.staging() / "mos");
  folder.Commit();
  int rejected = 0;
  std::set<std::pair<std::string, std::string>> out_of;  // (question, observer), once
  for (const study::ObserverScreening& x : screening)
    if (x.rejected && out_of.insert({x.question, x.participant}).second) ++rejected;
  std::set<std::string> participants, items;
  for (const study::Rating& r : t.ratings) participants.insert(r.participant), items.insert(r.item);
  const double ms =
      std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - start).count();
  std::printf(
      "%zu ratings, %zu participants, %zu items, %zu conditions (screening: %d "
      "observer(s) rejected%s)\n\n%s\nwrote mos.csv, mos_items.csv, model.csv, "
      "screening.csv, mos.png and ratings.md to %s in %.0f ms\n",
      t.ratings.size(), participants.size(), items.size(), t.conditions.size(), rejected,
      rejected == 0 ? ""
      : exclusions  ? ", left out"
                    : ", kept",
      text.c_str(), out.c_str(), ms);
}

}  // namespace facestudy::cli
