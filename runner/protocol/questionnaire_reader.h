#pragma once
// The protocol's [[questionnaire]] tables, read and checked: a part of the protocol reader
// (protocol.cpp), apart so that each file stays about one thing. What an item is and
// which answers it takes is formats::QuestionnaireItem's (facestudy/formats/
// questionnaire.h); this file only reads the declarations.

#include <toml++/toml.h>

#include <string>

#include "runner/protocol/protocol.h"

namespace facestudy::protocol {

// [[questionnaire]]: one table per item, in the order asked, with the keys
//   id       1 to 64 printable characters (names.h's label), each id once;
//   prompt   the question (default: the id);
//   type     "choice" (default), "number", "scale" or "text";
//   options  choice only, and required there: its answers, each 1 to 64 characters without
//            control characters, each once;
//   unit     number only: its unit in words ("years"), at most 32 characters;
//   minimum, maximum
//            number: the range of its answers, finite, minimum below maximum (defaults 0
//            and 1,000,000); scale: its first and last point, whole numbers, at most
//            formats::kMaxScalePoints points (defaults 1 and 5, the paper's scale);
//   labels   scale only: 2 (the ends) or one per point.
// Appends the items to p.questionnaire. Each bad declaration is one
// InputError(file, line of the offending key, what is wrong and what is allowed).
void ReadQuestionnaire(const toml::table& root, const std::string& file, Protocol& p);

}  // namespace facestudy::protocol
