#pragma once
// MarkerSequence: labelled 3D marker trajectories sampled at a constant rate, the
// in-memory form of every motion-capture file facestudy reads (C3D, TRC, CSV).

#include <Eigen/Core>
#include <cmath>
#include <limits>
#include <string>
#include <vector>

namespace facestudy::mocap {

struct MarkerSequence {
  // Samples per second (Hz), > 0.
  double rate_hz = 0.0;
  // Number of the first frame in the source file's own numbering (C3D counts from 1);
  // informational only: every API here indexes frames from 0.
  int first_frame = 1;
  // One label per marker, in file order (prefixes such as "Subject:" kept).
  std::vector<std::string> labels;
  // 3 x (frames * markers), millimetres, column f * markers() + m is marker m at frame f,
  // in the capture system's lab frame. A missing sample is NaN in all three rows.
  Eigen::Matrix3Xd positions;
  // What the reader found odd but read anyway (one line each, without the file name):
  // the report of reading the file, for the caller to show.
  std::vector<std::string> warnings;

  int markers() const { return static_cast<int>(labels.size()); }
  int frames() const { return labels.empty() ? 0 : static_cast<int>(positions.cols() / markers()); }
  double duration_s() const { return rate_hz > 0 ? frames() / rate_hz : 0.0; }

  // Allocates `frames` frames of `labels.size()` markers, all missing.
  void Resize(int frames) {
    positions.setConstant(3, static_cast<Eigen::Index>(frames) * markers(),
                          std::numeric_limits<double>::quiet_NaN());
  }
  // Position (mm) of marker m at frame f; NaN when missing.
  Eigen::Ref<Eigen::Vector3d> at(int f, int m) {
    return positions.col(static_cast<Eigen::Index>(f) * markers() + m);
  }
  Eigen::Vector3d at(int f, int m) const {
    return positions.col(static_cast<Eigen::Index>(f) * markers() + m);
  }
  bool missing(int f, int m) const { return std::isnan(positions(0, Index(f, m))); }
  // All markers of frame f, 3 x markers(), mm.
  auto frame(int f) const {
    return positions.middleCols(static_cast<Eigen::Index>(f) * markers(), markers());
  }
  // Index of the marker with this label, or -1.
  int Find(const std::string& label) const {
    for (int m = 0; m < markers(); ++m)
      if (labels[m] == label) return m;
    return -1;
  }

 private:
  Eigen::Index Index(int f, int m) const { return static_cast<Eigen::Index>(f) * markers() + m; }
};

// A contiguous run of missing samples of one marker: frames [first, first + length).
struct Gap {
  int marker = 0;
  int first = 0;
  int length = 0;
};

// Every gap of every marker, ordered by marker then frame.
std::vector<Gap> FindGaps(const MarkerSequence& seq);

// Number of missing samples (marker x frame) in the sequence.
long CountMissing(const MarkerSequence& seq);

// Resizes `seq` to rows.size() frames and sets each from its row of 3M coordinates (x, y,
// z per marker, mm; NaN: missing), as the text readers collect them.
void SetPositions(MarkerSequence& seq, const std::vector<std::vector<double>>& rows);

// The coordinates of frame `frame` (0-based) as the text formats write them: 3 x markers()
// fields, for each marker x, y and z in mm (FormatMm); a missing sample is three empty
// fields.
std::vector<std::string> MarkerRowFields(const MarkerSequence& seq, int frame);

// MarkerRowFields of `frame`, each after its own `sep` (the TRC's tab-separated rows).
std::string MarkerRowText(const MarkerSequence& seq, int frame, char sep);

}  // namespace facestudy::mocap
