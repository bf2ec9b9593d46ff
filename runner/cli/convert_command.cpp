#include <cstdio>

#include "facestudy/common/input_error.h"
#include "runner/cli/commands.h"
#include "stimuli/mocap/marker_file.h"

namespace facestudy::cli {

void PrintWarnings(const std::string& file, const std::vector<std::string>& warnings) {
  for (const auto& w : warnings)
    std::fprintf(stderr, "facestudy: warning: %s: %s\n", file.c_str(), w.c_str());
}

void AddConvertCommand(CLI::App& app) {
  auto* cmd = app.add_subcommand(
      "convert", "Convert marker data between C3D, TRC and CSV (formats by extension)");
  auto in = std::make_shared<std::string>();
  auto out = std::make_shared<std::string>();
  cmd->add_option("IN", *in, "Input file (.c3d, .trc, .csv)")->required();
  cmd->add_option("OUT", *out, "Output file (.c3d, .trc, .csv)")->required();
  cmd->callback([in, out] {
    mocap::MarkerFormatOf(*out);  // refuse a bad output name before reading
    std::vector<std::string> warnings;
    const auto seq = mocap::ReadMarkerFile(*in, &warnings);
    PrintWarnings(*in, warnings);
    mocap::WriteMarkerFile(seq, *out);
    std::printf("%s: %d markers x %d frames at %g Hz, %ld missing samples\n", out->c_str(),
                seq.markers(), seq.frames(), seq.rate_hz, mocap::CountMissing(seq));
  });
}

}  // namespace facestudy::cli
