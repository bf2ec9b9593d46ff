#include "stimuli/solve/marker_basis.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <map>
#include <set>

#include "facestudy/common/ascii.h"
#include "facestudy/common/input_error.h"
#include "facestudy/common/option_field.h"
#include "stimuli/mocap/marker_file.h"
#include "stimuli/model/mesh.h"

namespace facestudy::solve {

namespace fs = std::filesystem;

std::vector<std::pair<std::string, fs::path>> ListAuRecordings(const fs::path& dir) {
  if (!fs::is_directory(dir)) throw InputError(dir.string(), 0, "is not a folder");
  std::map<std::string, fs::path> found;
  for (const auto& e : fs::directory_iterator(dir)) {
    const std::string ext = LowerExtension(e.path());
    if (ext != ".c3d" && ext != ".trc" && ext != ".csv") continue;
    const std::string label = model::CanonicalAuLabel(e.path().stem().string());
    if (label.empty()) continue;
    if (found.count(label))
      throw InputError(e.path().string(), 0,
                       "a second recording of " + label + " (also " + found[label].string() + ")");
    found[label] = e.path();
  }
  if (found.empty())
    throw InputError(dir.string(), 0,
                     "no AU recordings (files named by AU label: AU01.c3d, AU12.trc, ...)");
  return {found.begin(), found.end()};
}

void CheckSameMarkers(const MarkerBasis& basis, const AlignedTake& take) {
  const std::set<std::string> want(basis.markers.begin(), basis.markers.end());
  const std::set<std::string> have(take.labels.begin(), take.labels.end());
  std::string missing, extra;
  for (const auto& m : want)
    if (!have.count(m)) missing += (missing.empty() ? "" : ", ") + m;
  for (const auto& m : have)
    if (!want.count(m)) extra += (extra.empty() ? "" : ", ") + m;
  if (missing.empty() && extra.empty()) {
    if (take.labels != basis.markers)
      throw InputError(take.file, 0, "markers are in another order than in the basis");
    return;
  }
  std::string msg = "markers do not match the basis:";
  if (!missing.empty()) msg += " missing " + missing + (extra.empty() ? "" : ";");
  if (!extra.empty()) msg += " extra " + extra;
  throw InputError(take.file, 0, msg);
}

namespace {

constexpr double kMinAuMotionMm = 0.5;  // the largest marker motion of an AU shape

// Moving average over +-half samples (shorter at the ends).
Eigen::VectorXd Smoothed(const Eigen::VectorXd& x, int half) {
  Eigen::VectorXd y(x.size());
  for (Eigen::Index i = 0; i < x.size(); ++i) {
    const Eigen::Index lo = std::max<Eigen::Index>(0, i - half),
                       hi = std::min<Eigen::Index>(x.size() - 1, i + half);
    y[i] = x.segment(lo, hi - lo + 1).mean();
  }
  return y;
}

// The AU recordings of `dir`, or those `aus` names (in label order).
std::vector<std::pair<std::string, fs::path>> SelectedRecordings(
    const fs::path& dir, const std::vector<std::string>& aus) {
  auto recordings = ListAuRecordings(dir);
  if (!aus.empty()) {
    std::vector<std::pair<std::string, fs::path>> keep;
    for (const auto& a : aus) {
      const std::string label = model::CanonicalAuLabel(a);
      if (label.empty()) throw InputError(dir.string(), 0, "'" + a + "' is not an AU label");
      auto it = std::find_if(recordings.begin(), recordings.end(),
                             [&](const auto& r) { return r.first == label; });
      if (it == recordings.end()) throw InputError(dir.string(), 0, "no recording of " + label);
      keep.push_back(*it);
    }
    std::sort(keep.begin(), keep.end());
    recordings = keep;
  }
  return recordings;
}

// Nearly collinear AUs make their weights trade against each other: the same
// displacements are refused, nearly the same are a warning.
void CheckCollinearity(const fs::path& dir, double warn_cosine, MarkerBasis& basis) {
  for (int i = 0; i < basis.size(); ++i)
    for (int j = i + 1; j < basis.size(); ++j) {
      const double c =
          basis.B.col(i).dot(basis.B.col(j)) / (basis.B.col(i).norm() * basis.B.col(j).norm());
      if (c > 0.999)
        throw InputError(
            dir.string(), 0,
            basis.aus[i] + " and " + basis.aus[j] +
                " have the same marker displacements (cosine > 0.999): leave one out with " +
                OptionField("aus"));
      if (std::abs(c) > warn_cosine) {
        char buf[160];
        std::snprintf(buf, sizeof buf,
                      "%s and %s are nearly collinear in the marker basis (cosine %.3f)",
                      basis.aus[i].c_str(), basis.aus[j].c_str(), c);
        basis.warnings.push_back(buf);
      }
    }
}

}  // namespace

MarkerBasis BuildMarkerBasis(const fs::path& dir, const BasisOptions& options) {
  const auto recordings = SelectedRecordings(dir, options.aus);
  MarkerBasis basis;
  for (size_t k = 0; k < recordings.size(); ++k) {
    const auto& [label, path] = recordings[k];
    mocap::MarkerSequence seq = mocap::ReadMarkerFile(path);
    if (k == 0) {
      mocap::MarkerSequence filled = seq;
      mocap::FillGaps(filled, options.alignment.gaps);
      mocap::LowpassMarkers(filled, options.alignment.lowpass);
      basis.reference = MakeHeadReference(filled, path.string(), options.alignment);
    }
    const AlignedTake take =
        AlignTake(std::move(seq), path.string(), basis.reference, options.alignment);
    if (k == 0) {
      basis.markers = take.labels;
      basis.B.resize(3 * take.markers(), static_cast<Eigen::Index>(recordings.size()));
    } else {
      CheckSameMarkers(basis, take);
    }
    // The mean displacement of a weak AU (a few lid markers) is mostly marker noise, so
    // the peak is sought on the curve smoothed over +-0.05 s, and the plateau is measured
    // from the level of the neutral start.
    const Eigen::VectorXd disp =
        Smoothed(MeanDisplacement(take), static_cast<int>(0.05 * take.rate_hz));
    Eigen::Index peak;
    disp.maxCoeff(&peak);
    const int half = static_cast<int>(options.plateau_half_width_s * take.rate_hz + 1e-9);
    const int n0 = std::min<int>(options.alignment.neutral_frames, take.frames());
    const double base = disp.head(n0).mean();
    const double floor = base + (1.0 - options.plateau) * (disp[peak] - base);
    int lo = static_cast<int>(peak), hi = static_cast<int>(peak);
    while (lo > 0 && peak - lo < half && disp[lo - 1] >= floor) --lo;
    while (hi + 1 < take.frames() && hi - peak < half && disp[hi + 1] >= floor) ++hi;
    const Eigen::VectorXd delta =
        take.aligned.middleCols(lo, hi - lo + 1).rowwise().mean() - take.neutral;
    basis.plateau_frames.push_back(hi - lo + 1);
    if (delta.hasNaN())
      throw InputError(
          path.string(), 0,
          "markers missing at the peak frame " + std::to_string(peak) + " after gap filling");
    // An action moves some marker by millimetres; a recording in which none moves by
    // 0.5 mm (noise is about 0.2 mm) is the neutral face, not the AU, and would get weights
    // of zero silently.
    const double largest_mm = Eigen::Map<const Eigen::Matrix3Xd>(delta.data(), 3, delta.size() / 3)
                                  .colwise()
                                  .norm()
                                  .maxCoeff();
    if (largest_mm < kMinAuMotionMm) {
      char buf[64];
      std::snprintf(buf, sizeof buf, "%.2f", largest_mm);
      throw InputError(path.string(), 0,
                       "has no motion: no marker moves more than " + std::string(buf) +
                           " mm at the peak, so it cannot be the shape of " + label);
    }
    basis.aus.push_back(label);
    basis.B.col(static_cast<Eigen::Index>(k)) = delta;
    basis.peak_frames.push_back(static_cast<int>(peak));
    basis.peak_displacement_mm.push_back(disp[peak]);
  }
  CheckCollinearity(dir, options.collinear_cosine, basis);
  return basis;
}

std::vector<std::string> CommonBasis(const std::vector<std::string>& scan,
                                     const std::vector<std::string>& mocap) {
  std::vector<std::string> out;
  for (const auto& m : mocap) {
    const std::string c = model::CanonicalAuLabel(m);
    for (const auto& s : scan)
      if (model::CanonicalAuLabel(s) == c) {
        out.push_back(c);
        break;
      }
  }
  std::sort(out.begin(), out.end());
  out.erase(std::unique(out.begin(), out.end()), out.end());
  return out;
}

}  // namespace facestudy::solve
