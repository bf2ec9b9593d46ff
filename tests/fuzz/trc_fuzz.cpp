// libFuzzer target: the TRC reader must reject or read any text.
#include <cstddef>
#include <cstdint>
#include <string>

#include "facestudy/common/input_error.h"
#include "stimuli/mocap/trc.h"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  try {
    facestudy::mocap::ParseTrc(std::string(reinterpret_cast<const char*>(data), size), "fuzz.trc");
  } catch (const facestudy::InputError&) {
  }
  return 0;
}
