#pragma once
// Simulated participants for the 2AFC preference task: a documented, seeded observer
// model run through the real schedule and store (data-only; the window-driven variant
// waits for the presenter).
//
// Observer i prefers A with probability
//   P(A) = lapse / 2 + (1 - lapse) * logistic(intercept + bias_i
//            + movies_slope * (exp_animated_movies_i - 3) + speed_slope * z(head speed)
//            + duration_slope * z(duration) + mesh_slope * z(mesh difference))
// where each z is the expression's metric standardised over the protocol's pairs (the
// paper's findings: head motion masks the difference, a longer clip shows it for longer)
// and bias_i ~ N(0, bias_sd). A side bias s_i ~ N(0, side_sd) adds to the logit of
// pressing left. Reaction times are ex-Gaussian: N(rt_mu, rt_sigma) + Exp(rt_tau) s.
// The questionnaire: ratings 1-5 are rounded N(centre, 1), the centre 2 for women and
// 2 + games_gap (3D games) or 2 + graphics_gap (computer graphics) for men; facial
// animation N(1.6, 1) and animated movies N(3, 1) for both.
//
// The defaults are fitted to the paper's statistics by simulated moments
// (`facestudy observer fit`, runner/simulate/observer_fit.h; docs/observer.md).
//
// In a design of other conditions, observer i prefers condition a (the pair's first) to
// condition b with
//   P(a) = lapse / 2 + (1 - lapse) * logistic(worth_a - worth_b + bias_i)
// (a Bradley-Terry observer as the Bradley-Terry GLMM has it, bias_i its participant
// intercept; worth in log-odds, 0 for a condition the model does not name), except for
// the pair A against B, which keeps the model above.
//
// Questionnaire items: one the model's `answers` declares (the observer file's
// [answers.ITEM] tables) is answered from that distribution (answer_distribution.h);
// any other as SimulatedAnswer says. A declared answer is stored as it is drawn: the
// paper's model above keeps its own ratings (exp_animated_movies_i) whatever is stored.

#include <cstdint>
#include <map>
#include <string>
#include <vector>

#include "facestudy/formats/stimulus_manifest.h"
#include "runner/protocol/protocol.h"
#include "runner/simulate/answer_distribution.h"
#include "runner/simulate/rater.h"
#include "runner/store/study_store.h"

namespace facestudy::simulate {

struct ObserverModel {
  // Fitted to the paper (protocols/observer_curio2006.toml, written by `facestudy observer
  // fit --protocol protocols/curio2006.toml --stimuli results/demo/stimuli`, run twice,
  // the second from the first's fit; a test holds these equal to that file).
  double intercept = 0.351539, speed_slope = -0.104569, movies_slope = -0.186793;
  double duration_slope = 0.196203, mesh_slope = 0.00580092;  // log-odds per SD of the metric
  double bias_sd = 0.15508, side_sd = 0.1, lapse = 0.04;
  double games_gap = 1.42663, graphics_gap = 1.65581;  // rating points, men over women
  double rt_mu = 0.9, rt_sigma = 0.15, rt_tau = 0.8;
  std::map<std::string, double> worth;  // condition -> log-odds worth (other designs)
  // Question id -> condition -> worth, over `worth` for that question's answers (a design
  // of several questions: `--worth lipsync:ours=0.8`).
  std::map<std::string, std::map<std::string, double>> question_worth = {};
  // Questionnaire item id -> how every participant answers it (the observer file's
  // [answers.ITEM]); an item not named is answered from its declared type.
  std::map<std::string, AnswerDistribution> answers = {};
  // How simulated participants rate the clips of a rating design (rater.h; the observer
  // file's [rater] table).
  RaterModel rater = {};
  // The observer file the model was read from (ReadObserverModel), for messages; "" for
  // the built-in model.
  std::string file = {};
};

// The model that answers question `question`: `model` with its question_worth for that
// question over its worth.
ObserverModel ForQuestion(const ObserverModel& model, const std::string& question);

// `model` with the worths of `items`: "NAME=LOGODDS" for every question (into worth),
// "QUESTION:NAME=LOGODDS" for one question of the design (into question_worth). Throws
// InputError(`worth`) as ParseWorths does, and for a QUESTION that is no question id of
// the protocol's design.
ObserverModel WithWorths(const std::vector<std::string>& items, const protocol::Protocol& protocol,
                         ObserverModel model);

// The worths of `items`, each "NAME=LOGODDS" (log-odds, finite, "ours=0.8") naming a
// condition of `protocol`'s design (its condition_pairs): condition -> worth, the last of
// a name repeated. Throws InputError(`worth`) for an item that is not NAME=LOGODDS or
// names no condition of the design.
std::map<std::string, double> ParseWorths(const std::vector<std::string>& items,
                                          const protocol::Protocol& protocol);

// An expression's stimulus metrics, each standardised over the protocol's pairs (0 where
// the manifest has no value or the metric does not vary).
struct ItemZ {
  double head_speed = 0, duration = 0, mesh_difference = 0;
};

// One simulated participant: questionnaire answers and response parameters.
struct Observer {
  bool male = false;
  int age = 0, games = 1, graphics = 1, facial = 1, movies = 1;
  double bias = 0, side = 0;
};

// Draws participant `index` (1-based) of a simulation with `seed`.
Observer DrawObserver(const ObserverModel& model, uint64_t seed, int index);

// The questionnaire answers of `observer`, by item id, as the study stores them: gender
// ("male" or "female"), age (years), and the ratings 1-5 exp_games, exp_graphics,
// exp_facial_animation and exp_animated_movies, each as text ("27", "3").
std::map<std::string, std::string> ObserverAnswers(const Observer& observer);

// The answer of `observer`, participant `index` (from 1) of a simulation with `seed` and
// `model`, to questionnaire item `item`, the same for the same seed, index and item id:
// drawn from model.answers' distribution for item.id where it has one (which must suit the
// item: CheckAnswerDistributions); else ObserverAnswers' value for item.id where that has
// one and the item takes it (item.CheckAnswer), so the paper's items get the paper's
// model; else an answer drawn from the item's declared type: uniform over a choice's
// options or a scale's points, a number uniform over the whole numbers of its range (18
// to 65 for a number that declares none), for a text item "simulated". "" for an item that
// takes no answer (a choice without options). The value, not a key: the window finds the
// option that says it (runner/present/questionnaire_keys.h).
std::string SimulatedAnswer(const ObserverModel& model, const protocol::QuestionnaireItem& item,
                            const Observer& observer, uint64_t seed, int index);
// SimulatedAnswer for each of `items`: item id -> answer, as the study stores them (an
// item that takes no answer left out).
std::map<std::string, std::string> SimulatedAnswers(
    const ObserverModel& model, const std::vector<protocol::QuestionnaireItem>& items,
    const Observer& observer, uint64_t seed, int index);

// Throws InputError(model.file, or "observer" for the built-in model; line 0) for an item
// of model.answers that `protocol`'s questionnaire lacks or whose item cannot take its
// distribution (CheckAnswerDistributions). Simulate and WindowObserver call it first.
void CheckModelAnswers(const ObserverModel& model, const protocol::Protocol& protocol);

// Per pair of `protocol` (pairs resolved), its expression's metrics from the stimulus
// manifest, standardised over the pairs (zeros when the manifest has none).
std::vector<ItemZ> StandardisedMetrics(const protocol::Protocol& protocol);
// The same from `manifest`, already read.
std::vector<ItemZ> StandardisedMetrics(const protocol::Protocol& protocol,
                                       const formats::StimulusManifest& manifest);

// P(choose A) for `observer` and an expression of standardised metrics `z`.
double PreferA(const ObserverModel& model, const Observer& observer, const ItemZ& z);

// P(prefer condition `a` to condition `b`) for `observer` at standardised metrics `z`:
// PreferA for A against B (1 - it for B against A), else the Bradley-Terry observer.
double PreferFirst(const ObserverModel& model, const Observer& observer, const std::string& a,
                   const std::string& b, const ItemZ& z);

// P(answering a catch trial right: its first condition) for an attentive observer of
// `model`: 1 - lapse / 2 (a lapse guesses), kept below 1 as DrawResponseFrom takes it.
double CatchRight(const ObserverModel& model);

// The id of simulated participant `index` (from 1) of `count`: S01 ... S99, or S001 ...
// when there are more than 99.
std::string SimulatedParticipantId(int index, int count);

// One simulated response to trial `trial` (from 1) of participant `index`: the key side,
// from P(A) at standardised metrics `z` and the side of A, shifted by the observer's
// side bias; and the reaction time, s (ex-Gaussian, at least 0.2). Each trial draws from
// its own stream, so a resumed session gives the same data as an uninterrupted one.
struct SimulatedResponse {
  bool left = false;
  double rt_s = 0;
};
SimulatedResponse DrawResponse(const ObserverModel& model, const Observer& observer, const ItemZ& z,
                               bool a_left, uint64_t seed, int index, int trial);
// The same from P(prefer the pair's first condition), `p_a`, in (0, 1).
SimulatedResponse DrawResponseFrom(const ObserverModel& model, const Observer& observer, double p_a,
                                   bool a_left, uint64_t seed, int index, int trial);

struct SimulationSummary {
  int participants = 0, trials = 0;  // new this run (finished ones skipped)
  double mean_preference = 0;  // the share of the design's trials (no catch trial) choosing A, 0-1
  std::string study;           // the store's file (StudyStore::path)
  int inattentive = 0;         // of `participants`, those answering at random and fast
  // "SIMULATED participants (not real data): 19 new, 456 trials, share choosing the pair's first
  // condition 0.573\nstudy: STUDY", no newline at the end; with inattentive participants "19 new (2
  // inattentive: at random and fast), 456 trials, ...".
  std::string BriefReport() const;
};

// Runs `participants` simulated observers ("S01", "S02", ...) of `protocol` (pairs
// resolved) into `store`, with head speeds from the stimulus set's manifest, each
// answering the protocol's questionnaire (SimulatedAnswers). The same seed gives identical
// data. Participants already finished are skipped. Throws InputError, before anything is
// stored, as CheckModelAnswers does. `inattentive` (0 to 1): that fraction of the
// participants (InattentiveParticipants, runner/simulate/inattentive.h)
// answers at random and fast instead, and the store records their ids as the study value
// "simulated_inattentive" (a JSON array; not written when `inattentive` is 0). A catch
// trial (PlannedTrial::catch_kind) is answered right (its first condition) with
// probability 1 - lapse / 2 by an attentive observer, at random by an inattentive one;
// every question of the design alike.
SimulationSummary Simulate(const protocol::Protocol& protocol, store::StudyStore& store,
                           int participants, uint64_t seed, const ObserverModel& model = {},
                           double inattentive = 0);

}  // namespace facestudy::simulate
