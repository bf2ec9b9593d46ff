#pragma once
// The rating designs of the protocol's [design] table (kind = "acr" or "dcr", ITU-T P.910):
// each question's scale, and the questions a rating design asks when it declares none. A
// part of the design reader (design.cpp), apart so that each file stays about one thing.

#include <toml++/toml.h>

#include <string>

#include "runner/protocol/protocol.h"

namespace facestudy::protocol {

inline constexpr int kMaxScalePoints = 11;  // a categorical scale's points at most

// P.910's five labels of absolute category rating (5 .. 1 from Excellent to Bad, the
// lowest first as Scale::labels holds them) and of degradation category rating.
Scale AcrScale();
Scale DcrScale();
// A 0-100 slider whose ends are labelled "Bad" and "Excellent".
Scale SliderScale();

// The keys of [[design.question]] that declare a scale.
inline constexpr const char* kScaleKeys[] = {"scale", "points", "lowest", "labels", "min", "max"};

// The scale of question table `q` of design `d`: its `scale` ("acr", "dcr", "slider" or
// "categories" with points and labels), `lowest`, `points`, `labels` (one per point, the
// lowest first; for a slider its two ends), `min` and `max` (a slider's range); without
// `scale` the design's kind's (acr: AcrScale, dcr: DcrScale). Throws InputError(file,
// line, problem) for a scale key on a design that rates nothing ("a rating question on a
// pairs trial"), an unknown scale, a scale of fewer than 2 or more than kMaxScalePoints
// points, labels that do not match the points, a slider whose min is not below its max,
// or a slider with other than two labels.
Scale ReadScale(const toml::table& q, const std::string& file, const Design& d);

// The MUSHRA anchors facestudy makes (stimuli/stimulus_set/anchor_movies.h).
inline constexpr const char* kAnchorKinds[] = {"quarter_resolution", "frame_drop"};

// The anchors of [design] table `t` into d.anchors: for kind = "mushra", `anchors` (a
// list of kAnchorKinds, default {"quarter_resolution"}); every question's scale must be
// a slider (each clip gets one). InputError(file, line, problem) for anchors on another
// kind, an anchor of unknown kind or listed twice, or a MUSHRA question of another scale.
void ReadAnchors(const toml::table& t, const std::string& file, Design& d);

// The one question of a rating design that declares none: id "quality", P.910's prompt for
// its kind, its kind's scale.
Question DefaultRatingQuestion(const Design& d);

// Throws InputError(the protocol, its [design] line) for a rating design: `command`
// (`simulate --visual`) drives the window with simulated choices only in this version.
void RequireChoiceDesign(const Protocol& p, const std::string& command);

inline constexpr int kMaxWindowRatingQuestions = 3;  // on the lab window's rating screen
// Throws InputError(the protocol, its [design] line) for a design the lab window does not
// run: a rating design other than acr (dcr and mushra run in participants' browsers), or
// one of more than kMaxWindowRatingQuestions questions (one screen shows them all).
void RequireWindowDesign(const Protocol& p);

}  // namespace facestudy::protocol
