#include "runner/simulate/power_study.h"

#include <charconv>
#include <chrono>

#include "analysis/report/line_plot.h"
#include "facestudy/common/atomic_output.h"
#include "facestudy/common/input_error.h"
#include "facestudy/common/number_text.h"
#include "facestudy/common/option_field.h"
#include "facestudy/common/text_fields.h"
#include "runner/simulate/observer_file.h"
#include "runner/simulate/rating_power.h"

namespace facestudy::simulate {

namespace fs = std::filesystem;

namespace {

const std::string& Limits() {
  static const std::string text = " (2 to " + std::to_string(kMaxStudyParticipants) + ", at most " +
                                  std::to_string(kMaxSampleSizes) + " sizes)";
  return text;
}

// A whole number written in decimal digits only (an optional sign), nothing after it.
bool StrictInteger(std::string_view text, long long* value) {
  const auto [end, ec] = std::from_chars(text.data(), text.data() + text.size(), *value);
  return ec == std::errc() && end == text.data() + text.size() && !text.empty();
}

struct Problem {
  std::string field, text;
};

std::optional<Problem> FirstProblem(const PowerStudyOptions& o) {
  const PowerOptions& p = o.power;
  if (p.participants.empty() || p.participants.size() > static_cast<size_t>(kMaxSampleSizes))
    return Problem{"participants", std::to_string(p.participants.size()) +
                                       " sample sizes are out of range" + Limits()};
  for (int n : p.participants)
    if (n < 2 || n > kMaxStudyParticipants)
      return Problem{"participants", "'" + std::to_string(n) + "' is out of range" + Limits()};
  if (p.simulations < 1 || p.simulations > kMaxPowerSimulations)
    return Problem{"simulations", "must be 1 to " + std::to_string(kMaxPowerSimulations)};
  if (!(p.alpha > 0 && p.alpha < 1)) return Problem{"alpha", "must lie between 0 and 1"};
  long long total = 0;
  for (int n : p.participants) total += static_cast<long long>(n) * p.simulations;
  if (total > kMaxSimulatedInPowerRun)
    return Problem{"simulations", "asks for " + std::to_string(total) +
                                      " simulated participants in all (sample sizes x "
                                      "simulations), over the limit of 100,000,000"};
  return std::nullopt;
}

std::string PadRight(std::string s, size_t width) {
  if (s.size() < width) s.append(width - s.size(), ' ');
  return s;
}

std::string PadLeft(const std::string& s, size_t width) {
  return s.size() < width ? std::string(width - s.size(), ' ') + s : s;
}

// The columns of `summary.table` before the per-test ones.
size_t OverallColumns(const PowerStudySummary& summary) {
  return summary.model == PowerModel::kPaper ? 2 : 1;
}

// The fitted observer beside the built-in one, as `facestudy power --pilot` prints it: a
// column per question in a design of several.
std::string PilotText(const PilotPowerReport& pilot) {
  const ObserverModel built_in;
  const bool several = pilot.fits.size() > 1;
  std::string spread;
  for (size_t q = 0; q < pilot.fits.size(); ++q)
    spread += (q ? ", " : "") + (several ? pilot.questions[q] + " " : "") +
              NumberText("%.3f", pilot.participant_sd[q]);
  std::string s = "pilot: " + std::to_string(pilot.participants) + " participants, " +
                  std::to_string(pilot.trials) +
                  " trials of the design; spread between participants " + spread +
                  " log-odds (SD)\n";
  std::string header = PadRight("parameter", 22) + " " + PadLeft("built-in", 10);
  for (size_t q = 0; q < pilot.fits.size(); ++q)
    header += " " + PadLeft(several ? pilot.questions[q] : "pilot", 10);
  s += "\nthe observer model fitted to the pilot (observer.toml; " +
       pilot.fits.front().glmm.BriefReport() + ")\n" + header + "\n";
  auto row = [&](const std::string& name, double a, auto value) {
    std::string r = PadRight(name, 22) + " " + NumberText("%10.4f", a);
    for (const PilotObserverFit& fit : pilot.fits) r += " " + NumberText("%10.4f", value(fit));
    return r + "\n";
  };
  for (const std::string& c : pilot.fits.front().conditions)
    s += row("worth " + c, 0.0, [&](const PilotObserverFit& f) { return f.model.worth.at(c); });
  s += row("bias_sd", built_in.bias_sd, [](const PilotObserverFit& f) { return f.model.bias_sd; });
  s += row("side_sd", built_in.side_sd, [](const PilotObserverFit& f) { return f.model.side_sd; });
  s += PadRight("lapse", 22) + " " + NumberText("%10.4f", built_in.lapse) + " 0 (in the worths)\n";
  return s + "\n";
}

// The power table as printed: a header, then per sample size the overall powers to 3
// decimals and each test's to 2.
std::string TableText(const PowerStudySummary& summary) {
  const size_t overall = OverallColumns(summary);
  std::string s = PadRight("participants", 14) + " " + PadLeft("ANOVA", 8) + " " +
                  PadLeft("any", 8) + "  per expression\n";
  if (overall == 1) {
    s = PadRight("participants", 14) + " " + PadLeft("all", 8) +
        (summary.model == PowerModel::kRater ? "  per condition against " + summary.base + " ("
                                             : "  per pair of conditions (");
    for (size_t k = 0; k < summary.labels.size(); ++k) s += (k ? ", " : "") + summary.labels[k];
    s += ")\n";
  }
  const formats::PowerTable& t = summary.table;
  for (size_t i = 0; i < t.participants.size(); ++i) {
    s += PadRight(std::to_string(t.participants[i]), 14);
    for (size_t c = 0; c < t.power[i].size(); ++c)
      s += c < overall ? " " + ReportNumber("%8.3f", t.power[i][c]) + (c + 1 == overall ? " " : "")
                       : " " + ReportNumber("%.2f", t.power[i][c]);
    s += "\n";
  }
  return s;
}

PowerStudySummary PaperStudy(const protocol::Protocol& p, const PowerOptions& o) {
  PowerStudySummary s;
  s.table.columns = {"anova", "any_expression"};
  for (const protocol::Pair& pair : p.pairs)
    s.table.columns.push_back(pair.expression), s.labels.push_back(pair.expression);
  for (const PowerPoint& pt : EstimatePower(p, o)) {
    s.table.participants.push_back(pt.participants);
    s.table.power.push_back({pt.anova_power, pt.any_expression_power});
    s.table.power.back().insert(s.table.power.back().end(), pt.expression_power.begin(),
                                pt.expression_power.end());
  }
  return s;
}

PowerStudySummary PairStudy(const protocol::Protocol& p, const std::vector<PilotModel>& models,
                            const PowerOptions& o) {
  PowerStudySummary s;
  s.table.columns = {"all_pairs"};
  for (const PilotModel& m : models)
    for (const auto& [first, second] : m.condition_pairs) {
      const std::string q = m.question.empty() ? "" : m.question + ":";
      s.table.columns.push_back(q + first + "_vs_" + second);
      s.labels.push_back((m.question.empty() ? "" : m.question + ": ") + first + " / " + second);
    }
  for (const PilotPowerPoint& pt : EstimatePilotPower(p, models, o)) {
    s.table.participants.push_back(pt.participants);
    s.table.power.push_back({pt.all_pairs_power});
    s.table.power.back().insert(s.table.power.back().end(), pt.pair_power.begin(),
                                pt.pair_power.end());
  }
  return s;
}

// A rating design's power study (rating_power.h).
PowerStudySummary RatingStudy(const protocol::Protocol& p, const PowerOptions& o) {
  const RatingPower r = EstimateRatingPower(p, o);
  PowerStudySummary s;
  s.base = r.conditions.front();
  s.table.columns = {"all_conditions"};
  for (const std::string& q : r.questions)
    for (size_t c = 1; c < r.conditions.size(); ++c) {
      const bool several = r.questions.size() > 1;
      s.table.columns.push_back((several ? q + ":" : "") + r.conditions[c] + "_vs_" + s.base);
      s.labels.push_back((several ? q + ": " : "") + r.conditions[c]);
    }
  for (const RatingPowerPoint& pt : r.points) {
    s.table.participants.push_back(pt.participants);
    s.table.power.push_back({pt.all_power});
    s.table.power.back().insert(s.table.power.back().end(), pt.power.begin(), pt.power.end());
  }
  return s;
}

// The design's question ids, "" for a design of one (its columns keep their names).
std::vector<std::string> QuestionIds(const protocol::Protocol& p) {
  const std::vector<protocol::Question> asked = p.design.Asked();
  if (asked.size() == 1) return {""};
  std::vector<std::string> ids;
  for (const protocol::Question& q : asked) ids.push_back(q.id);
  return ids;
}

// The power models of a pilot, one per question, and what it told.
std::vector<PilotModel> PilotModels(const std::vector<formats::Trial>& pilot,
                                    const protocol::Protocol& p, const std::string& file,
                                    PilotPowerReport* report) {
  report->file = file;
  report->questions = QuestionIds(p);
  std::vector<PilotModel> models;
  for (const std::string& q : report->questions) {
    const std::vector<formats::Trial> answers =
        PilotAnswers(pilot, p, q.empty() ? p.design.Asked().front().id : q, file);
    models.push_back(FitPilot(answers, p, file));
    models.back().question = q;
    report->participant_sd.push_back(models.back().participant_sd);
    report->fits.push_back(FitPilotObserver(answers, p, file));
  }
  report->participants = models.front().participants;
  report->trials = models.front().trials;
  report->observer = report->fits.front();
  for (size_t q = 1; q < report->fits.size(); ++q)
    report->observer.model.question_worth[report->questions[q]] = report->fits[q].model.worth;
  return models;
}

void WriteFigure(const PowerStudySummary& s, const fs::path& path) {
  const std::string studies = " (" + std::to_string(s.simulations) + " studies per n)";
  const char* title = s.model == PowerModel::kPaper   ? "power by simulation"
                      : s.model == PowerModel::kPilot ? "power from the pilot"
                                                      : "power from the observer model";
  report::Panel panel{title + studies, "participants", "power", {}};
  const size_t overall = OverallColumns(s);
  panel.series.push_back({s.model == PowerModel::kPaper ? "RM ANOVA" : "every pair", {}, {}});
  for (const std::string& label : s.labels) panel.series.push_back({label, {}, {}});
  const formats::PowerTable& t = s.table;
  for (size_t i = 0; i < t.participants.size(); ++i) {
    for (size_t k = 0; k < panel.series.size(); ++k) {
      panel.series[k].x.push_back(t.participants[i]);
      panel.series[k].y.push_back(t.power[i][k == 0 ? 0 : overall + k - 1]);
    }
  }
  report::WriteLinePanels({panel}, path, 1000, 600);
}

std::string ObserverComment(const PilotPowerReport& pilot) {
  const PilotObserverFit& fit = pilot.observer;
  std::string further;
  for (size_t q = 1; q < pilot.questions.size(); ++q)
    further += "\n[worth." + pilot.questions[q] + "] from the GLMM of the answers to " +
               pilot.questions[q] + " (" + pilot.fits[q].glmm.BriefReport() + ");";
  const std::string first =
      pilot.questions.size() > 1 ? " of the answers to " + pilot.questions.front() : "";
  return "Fitted by `facestudy power --pilot " + pilot.file +
         "`: " + std::to_string(fit.participants) + " participants, " + std::to_string(fit.trials) +
         " trials.\nWorths and bias_sd (participant SD) from the Bradley-Terry GLMM" + first +
         " (" + fit.glmm.BriefReport() + ");" + further +
         "\nside_sd from the spread of left presses; lapse 0 (the GLMM's worths hold the\n"
         "pilot's lapses already); reaction times are the built-in values.";
}

}  // namespace

std::vector<int> ParseSampleSizes(const std::string& text) {
  const std::string field = OptionField("participants");
  std::vector<int> out;
  if (text.find(':') != std::string::npos) {
    const std::vector<std::string_view> f = SplitFields(text, ':');
    long long a = 0, b = 0, c = 1;
    if (f.size() < 2 || f.size() > 3 || !StrictInteger(f[0], &a) || !StrictInteger(f[1], &b) ||
        (f.size() == 3 && !StrictInteger(f[2], &c)) || c <= 0 || a < 2 || b < a ||
        b > kMaxStudyParticipants || (b - a) / c + 1 > kMaxSampleSizes)
      throw InputError(field, 0, "'" + text + "' is not FROM:TO:STEP" + Limits());
    for (long long n = a; n <= b; n += c) out.push_back(static_cast<int>(n));
    return out;
  }
  for (long long n : ParseIntegerList(text, field, "sample size", 2, kMaxStudyParticipants))
    out.push_back(static_cast<int>(n));
  if (out.empty() || out.size() > static_cast<size_t>(kMaxSampleSizes))
    throw InputError(field, 0, "'" + text + "' is out of range" + Limits());
  return out;
}

PowerModel ChoosePowerModel(const protocol::Protocol& protocol, bool has_pilot) {
  if (protocol.design.ratings()) return PowerModel::kRater;
  if (has_pilot) return PowerModel::kPilot;
  const std::vector<std::pair<std::string, std::string>> paper{{"A", "B"}};
  return protocol.condition_pairs == paper ? PowerModel::kPaper : PowerModel::kObserver;
}

bool PowerStudyOptions::IsValid(std::string* error) const {
  const std::optional<Problem> p = FirstProblem(*this);
  if (p && error) *error = OptionField(p->field) + ": " + p->text;
  return !p;
}

std::string PowerStudySummary::BriefReport() const {
  std::string s = pilot ? PilotText(*pilot) : "";
  s += TableText(*this);
  s += "SIMULATED studies (not real data): " + std::to_string(simulations) + " per sample size, " +
       NumberText("%.2f", seconds) + " s\n";
  if (!csv.empty()) s += "wrote " + csv.string() + "\n";
  return s;
}

PowerStudySummary PowerStudy(const protocol::Protocol& protocol, const PowerOptions& options,
                             const std::vector<formats::Trial>* pilot,
                             const std::string& pilot_file) {
  PowerStudySummary s;
  const PowerModel model = ChoosePowerModel(protocol, pilot != nullptr);
  if (model == PowerModel::kRater && pilot)
    throw InputError(pilot_file, 0,
                     "a pilot's trials hold choices between clips; this protocol's design "
                     "rates them (leave out the pilot: its raters come from the observer "
                     "model's [rater] table)");
  if (model == PowerModel::kRater) {
    s = RatingStudy(protocol, options);
  } else if (model == PowerModel::kPaper) {
    s = PaperStudy(protocol, options);
  } else if (model == PowerModel::kObserver) {
    std::vector<PilotModel> models;
    const std::vector<protocol::Question> asked = protocol.design.Asked();
    for (const protocol::Question& q : asked) {
      models.push_back(ObserverPowerModel(ForQuestion(options.model, q.id), protocol));
      if (asked.size() > 1) models.back().question = q.id;
    }
    s = PairStudy(protocol, models, options);
  } else {
    PilotPowerReport report;
    const std::vector<PilotModel> models = PilotModels(*pilot, protocol, pilot_file, &report);
    s = PairStudy(protocol, models, options);
    s.pilot = std::move(report);
  }
  s.model = model;
  s.simulations = options.simulations;
  return s;
}

void WritePowerStudy(const PowerStudySummary& summary, const fs::path& dir) {
  if (summary.pilot)
    WriteObserverModel(summary.pilot->observer.model, dir / "observer.toml",
                       ObserverComment(*summary.pilot));
  formats::WritePowerTable(summary.table, dir / "power.csv");
  WriteFigure(summary, dir / "power.png");
}

PowerStudySummary RunPowerStudy(const PowerStudyOptions& options, const fs::path& out) {
  if (const std::optional<Problem> p = FirstProblem(options))
    throw InputError(OptionField(p->field), 0, p->text);
  protocol::Protocol p = protocol::ReadProtocol(options.protocol);
  protocol::ResolvePairs(p, options.stimuli);
  const auto t0 = std::chrono::steady_clock::now();
  AtomicFolder folder(out, "power.csv");  // refused before the work, written whole after
  PowerStudySummary s;
  PowerOptions power = options.power;
  if (p.design.ratings() && !options.simulations_chosen)
    power.simulations = kRatingPowerSimulations;
  if (!options.qualities.empty() && !p.design.ratings())
    throw InputError(OptionField("quality"), 0,
                     "qualities are for rating designs; this design asks for choices");
  power.model.rater = WithQualities(options.qualities, p, power.model.rater);
  if (options.pilot.empty()) {
    s = PowerStudy(p, power);
  } else {
    const std::vector<formats::Trial> pilot = formats::ReadTrials(options.pilot);
    s = PowerStudy(p, options.power, &pilot, options.pilot.string());
  }
  WritePowerStudy(s, folder.staging());
  folder.Commit();
  s.csv = out / "power.csv";
  s.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  return s;
}

}  // namespace facestudy::simulate
