// `facestudy analyze --ratings FILE`: a table of ratings (ACR, DCR, sliders) analysed as
// analysis/study/ratings.h describes.
#include <algorithm>
#include <chrono>
#include <cstdio>
#include <set>

#include "analysis/report/mos_figure.h"
#include "analysis/report/ratings_json.h"
#include "analysis/report/ratings_report.h"
#include "analysis/study/rating_consistency.h"
#include "analysis/study/rating_screening.h"
#include "analysis/study/rating_subjects.h"
#include "analysis/study/ratings.h"
#include "cmd/commands.h"
#include "facestudy/common/atomic_output.h"
#include "facestudy/common/csv.h"
#include "facestudy/common/input_error.h"

namespace facestudy::cli {

void AnalyzeRatings(const std::string& file, const std::string& reference, const std::string& out,
                    bool exclusions) {
  AnalyzeRatingsTable(study::ReadRatings(file), reference, out, exclusions);
}

void AnalyzeRatingsTable(const study::RatingsTable& all, const std::string& given,
                         const std::string& out, bool exclusions) {
  const auto start = std::chrono::steady_clock::now();
  const std::string& reference = given.empty() ? all.reference : given;  // the study's own
  const std::string& file = all.file;
  if (!reference.empty() &&
      std::find(all.conditions.begin(), all.conditions.end(), reference) == all.conditions.end())
    throw InputError("--reference", 0, "'" + reference + "' is no condition of " + file);
  const std::vector<study::ObserverScreening> screening = study::ScreenObservers(all, reference);
  const study::RatingsTable t = exclusions ? study::WithoutRejected(all, screening) : all;
  const std::vector<study::Mos> mos = study::MeanOpinionScores(t);
  const std::vector<study::RatingsModel> models = study::FitRatingModels(t);
  AtomicFolder folder(out, "ratings.md");  // whole, or not at all
  std::string screened = study::WriteScreening(screening, exclusions, folder.staging());
  WriteFileAtomically(folder.staging() / "exclusions.csv",
                      FormatCsv(study::ScreeningExclusionRows(screening)));
  report::RatingsReportInput in{&t, mos, {}, reference, models, screening, exclusions, {}};
  if (!reference.empty()) {
    in.differences = study::DifferencesToReference(t, reference);
    screened = study::WriteDifferences(in.differences, reference, folder.staging()) + screened;
  }
  in.subjects = study::FitSubjectModels(t);
  screened += study::WriteSubjectModels(in.subjects, folder.staging());
  in.consistency = study::RatingConsistency(t);
  screened += study::WriteConsistency(in.consistency, folder.staging());
  const std::string text = study::WriteRatingsResults(t, mos, models, folder.staging(), screened);
  report::WriteMosFigure(t, mos, folder.staging() / "mos");
  report::WriteRatingsReport(in, folder.staging());
  report::WriteRatingsJson(in, folder.staging());
  folder.Commit();
  int rejected = 0;
  std::set<std::pair<std::string, std::string>> out_of;  // (question, observer), once
  for (const study::ObserverScreening& x : screening)
    if (x.rejected && out_of.insert({x.question, x.participant}).second) ++rejected;
  std::set<std::string> participants, items;
  for (const study::Rating& r : t.ratings) participants.insert(r.participant), items.insert(r.item);
  const double ms =
      std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - start).count();
  std::string consistency = study::ConsistencySummary(in.consistency);
  if (!consistency.empty()) consistency += "\n";
  std::printf(
      "%zu ratings, %zu participants, %zu items, %zu conditions (screening: %d "
      "observer(s) rejected%s)\n\n%s%s\nwrote results.json, mos.csv, mos_items.csv, model.csv, "
      "screening.csv, exclusions.csv, subject_model.csv, %smos.png, ratings.md, report.html "
      "and report.md to %s in %.0f ms\n",
      t.ratings.size(), participants.size(), items.size(), t.conditions.size(), rejected,
      rejected == 0 ? ""
      : exclusions  ? ", left out"
                    : ", kept",
      text.c_str(), consistency.c_str(), in.consistency.empty() ? "" : "consistency.csv, ",
      out.c_str(), ms);
}

}  // namespace facestudy::cli
