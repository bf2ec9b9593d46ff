#include "stimuli/actors/mocap_actor.h"

#include <algorithm>
#include <cmath>

#include "stimuli/actors/action_units.h"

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

std::vector<MarkerSite> MakeSites() {
  struct Site {
    const char* name;
    double s, t;
  };
  const double M = kMouthT, E = kEyeT;
  // Left side of the face (s > 0, the actor's left); mirrored to R*.
  const Site sided[] = {
      {"BRO1", 0.12, 0.47},
      {"BRO2", 0.26, 0.49},
      {"BRO3", 0.40, 0.48},
      {"BRO4", 0.55, 0.44},
      {"ULID1", 0.33, E + 0.035},
      {"ULID2", 0.43, E + 0.035},
      {"LLID1", 0.33, E - 0.05},
      {"LLID2", 0.43, E - 0.05},
      {"CHK1", 0.30, 0.08},
      {"CHK2", 0.45, 0.06},
      {"CHK3", 0.58, 0.0},
      {"CHK4", 0.38, -0.12},
      {"CHK5", 0.52, -0.20},
      {"ZYG", 0.62, 0.20},
      {"ALA", 0.12, -0.16},
      {"NAS", 0.09, 0.15},
      {"NL1", 0.20, -0.20},
      {"NL2", 0.27, -0.32},
      {"ULIP1", 0.13, M + 0.035},
      {"ULIP2", 0.23, M + 0.03},
      {"LLIP1", 0.13, M - 0.045},
      {"LLIP2", 0.23, M - 0.04},
      {"MC", 0.30, M},
      {"CHIN", 0.15, -0.78},
      {"JAW1", 0.52, -0.45},
      {"JAW2", 0.50, -0.66},
      {"JAW3", 0.33, -0.86},
      {"TMP", 0.76, 0.35},
      {"FH", 0.30, 0.70},
  };
  const Site mid[] = {
      {"FH0", 0.0, 0.76},      {"FHM", 0.0, 0.60},        {"GLAB", 0.0, 0.42},
      {"NOSEB", 0.0, 0.25},    {"NOSEM", 0.0, 0.05},      {"NOSET", 0.0, -0.12},
      {"PHIL", 0.0, M + 0.12}, {"ULIP0", 0.0, M + 0.035}, {"LLIP0", 0.0, M - 0.05},
      {"CHIN0", 0.0, -0.70},   {"MENT", 0.0, -0.88},
  };
  std::vector<MarkerSite> sites;
  for (const auto& m : mid) sites.push_back({m.name, m.s, m.t, false, {}});
  for (const auto& m : sided) {
    sites.push_back({std::string("L") + m.name, m.s, m.t, false, {}});
    sites.push_back({std::string("R") + m.name, -m.s, m.t, false, {}});
  }
  // A rigid target on a headband: two markers above the temples, one on a post in front.
  sites.push_back({"HEADL", 0, 0, true, Eigen::Vector3d(-75, 118, -5)});
  sites.push_back({"HEADR", 0, 0, true, Eigen::Vector3d(75, 118, -5)});
  sites.push_back({"HEADF", 0, 0, true, Eigen::Vector3d(0, 150, 95)});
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
const Eigen::Vector3d kPivot(0, -70, -95);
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
  return {"AU01", "AU02", "AU04", "AU05", "AU06", "AU07", "AU09", "AU10", "AU11",
          "AU12", "AU13", "AU14", "AU15", "AU17", "AU18", "AU20", "AU22", "AU23",
          "AU25", "AU26", "AU28", "AU38", "AU39", "AU41", "AU45"};
}

Eigen::Matrix3Xd MocapActor::Delta(const std::string& label) const {
  Eigen::Matrix3Xd d = Eigen::Matrix3Xd::Zero(3, static_cast<Eigen::Index>(sites.size()));
  auto g = gain.find(label);
  const double k = g == gain.end() ? 1.0 : g->second;
  for (size_t m = 0; m < sites.size(); ++m) {
    if (sites[m].head_target) continue;
    d.col(static_cast<Eigen::Index>(m)) =
        k * AuDisplacement(label, sites[m].s, sites[m].t, UpperLipWeight(sites[m].s, sites[m].t),
                           identity);
  }
  return d;
}

MocapActor MakeMocapActor(uint64_t seed) {
  Random rng(seed * 7919 + 17);
  MocapActor a;
  // A narrower, longer face with a bigger nose and a flatter profile than the scan actor.
  a.identity.half_width_mm = 66.0;
  a.identity.half_height_mm = 101.0;
  a.identity.depth_mm = 72.0;
  a.identity.nose_mm = 25.0;
  a.identity.chin_narrowing = 0.27;
  a.identity.brow_ridge_mm = 5.0;
  a.identity.cheek_mm = 3.5;
  a.identity.lip_mm = 5.0;
  a.identity.eye_socket_mm = 8.0;
  a.sites = MakeSites();
  a.neutral.resize(3, static_cast<Eigen::Index>(a.sites.size()));
  for (size_t m = 0; m < a.sites.size(); ++m) {
    const auto& s = a.sites[m];
    // Markers sit 1 mm proud of the skin (2 mm spheres).
    a.neutral.col(static_cast<Eigen::Index>(m)) =
        s.head_target ? s.target_mm : FacePoint(a.identity, s.s, s.t) + Eigen::Vector3d(0, 0, 1.0);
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
