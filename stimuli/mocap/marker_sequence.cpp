#include "stimuli/mocap/marker_sequence.h"

#include "facestudy/common/text_fields.h"

namespace facestudy::mocap {

std::vector<Gap> FindGaps(const MarkerSequence& seq) {
  std::vector<Gap> gaps;
  for (int m = 0; m < seq.markers(); ++m) {
    int start = -1;
    for (int f = 0; f <= seq.frames(); ++f) {
      const bool miss = f < seq.frames() && seq.missing(f, m);
      if (miss && start < 0) start = f;
      if (!miss && start >= 0) {
        gaps.push_back({m, start, f - start});
        start = -1;
      }
    }
  }
  return gaps;
}

long CountMissing(const MarkerSequence& seq) {
  long n = 0;
  for (int f = 0; f < seq.frames(); ++f)
    for (int m = 0; m < seq.markers(); ++m) n += seq.missing(f, m);
  return n;
}

std::vector<std::string> MarkerRowFields(const MarkerSequence& seq, int frame) {
  std::vector<std::string> fields;
  fields.reserve(3 * static_cast<size_t>(seq.markers()));
  for (int m = 0; m < seq.markers(); ++m) {
    if (seq.missing(frame, m)) {
      fields.insert(fields.end(), 3, std::string());
      continue;
    }
    const Eigen::Vector3d v = seq.at(frame, m);
    for (int c = 0; c < 3; ++c) fields.push_back(FormatMm(v[c]));
  }
  return fields;
}

std::string MarkerRowText(const MarkerSequence& seq, int frame, char sep) {
  std::string o;
  for (const std::string& field : MarkerRowFields(seq, frame)) o.append(1, sep).append(field);
  return o;
}

void SetPositions(MarkerSequence& seq, const std::vector<std::vector<double>>& rows) {
  seq.Resize(static_cast<int>(rows.size()));
  for (size_t fr = 0; fr < rows.size(); ++fr)
    for (int m = 0; m < seq.markers(); ++m)
      seq.at(static_cast<int>(fr), m) =
          Eigen::Vector3d(rows[fr][3 * m], rows[fr][3 * m + 1], rows[fr][3 * m + 2]);
}

}  // namespace facestudy::mocap
