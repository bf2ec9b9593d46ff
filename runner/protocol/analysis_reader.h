#pragma once
// The protocol's [analysis] table, read and checked against the stimulus set: a part of
// the protocol reader (protocol.cpp), apart so that each file stays about one thing.

#include <toml++/toml.h>

#include <string>

#include "facestudy/formats/stimulus_manifest.h"
#include "runner/protocol/protocol.h"

namespace facestudy::protocol {

// [analysis]: tails = "two" | "one"; toward = "CONDITION" (one tail only); correction =
// "holm" | "bonferroni" | "none"; correlations = [NAME | "ITEM=LEVEL" | [ITEM, ITEM], ...];
// paper = true | false (the sections of Curio et al. 2006); figure5_item = "ITEM". Fills
// p.analysis (its study_name and questionnaire from p, which must be read first); without
// the table p.analysis is the default plan with p's name and questionnaire. A name in a
// correlation that is neither a questionnaire item nor a stimulus metric is left for
// CheckAnalysisAgainstSet (a covariate of the set). Throws InputError(file, line,
// problem): an unknown tails or correction, toward with two tails, a pair naming an item
// the questionnaire lacks, a text item, an "ITEM=LEVEL" of an item that is no choice or
// a level it lacks, a correlation listed twice.
void ReadAnalysis(const toml::table& root, const std::string& file, Protocol& p);

// Checks p.analysis against the set (manifest `m`, read from `manifest`) and the
// resolved design: `toward` must be a condition of the design, each single name of a
// correlation a questionnaire item, a stimulus metric (duration_s, head_speed_mm_s,
// mesh_difference_mm) or a covariate of the set, and figure5_item an item of the set.
// Throws InputError(protocol file, the entry's line, problem).
void CheckAnalysisAgainstSet(const Protocol& p, const formats::StimulusManifest& m,
                             const std::string& manifest);

}  // namespace facestudy::protocol
