#include "stimuli/actors/mocap_actor.h"

#include <algorithm>
#include <cmath>

#include "stimuli/actors/facs_table.h"
#include "stimuli/actors/ict_head.h"

namespace facestudy::actors {

namespace {

constexpr double kDeg = M_PI / 180.0;

double SmoothStep01(double u) {
  u = std::clamp(u, 0.0, 1.0);
  return u * u * (3 - 2 * u);
}

// Window: 1 inside [start, start + duration] with 0.25 s smooth ramps at both ends.
double Window(double time, double start, double duration) {
  const double ramp = std::min(0.25, duration / 3);
  return SmoothStep01((time - start) / ramp) * SmoothStep01((start + duration - time) / ramp);
}

// A marker's place on the face: landmark `landmark` (Multi-PIE numbering, on the actor's
// left for sided markers) or the mean of landmarks `landmark` and `second`, moved by
// (dx, dy) mm in the face plane. The marker sits on the front-facing skin vertex nearest
// to that point in x-y (SnapToSkin).
struct SiteRule {
  const char* name;
  int landmark, second;
  double dx, dy;
};

// Left side of the face (x > 0, the actor's left); mirrored to R* on the right side
// landmarks (MirrorLandmark).
constexpr SiteRule kSided[] = {
    {"BRO1", 22, -1, 0, 0},   {"BRO2", 23, -1, 0, 0},   {"BRO3", 24, 25, 0, 0},
    {"BRO4", 26, -1, -2, 0},  {"ULID1", 43, -1, 0, 3},  {"ULID2", 44, -1, 0, 3},
    {"LLID1", 47, -1, 0, -3}, {"LLID2", 46, -1, 0, -3}, {"CHK1", 47, -1, -4, -20},
    {"CHK2", 46, -1, 6, -22}, {"CHK3", 45, -1, 8, -30}, {"CHK4", 35, -1, 14, -2},
    {"CHK5", 54, -1, 16, 8},  {"ZYG", 45, -1, 16, -10}, {"ALA", 35, -1, 3, 3},
    {"NAS", 28, -1, 9, 0},    {"NL1", 35, -1, 9, -8},   {"NL2", 54, -1, 4, 10},
    {"ULIP1", 52, -1, 0, 0},  {"ULIP2", 53, -1, 0, 0},  {"LLIP1", 56, -1, 0, 0},
    {"LLIP2", 55, -1, 0, 0},  {"MC", 54, -1, 2, 0},     {"CHIN", 8, -1, 15, 8},
    {"JAW1", 13, -1, -6, 0},  {"JAW2", 11, -1, -5, 0},  {"JAW3", 10, -1, -4, 0},
    {"TMP", 16, -1, -10, 10}, {"FH", 24, -1, 0, 30},
};
constexpr SiteRule kMid[] = {
    {"FH0", 27, -1, 0, 60},  {"FHM", 27, -1, 0, 40},  {"GLAB", 27, -1, 0, 8},
    {"NOSEB", 28, -1, 0, 0}, {"NOSEM", 29, -1, 0, 0}, {"NOSET", 30, -1, 0, 0},
    {"PHIL", 33, 51, 0, 0},  {"ULIP0", 51, -1, 0, 0}, {"LLIP0", 57, -1, 0, 0},
    {"CHIN0", 57, 8, 0, -4}, {"MENT", 8, -1, 0, 6},
};

// Multi-PIE landmark on the other side of the face (the 68-point scheme's symmetry).
int MirrorLandmark(int k) {
  if (k <= 16) return 16 - k;
  if (k <= 26) return 43 - k;
  if (k <= 30) return k;
  if (k <= 35) return 66 - k;
  if (k <= 47) {
    static const int eye[12] = {45, 44, 43, 42, 47, 46, 39, 38, 37, 36, 41, 40};
    return eye[k - 36];
  }
  if (k <= 59) {
    static const int outer[12] = {54, 53, 52, 51, 50, 49, 48, 59, 58, 57, 56, 55};
    return outer[k - 48];
  }
  static const int inner[8] = {64, 63, 62, 61, 60, 67, 66, 65};
  return inner[k - 60];
}

// The face vertex (ICT's narrow face area, vertices 0-6705) nearest in x-y to `target`
// among those whose normal faces the viewer.
int SnapToSkin(const Person& person, const Eigen::Vector2d& target) {
  constexpr int kNarrowFace = 6706;
  int best = -1;
  double best_d = 1e30;
  for (int v = 0; v < kNarrowFace; ++v) {
    if (person.normals(2, v) < 0.35) continue;
    const double d = (person.neutral.col(v).head<2>() - target).squaredNorm();
    if (d < best_d) best_d = d, best = v;
  }
  return best;
}

int SiteVertex(const model::FaceAsset& asset, const Person& person, const SiteRule& r,
               bool mirror) {
  auto lm = [&](int k) {
    return Eigen::Vector2d(
        person.neutral.col(Landmark(asset, mirror ? MirrorLandmark(k) : k)).head<2>());
  };
  Eigen::Vector2d p =
      r.second < 0 ? lm(r.landmark) : Eigen::Vector2d(0.5 * (lm(r.landmark) + lm(r.second)));
  p += Eigen::Vector2d(mirror ? -r.dx : r.dx, r.dy);
  return SnapToSkin(person, p);
}

std::vector<MarkerSite> MakeSites(const model::FaceAsset& asset, const Person& person) {
  std::vector<MarkerSite> sites;
  for (const auto& m : kMid)
    sites.push_back({m.name, SiteVertex(asset, person, m, false), false, Eigen::Vector3d::Zero()});
  for (const auto& m : kSided) {
    sites.push_back({std::string("L") + m.name, SiteVertex(asset, person, m, false), false,
                     Eigen::Vector3d::Zero()});
    sites.push_back({std::string("R") + m.name, SiteVertex(asset, person, m, true), false,
                     Eigen::Vector3d::Zero()});
  }
  // A rigid target on a headband: two markers above the temples, one on a post in front.
  const double brow_y = person.neutral(1, Landmark(asset, 24));
  sites.push_back({"HEADL", -1, true, Eigen::Vector3d(-80, brow_y + 70, -60)});
  sites.push_back({"HEADR", -1, true, Eigen::Vector3d(80, brow_y + 70, -60)});
  sites.push_back({"HEADF", -1, true, Eigen::Vector3d(0, brow_y + 100, 40)});
  return sites;
}

// Rotation of the head in its own frame: roll about z, yaw about y, pitch about x.
Eigen::Matrix3d HeadRotation(double pitch_deg, double yaw_deg, double roll_deg) {
  return (Eigen::AngleAxisd(roll_deg * kDeg, Eigen::Vector3d::UnitZ()) *
          Eigen::AngleAxisd(yaw_deg * kDeg, Eigen::Vector3d::UnitY()) *
          Eigen::AngleAxisd(pitch_deg * kDeg, Eigen::Vector3d::UnitX()))
      .toRotationMatrix();
}

// Head frame (x right, y up, z forward) to the lab frame of the capture system (z up,
// the actor facing -y), and the head's pivot (near the atlas joint), mm.
const Eigen::Vector3d kPivot(0, -70, -110);
Eigen::Isometry3d LabFromSubject() {
  Eigen::Isometry3d l = Eigen::Isometry3d::Identity();
  l.linear() << 1, 0, 0, 0, 0, -1, 0, 1, 0;
  l.translation() = Eigen::Vector3d(150, 420, 1550);
  return l;
}

struct Performance {
  std::map<std::string, std::vector<double>> intensity;  // per action, per frame (raw)
  std::vector<double> pitch, yaw, roll;                  // degrees
  std::vector<Eigen::Vector3d> shift;                    // mm, head frame
};

Recording Render(const MocapActor& actor, const std::string& name, const std::string& stem,
                 bool single, const Performance& perf, int frames, Random& rng) {
  Recording rec;
  rec.name = name;
  rec.file_stem = stem;
  rec.single_au = single;
  auto& seq = rec.markers;
  seq.rate_hz = kMocapRateHz;
  seq.first_frame = 1;
  for (const auto& s : actor.sites) seq.labels.push_back(s.label);
  seq.Resize(frames);
  const int n = static_cast<int>(actor.sites.size());

  // The head is held differently at the start of every recording.
  const Eigen::Matrix3d start_rot =
      HeadRotation(rng.Normal(0, 3), rng.Normal(0, 3), rng.Normal(0, 2));
  const Eigen::Vector3d start_shift(rng.Normal(0, 8), rng.Normal(0, 5), rng.Normal(0, 8));
  const double sway_phase = rng.Uniform(0, 6.28), sway_freq = rng.Uniform(0.2, 0.4);

  std::map<std::string, Eigen::Matrix3Xd> deltas;
  for (const auto& [au, course] : perf.intensity) deltas[au] = actor.Delta(au);
  const Eigen::Isometry3d lab = LabFromSubject();

  for (int f = 0; f < frames; ++f) {
    const double time = f / kMocapRateHz;
    Eigen::Matrix3Xd local = actor.neutral;
    Eigen::Matrix3Xd d = Eigen::Matrix3Xd::Zero(3, n);
    for (const auto& [au, course] : perf.intensity) d += course[f] * deltas[au];
    // Combination effect: skin saturates, so large compound displacements fall short of
    // the sum of their parts (3 % per 10 mm, at most 15 %).
    for (int m = 0; m < n; ++m) {
      const double len = d.col(m).norm();
      d.col(m) *= 1.0 - std::min(0.15, 0.003 * len);
    }
    local += d;
    const double sway = 0.4 * std::sin(2 * M_PI * sway_freq * time + sway_phase);
    const Eigen::Matrix3d r =
        start_rot * HeadRotation(perf.pitch[f] + sway, perf.yaw[f] + 0.5 * sway, perf.roll[f]);
    Eigen::Isometry3d head = Eigen::Isometry3d::Identity();
    head.linear() = r;
    head.translation() = kPivot - r * kPivot + start_shift + perf.shift[f];
    const Eigen::Isometry3d to_lab = lab * head;
    rec.head_to_lab.push_back(to_lab);
    for (int m = 0; m < n; ++m) {
      Eigen::Vector3d p = to_lab * local.col(m).eval();
      const double sd = actor.sites[m].head_target ? kHeadMarkerNoiseMm : kMarkerNoiseMm;
      p += Eigen::Vector3d(rng.Normal(0, sd), rng.Normal(0, sd), rng.Normal(0, sd));
      seq.at(f, m) = p;
    }
  }
  // Dropouts: a few gaps of 3 to 36 frames (up to 0.3 s), away from the first and last
  // 0.1 s so every take has a complete neutral start.
  const int gaps = rng.Int(1, 2 + static_cast<int>(frames / kMocapRateHz));
  for (int g = 0; g < gaps; ++g) {
    const int m = rng.Int(0, n - 1);
    const int len = rng.Int(3, 36);
    if (frames < len + 30) break;
    const int first = rng.Int(13, frames - 13 - len);
    bool overlaps = false;
    for (const auto& o : rec.dropped)
      overlaps |= o.marker == m && first < o.first + o.length + 2 && o.first < first + len + 2;
    if (overlaps) continue;
    for (int f = first; f < first + len; ++f) seq.at(f, m).setConstant(std::nan(""));
    rec.dropped.push_back({m, first, len});
  }
  std::sort(rec.dropped.begin(), rec.dropped.end(), [](const mocap::Gap& a, const mocap::Gap& b) {
    return a.marker != b.marker ? a.marker < b.marker : a.first < b.first;
  });
  // Ground truth on the scale of the actor's single-AU peaks.
  for (const auto& [au, course] : perf.intensity) {
    auto it = actor.recorded_peak.find(au);
    if (it == actor.recorded_peak.end()) {
      rec.unmodelled[au] = course;
    } else {
      std::vector<double> w(course.size());
      for (size_t i = 0; i < course.size(); ++i) w[i] = course[i] / it->second;
      rec.weights[au] = w;
    }
  }
  return rec;
}

Performance Blank(int frames) {
  Performance p;
  p.pitch.assign(frames, 0.0), p.yaw.assign(frames, 0.0), p.roll.assign(frames, 0.0);
  p.shift.assign(frames, Eigen::Vector3d::Zero());
  return p;
}

}  // namespace

double AuEvent::At(double time) const {
  if (time <= onset_s) return 0.0;
  const double t1 = onset_s + rise_s, t2 = t1 + hold_s, t3 = t2 + fall_s;
  if (time < t1) return amplitude * SmoothStep01((time - onset_s) / rise_s);
  if (time <= t2) return amplitude;
  if (time < t3) return amplitude * (1.0 - SmoothStep01((time - t2) / fall_s));
  return 0.0;
}

std::vector<std::string> MocapActorLabels() {
  return {"AU01", "AU02", "AU04", "AU05", "AU06", "AU07", "AU09", "AU10", "AU11", "AU12",
          "AU14", "AU15", "AU17", "AU20", "AU23", "AU25", "AU26", "AU38", "AU41", "AU45"};
}

Eigen::Matrix3Xd MocapActor::Delta(const std::string& label) const {
  Eigen::Matrix3Xd d = Eigen::Matrix3Xd::Zero(3, static_cast<Eigen::Index>(sites.size()));
  const FacsEntry* entry = FindFacsEntry(label);
  if (!entry) return d;
  auto g = gain.find(label);
  const double k = g == gain.end() ? 1.0 : g->second;
  const Eigen::Matrix3Xd full = EntryDelta(BuiltinFaceAsset(), *entry);
  for (size_t m = 0; m < sites.size(); ++m)
    if (!sites[m].head_target) d.col(static_cast<Eigen::Index>(m)) = k * full.col(sites[m].vertex);
  return d;
}

const std::vector<double>& MocapIdentity() {
  // A longer, narrower face than the scan actor's: components 0-7 of ICT's identity space.
  static const std::vector<double> c = {-1.0, 0.9, -0.6, 0.8, 0.5, -0.5, 0.4, -0.3};
  return c;
}

MocapActor MakeMocapActor(uint64_t seed) {
  Random rng(seed * 7919 + 17);
  MocapActor a;
  const model::FaceAsset& asset = BuiltinFaceAsset();
  a.identity = MocapIdentity();
  const Person person = MakePerson(asset, a.identity);
  a.sites = MakeSites(asset, person);
  a.neutral.resize(3, static_cast<Eigen::Index>(a.sites.size()));
  for (size_t m = 0; m < a.sites.size(); ++m) {
    const auto& s = a.sites[m];
    a.neutral.col(static_cast<Eigen::Index>(m)) =
        s.head_target
            ? s.target_mm
            : Eigen::Vector3d(person.neutral.col(s.vertex) + 1.0 * person.normals.col(s.vertex));
  }
  for (const auto& l : MocapActorLabels()) {
    a.gain[l] = rng.Uniform(0.85, 1.15);
    a.recorded_peak[l] = rng.Uniform(0.9, 1.05);
  }
  return a;
}

Recording PerformSingleAu(const MocapActor& actor, const std::string& label, Random& rng) {
  const double neutral = 0.5, onset = label == "AU45" ? 0.12 : 0.35, hold = 0.5,
               offset = label == "AU45" ? 0.15 : 0.35;
  const int frames =
      static_cast<int>(std::lround((2 * neutral + onset + hold + offset) * kMocapRateHz));
  Performance p = Blank(frames);
  const AuEvent e{label, neutral, onset, hold, offset, actor.recorded_peak.at(label)};
  std::vector<double> course(frames);
  for (int f = 0; f < frames; ++f) course[f] = e.At(f / kMocapRateHz);
  p.intensity[label] = course;
  return Render(actor, label, label, true, p, frames, rng);
}

Recording PerformExpression(const MocapActor& actor, const ExpressionScript& script, Random& rng) {
  const int frames = static_cast<int>(std::lround(script.duration_s * kMocapRateHz));
  Performance p = Blank(frames);
  std::vector<AuEvent> events = script.aus;
  // Spontaneous blinks: the first within 0.6-1.5 s, then every 1.5-3.5 s.
  for (double t = rng.Uniform(0.6, 1.5); t < script.duration_s - 0.6; t += rng.Uniform(1.5, 3.5))
    events.push_back({"AU45", t, 0.06, 0.04, 0.12, rng.Uniform(0.85, 1.0)});
  for (const auto& e : events) {
    auto& c = p.intensity[e.au];
    c.resize(frames, 0.0);
    for (int f = 0; f < frames; ++f) c[f] = std::min(1.2, c[f] + e.At(f / kMocapRateHz));
  }
  for (const auto& h : script.head) {
    for (int f = 0; f < frames; ++f) {
      const double time = f / kMocapRateHz;
      const double w = Window(time, h.start_s, h.duration_s);
      if (w == 0) continue;
      const double osc = std::sin(2 * M_PI * h.frequency_hz * (time - h.start_s));
      switch (h.kind) {
        case HeadEvent::Kind::kNod:
          p.pitch[f] += h.amplitude * w * osc;
          break;
        case HeadEvent::Kind::kShake:
          p.yaw[f] += h.amplitude * w * osc;
          break;
        case HeadEvent::Kind::kTilt:
          p.roll[f] += h.amplitude * w;
          break;
        case HeadEvent::Kind::kTurn:
          p.yaw[f] += h.amplitude * w;
          break;
        case HeadEvent::Kind::kPitch:
          p.pitch[f] += h.amplitude * w;
          break;
        case HeadEvent::Kind::kWithdraw:
          p.shift[f].z() -= h.amplitude * w;
          p.pitch[f] -= 0.1 * h.amplitude * w;
          break;
      }
    }
  }
  return Render(actor, script.name, script.file_stem, false, p, frames, rng);
}
}  // namespace facestudy::actors
