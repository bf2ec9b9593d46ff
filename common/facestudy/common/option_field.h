#pragma once
// Library messages name an Options field, never a command-line flag: OptionField("aus")
// is "`aus`" in the text. The command line turns each `field` into its flag (`aus` ->
// --aus, `lowpass_hz` -> --lowpass-hz; WithFlags in cmd/shared_helpers.cpp holds the one
// exception), and any other program that uses the libraries reads the field's name.

#include <string>

namespace facestudy {

inline std::string OptionField(const std::string& field) {
  return "`" + field + "`";
}

}  // namespace facestudy
