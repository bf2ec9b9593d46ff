// libFuzzer target: the protocol reader (TOML) must reject or read any bytes.
#include "facestudy/common/input_error.h"
#include "runner/protocol/protocol.h"
#include "tests/fuzz/fuzz_file.h"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  try {
    facestudy::protocol::ReadProtocol(FuzzFile(data, size, "p.toml"));
  } catch (const facestudy::InputError&) {
  }
  return 0;
}
