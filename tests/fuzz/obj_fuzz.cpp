// libFuzzer target: the OBJ reader must reject or read any text.
#include <cstddef>
#include <cstdint>
#include <string>

#include "facestudy/common/input_error.h"
#include "stimuli/model/obj.h"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  try {
    facestudy::model::ParseObj(std::string(reinterpret_cast<const char*>(data), size), "fuzz.obj");
  } catch (const facestudy::InputError&) {
  }
  return 0;
}
