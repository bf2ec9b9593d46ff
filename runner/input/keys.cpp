#include "runner/input/keys.h"

namespace facestudy::input {

bool IsKeyName(const std::string& name) {
  for (const char* k : {"LEFT", "RIGHT", "UP", "DOWN", "SPACE", "ENTER", "ESCAPE", "BACKSPACE"})
    if (name == k) return true;
  return name.size() == 1 &&
         ((name[0] >= 'A' && name[0] <= 'Z') || (name[0] >= '0' && name[0] <= '9'));
}

}  // namespace facestudy::input
