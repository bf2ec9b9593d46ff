#pragma once
// Experiment protocols (TOML): what a 2AFC study shows, in what order, with which keys,
// questions and display requirements. Validated completely before anything is shown;
// every problem is reported as `<file>:<line>: <problem>`.

#include <filesystem>
#include <string>
#include <vector>

#include "analysis/study/analysis_plan.h"
#include "facestudy/formats/questionnaire.h"
#include "runner/protocol/audio_plan.h"

namespace facestudy::protocol {

// One pair of a design: an item (an expression of the stimulus set) shown in two of its
// conditions. "a" is the pair's first condition in the design's order ("A" in the paper's
// design); a trial's a_left and chose_a refer to it. In an XAB design the two are the
// candidates, shown with the item's reference clip.
// What one trial shows of an item: two conditions' clips (pairs, XAB), or in a rating
// design the rated condition's clip (movie_a, condition_a) and, for DCR, the reference
// condition's shown before it (movie_b, condition_b; both empty for ACR).
struct Pair {
  std::string expression;        // the item: its name in the stimulus manifest
  std::string movie_a, movie_b;  // the two conditions' movies, relative to the stimulus set
  std::string condition_a = "A", condition_b = "B";
  std::string reference = {};  // XAB: the item's reference clip, relative to the set; else empty
  // MUSHRA: movie_a is the labelled reference (condition_a its condition); these are the
  // hidden clips, (condition, movie relative to the set) in the design's order: every
  // rated condition, the hidden reference, then the anchors (AnchorMoviePath).
  std::vector<std::pair<std::string, std::string>> hidden = {};

  // The movies a trial of this pair shows: movie_a, movie_b (if any) and the reference.
  std::vector<std::string> movies() const {
    std::vector<std::string> out{movie_a};
    if (!movie_b.empty()) out.push_back(movie_b);
    if (!reference.empty()) out.push_back(reference);
    for (const auto& h : hidden) out.push_back(h.second);
    return out;
  }
};

// The question shown with every trial of an XAB design unless the protocol says another.
inline constexpr const char* kXabQuestion = "Which is closer to the reference?";

// A rating question's scale (a question of an "acr" or "dcr" design, rating_reader.h).
struct Scale {
  // "categories": whole points lowest .. lowest + points - 1, each labelled (ITU-T P.910's
  // ACR: 5 Excellent .. 1 Bad; its DCR: 5 Imperceptible .. 1 Very annoying); "slider":
  // any value from min to max, its two ends labelled; "": no rating (pairs, XAB).
  std::string kind;
  int lowest = 1, points = 0;
  std::vector<std::string> labels;  // categories: one per point, the lowest first; slider: 2
  double min = 0, max = 100;
  bool rating() const { return !kind.empty(); }
  // Whether `v` is a value of the scale: one of its points, or within the slider's range.
  bool Takes(double v) const;
};

// One question asked of every trial ([[design.question]]): the participant answers it
// with the left/right keys, for the clip on that side, or, in a rating design, on its
// scale.
struct Question {
  std::string id;      // the answer's name in the store, the export and the analysis
  std::string prompt;  // shown above the clips while it is asked; empty: none (the paper's)
  int line = 0;        // in the protocol, for messages
  Scale scale = {};    // a rating design's; empty otherwise
};

// The id of the one question of a design that declares none: "preference" for pairs
// (which is more natural, in the paper), "closer" for XAB (closer to the reference).
inline constexpr const char* kPairsQuestionId = "preference";
inline constexpr const char* kXabQuestionId = "closer";
inline constexpr int kMaxQuestions = 8;     // asked in turn of one trial
inline constexpr int kMaxHiddenClips = 16;  // a MUSHRA trial's hidden clips at most

// [design]: which conditions of the stimulus set a study compares, and how.
struct Design {
  bool given = false;  // false: no [design] table, the paper's A-against-B design
  // "pairs": 2AFC between two conditions of one item, side by side. "xab": the item's
  // reference clip (the manifest's `reference`) and two candidates, all three in lockstep;
  // the participant picks the candidate closer to the reference with the left/right keys.
  std::string kind = "pairs";
  // "all": every unordered pair of the set's conditions (in the manifest's order);
  // "reference": every condition against `reference`; "list": `listed`.
  std::string pairs = "all";
  std::string reference;
  std::vector<std::pair<std::string, std::string>> listed;
  // XAB: "reference_above" (the reference centred above the two candidates) or
  // "reference_between" (left candidate, reference, right candidate in one row).
  std::string layout = "reference_above";
  // Shown above the clips in every trial, in the window and on the page; empty: none (the
  // default for pairs, so the paper's screens stay as they were; kXabQuestion for xab).
  std::string question;
  // Every question of a trial, in the order they are asked: [[design.question]] tables,
  // or one (kPairsQuestionId or kXabQuestionId) whose prompt is `question`. Never empty
  // after ReadProtocol; `question` is the first one's prompt.
  std::vector<Question> questions;
  int line = 0;  // of the table, for messages about it
  bool xab() const { return kind == "xab"; }
  // "acr" (one clip, then its rating) or "dcr" (the reference, then the clip, then the
  // rating of its impairment): every item x rated condition once a block, no sides.
  // "mushra" (ITU-R BS.1534 taken over for video): the labelled reference and, hidden in
  // an order drawn per trial, every rated condition, the reference itself and the anchors,
  // looping in lockstep, each rated on a slider: every item once a block.
  bool ratings() const { return kind == "acr" || kind == "dcr" || mushra(); }
  bool mushra() const { return kind == "mushra"; }
  std::vector<std::string> rated;  // the conditions rated; empty: every one of the set's
                                   // (for dcr and mushra, but the reference)
  // MUSHRA: the anchors facestudy makes from each item's reference clip (media/anchor.h:
  // "quarter_resolution", "frame_drop"), hidden among the rated clips.
  std::vector<std::string> anchors;
  bool play_through = true;  // the rating opens once the clip has played to its end
  // `questions`, or for a design made in code without them the one question of its kind
  // (kPairsQuestionId or kXabQuestionId) with `question` as its prompt.
  std::vector<Question> Asked() const {
    if (!questions.empty()) return questions;
    return {{xab() ? kXabQuestionId : kPairsQuestionId, question, line}};
  }
};

// A questionnaire item: its one definition, which the store, the export, the analysis
// and the simulated participants share (facestudy/formats/questionnaire.h).
using QuestionnaireItem = formats::QuestionnaireItem;

// [catch]: catch trials with a known right answer, made by facestudy from the set itself,
// in every block; stored as catch trials and left out of the analysis (its exclusion rule
// catch_correct_below reads them).
//   "frozen" (pairs designs): a clip against the same clip frozen on its first frame
//     ("which face moves?"): the moving clip is right;
//   "identical" (XAB designs): a candidate identical to the reference (the reference clip
//     itself) against a condition's clip: the identical one is right;
//   "offset" (pairs designs whose [audio] plays a clip's sound): a clip against the same
//     clip with its pictures kCatchOffsetMs behind its sound ("which face is in sync with
//     the voice?"): the one in sync is right.
struct CatchTrials {
  int per_block = 0;  // catch trials in every block; 0: none
  std::string kind;   // "frozen", "identical" or "offset"
  int line = 0;       // of the table, for messages
  bool any() const { return per_block > 0; }
};
inline constexpr const char* kFrozenCondition = "frozen";        // a frozen catch clip
inline constexpr const char* kIdenticalCondition = "identical";  // the reference as candidate
inline constexpr const char* kOffsetCondition = "offset";        // an offset catch clip
// How far an offset catch clip's pictures lag its sound, ms: far beyond the 45 ms lead and
// 125 ms lag at which viewers begin to notice asynchrony (ITU-R BT.1359).
inline constexpr int kCatchOffsetMs = 400;

// The frozen copy of item `item`'s clip in condition `condition` (a frozen catch trial's
// second clip), relative to the stimulus set: "catch/<item>_<condition>_frozen.mp4", each
// name kept to letters, digits, '-' and '_' (any other byte becomes '_'). The one spelling
// of that path: the stimulus set's catch movies write it, ResolvePairs points at it.
std::string FrozenMoviePath(const std::string& item, const std::string& condition);
// The same for the offset copy (an offset catch trial's second clip):
// "catch/<item>_<condition>_offset400.mp4" (kCatchOffsetMs).
std::string OffsetMoviePath(const std::string& item, const std::string& condition);

// A MUSHRA anchor of kind `kind` (Design::anchors) made from item `item`'s clip in the
// reference condition `reference`, relative to the stimulus set:
// "anchors/<item>_<reference>_<kind>.mp4" (names as FrozenMoviePath keeps them); the one
// spelling of that path (runner/catch_movies makes it, ResolvePairs points at it). Its
// condition in the store, the export and the analysis: AnchorCondition(kind),
// "anchor_<kind>".
std::string AnchorMoviePath(const std::string& item, const std::string& reference,
                            const std::string& kind);
std::string AnchorCondition(const std::string& kind);

// [online]: how `facestudy serve` runs the protocol in participants' browsers.
struct OnlineOptions {
  // A protocol whose timing policy is "vsync" runs in browsers only with this set: a
  // browser cannot promise vsync-locked presentation, and its sessions are marked browser.
  bool allow_browser_timing = false;
  bool store_external_id = false;  // keep the raw participant id beside the pseudonym
  std::string completion_url;      // where a finished participant is sent (http or https)
  std::string completion_code;     // shown at the end; empty: one per participant (HMAC)
  bool repeat_focus_lost = false;  // a trial during which the page lost focus is repeated
  bool card_calibration = false;   // pixels per mm from a credit card (85.6 mm) on screen
  bool virtual_chinrest = false;   // viewing distance from the blind spot (needs the card)
  // Only links that `facestudy links` signed (?participant=ID&sig=HMAC) may join; an id
  // that someone guesses or types is refused. Prolific joins then need prolific_study_id.
  bool require_signed_links = false;
  // Set: a Prolific join (PROLIFIC_PID) must carry this STUDY_ID, or it is refused.
  std::string prolific_study_id;
  // Counterbalancing cells (0: none, every participant a schedule of their own): cell k
  // (1..cells) has one schedule for all its participants, and an even cell shows the
  // schedule of the odd cell before it with every side mirrored. A new participant gets
  // the cell that needs one most (fewest finished or in progress, the lowest first).
  int cells = 0;
  int quota_per_cell = 0;  // participants a cell takes (finished or in progress); 0: no limit
  // A participant in progress not seen for this long has abandoned the study: their place
  // in their cell is given to someone else (they may still come back and finish), minutes.
  double abandon_after_minutes = 30;
  std::string consent;          // the consent screen's text; empty: none shown
  std::string screen_out_code;  // the code of a participant the device check turns away
  // The device check's policy: "any", "desktop" (no phone or tablet) or "mobile".
  std::string devices = "any";
  int min_width_px = 0, min_height_px = 0;  // the page's window at least (CSS px); 0: any
  // Trials repeated for dropped refreshes or lost focus, at most this fraction of a
  // participant's trials (rounded down); after that drops are recorded and the trial kept.
  double max_repeat_fraction = 0.1;
};

struct Protocol {
  std::filesystem::path file;
  std::string name;
  std::filesystem::path stimuli;  // stimulus set folder (manifest.json)
  int blocks = 1;
  long long seed = 1;
  bool pairs_from_manifest = false;
  std::vector<std::string> expressions;  // the pairs, when not from the manifest
  std::vector<Pair> pairs;               // resolved against the manifest by ResolvePairs
  CatchTrials catch_trials;              // [catch]
  AudioPlan audio;                       // [audio]: whose sound plays, where, how loud
  // The catch pairs, one per item (resolved by ResolvePairs with a [catch] table): frozen,
  // {item, the first condition's movie, its frozen copy (catch/<item>_<condition>_frozen.mp4,
  // made by the stimulus set's catch movies), condition, kFrozenCondition}; identical,
  // {item, the reference clip, the first condition's movie, kIdenticalCondition,
  // condition, reference}. The right answer is always the pair's first (movie_a).
  std::vector<Pair> catch_pairs;
  Design design;
  // The condition pairs of the design, in its order (resolved by ResolvePairs).
  std::vector<std::pair<std::string, std::string>> condition_pairs;
  std::string key_left = "LEFT", key_right = "RIGHT";
  int refresh_hz = 60, movie_fps = 30;
  bool fullscreen = false;
  // A photodiode patch (kPhotodiodePx square, the window's top-left corner): white while
  // the left clip shows an even movie frame, black on odd ones (docs/timing.md).
  bool photodiode = false;
  double background[3] = {0.42, 0.42, 0.45};
  // Size of the pair (both clips) in degrees of visual angle at the viewing distance;
  // 0: fitted to the window. The monitor's width in mm comes from the display (EDID, via
  // GLFW) unless monitor_width_mm overrides it.
  double pair_width_deg = 0, viewing_distance_cm = 0, monitor_width_mm = 0;
  std::string timing_policy = "paced-ok";  // "vsync" or "paced-ok"
  bool repeat_dropped_trials = false;
  std::string instructions_start, instructions_block_break, instructions_end;
  std::vector<QuestionnaireItem> questionnaire;
  OnlineOptions online;
  // [analysis] and [exclusion]: the analysis declared before the study; its
  // questionnaire is `questionnaire` and its study_name `name` (ReadProtocol copies them).
  study::AnalysisPlan analysis;
};

// Parses and validates a protocol: unknown keys, wrong types, a refresh rate that is not
// an integer multiple of the movie rate, an odd number of blocks (a pair cannot show
// each of its conditions on each side equally often; the message names the smallest
// block count that can), no pairs, a [design] of an unknown kind, pairs rule or layout,
// an expression listed twice, expressions beside
// from_manifest = true, two questionnaire items with one id, a negative seed, a display
// size that is not finite, monitor_width_mm = 0, a [catch] kind the design's trials cannot
// take (catch_reader.h). Throws InputError(file, line, problem).
Protocol ReadProtocol(const std::filesystem::path& path);

// Fills protocol.condition_pairs and protocol.pairs (items x condition pairs, item-major)
// from the stimulus set's manifest.json and checks that every movie exists and that the
// manifest's fps is the protocol's movie_fps. `stimuli` overrides protocol.stimuli when
// not empty. An XAB design also takes each item's reference clip. With [catch], also
// protocol.catch_pairs, one per item in the items' order (as catch_pairs says); the
// frozen movies are not required to exist yet (they are made before a session), the
// clips they are made from are. Throws InputError naming the missing expression or
// movie, a condition the design names that the set lacks, an item of an XAB design
// without a reference clip (the manifest and the item), the manifest's fps, or (the
// protocol's [catch] line) more catch trials a block than the block has trials of the
// design (each catch trial follows one of them).
void ResolvePairs(Protocol& protocol, const std::filesystem::path& stimuli = {});

}  // namespace facestudy::protocol
