// The command line's names for the Options fields that library messages name.
#include <string>

#include "runner/cli/commands.h"

namespace facestudy::cli {

std::string WithFlags(const std::string& text) {
  std::string out;
  for (size_t i = 0; i < text.size();) {
    const size_t open = text.find('`', i);
    const size_t close = open == std::string::npos ? open : text.find('`', open + 1);
    if (close == std::string::npos) {
      out.append(text, i, std::string::npos);
      break;
    }
    out.append(text, i, open - i);
    std::string field = text.substr(open + 1, close - open - 1);
    if (field == "allow_finished") {
      field = "again";  // the one field whose flag is not its name
    } else {
      for (char& c : field)
        if (c == '_') c = '-';
    }
    out += "--" + field;
    i = close + 1;
  }
  return out;
}

}  // namespace facestudy::cli
