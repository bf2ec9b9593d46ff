#include "facestudy/formats/ground_truth.h"

#include "facestudy/common/atomic_output.h"
#include "facestudy/common/names.h"
#include "facestudy/formats/json_fields.h"

namespace facestudy::formats {

using nlohmann::json;

namespace {

std::map<std::string, std::vector<double>> Courses(const JsonField& f, int frames) {
  std::map<std::string, std::vector<double>> out;
  for (const auto& [label, course] : f.Members()) {
    out[label] = course.Numbers();
    if (static_cast<int>(out[label].size()) != frames)
      course.Fail("has " + std::to_string(out[label].size()) + " values for " +
                  std::to_string(frames) + " frames");
  }
  return out;
}

std::vector<std::array<double, 3>> Triples(const JsonField& f, int frames) {
  std::vector<std::array<double, 3>> out;
  for (const JsonField& t : f.Items()) {
    const std::vector<double> v = t.Numbers();
    if (v.size() != 3) t.Fail("is not 3 numbers");
    out.push_back({v[0], v[1], v[2]});
  }
  if (static_cast<int>(out.size()) != frames)
    f.Fail("has " + std::to_string(out.size()) + " entries for " + std::to_string(frames) +
           " frames");
  return out;
}

std::vector<std::array<double, 4>> Quads(const JsonField& f, int frames) {
  std::vector<std::array<double, 4>> out;
  for (const JsonField& t : f.Items()) {
    const std::vector<double> v = t.Numbers();
    if (v.size() != 4) t.Fail("is not 4 numbers");
    out.push_back({v[0], v[1], v[2], v[3]});
  }
  if (static_cast<int>(out.size()) != frames)
    f.Fail("has " + std::to_string(out.size()) + " entries for " + std::to_string(frames) +
           " frames");
  return out;
}

GroundTruthRecording ReadRecording(const JsonField& r) {
  GroundTruthRecording x;
  x.name = r.At("name").String();
  if (!x.name.empty()) CheckLabel(x.name, "expression name", r.file());
  x.file = r.At("file").String();
  const std::string kind = r.At("kind").String();
  if (kind != "single_au" && kind != "complex") r.At("kind").Fail("is not single_au or complex");
  x.single_au = kind == "single_au";
  const long long frames = r.At("frames").Integer();
  if (frames < 0 || frames > 100'000'000) r.At("frames").Fail("is out of range");
  x.frames = static_cast<int>(frames);
  x.duration_s = r.At("duration_s").Number();
  x.recipe = r.String("recipe", "");
  x.weights = Courses(r.At("weights"), x.frames);
  if (r.Has("unmodelled_intensity")) x.unmodelled = Courses(r.At("unmodelled_intensity"), x.frames);
  if (r.Has("head_to_lab")) {
    const JsonField h = r.At("head_to_lab");
    x.head_rotation_vector_rad = Triples(h.At("rotation_vector_rad"), x.frames);
    x.head_translation_mm = Triples(h.At("translation_mm"), x.frames);
  }
  if (r.Has("gaze_in_head_deg")) x.gaze_in_head_deg = Quads(r.At("gaze_in_head_deg"), x.frames);
  if (r.Has("dropped"))
    for (const JsonField& d : r.At("dropped").Items()) {
      Dropout g{d.At("marker").String(), static_cast<int>(d.At("first_frame").Integer()),
                static_cast<int>(d.At("frames").Integer())};
      if (g.first_frame < 0 || g.frames < 0 || g.first_frame + g.frames > x.frames)
        d.Fail("lies outside the recording's frames");
      x.dropped.push_back(g);
    }
  return x;
}

json Courses(const std::map<std::string, std::vector<double>>& m) {
  json j = json::object();
  for (const auto& [label, c] : m) j[label] = c;
  return j;
}

}  // namespace

GroundTruth ReadGroundTruth(const std::filesystem::path& path) {
  const json j = JsonField::Parse(path);
  const JsonField top(j, path.string(), "");
  GroundTruth gt;
  gt.generator = top.String("generator", "");
  if (top.Has("seed")) {
    const JsonField s = top.At("seed");
    if (!s.raw().is_number_unsigned()) s.Fail("is not a non-negative integer");
    gt.seed = s.raw().get<uint64_t>();
  }
  gt.rate_hz = top.At("rate_hz").Number();
  if (!(gt.rate_hz > 0)) top.At("rate_hz").Fail("is not a positive rate");
  gt.marker_noise_mm = top.Number("marker_noise_mm", 0.0);
  gt.head_marker_noise_mm = top.Number("head_marker_noise_mm", 0.0);
  if (top.Has("au_names"))
    for (const auto& [label, name] : top.At("au_names").Members())
      gt.au_names[label] = name.String();
  if (top.Has("scan_actor")) {
    const JsonField s = top.At("scan_actor");
    gt.scan_folder = s.String("folder", gt.scan_folder);
    gt.scan_vertices = static_cast<int>(s.At("vertices").Integer());
    gt.scan_triangles = static_cast<int>(s.At("triangles").Integer());
    gt.scan_shapes = s.At("shapes").Strings();
  }
  if (top.Has("mocap_actor")) {
    const JsonField m = top.At("mocap_actor");
    gt.face_markers = m.At("face_markers").Strings();
    gt.head_markers = m.At("head_markers").Strings();
    gt.actions = m.At("actions").Strings();
    for (const auto& [au, v] : m.At("recorded_peak_intensity").Members())
      gt.recorded_peak_intensity[au] = v.Number();
    for (const auto& [au, v] : m.At("gain").Members()) gt.gain[au] = v.Number();
  }
  for (const JsonField& r : top.At("recordings").Items()) gt.recordings.push_back(ReadRecording(r));
  return gt;
}

void WriteGroundTruth(const GroundTruth& gt, const std::filesystem::path& path) {
  json j;
  j["generator"] = gt.generator;
  j["seed"] = gt.seed;
  j["rate_hz"] = gt.rate_hz;
  j["marker_noise_mm"] = gt.marker_noise_mm;
  j["head_marker_noise_mm"] = gt.head_marker_noise_mm;
  j["au_names"] = gt.au_names;
  j["scan_actor"] = {{"folder", gt.scan_folder},
                     {"vertices", gt.scan_vertices},
                     {"triangles", gt.scan_triangles},
                     {"shapes", gt.scan_shapes}};
  j["mocap_actor"] = {{"face_markers", gt.face_markers},
                      {"head_markers", gt.head_markers},
                      {"actions", gt.actions},
                      {"recorded_peak_intensity", gt.recorded_peak_intensity},
                      {"gain", gt.gain}};
  json recordings = json::array();
  for (const auto& r : gt.recordings) {
    json e;
    e["name"] = r.name;
    e["file"] = r.file;
    e["kind"] = r.single_au ? "single_au" : "complex";
    e["frames"] = r.frames;
    e["duration_s"] = r.duration_s;
    if (!r.recipe.empty()) e["recipe"] = r.recipe;
    e["weights"] = Courses(r.weights);
    e["unmodelled_intensity"] = Courses(r.unmodelled);
    e["head_to_lab"] = {{"rotation_vector_rad", r.head_rotation_vector_rad},
                        {"translation_mm", r.head_translation_mm}};
    if (!r.gaze_in_head_deg.empty()) e["gaze_in_head_deg"] = r.gaze_in_head_deg;
    json d = json::array();
    for (const auto& g : r.dropped)
      d.push_back({{"marker", g.marker}, {"first_frame", g.first_frame}, {"frames", g.frames}});
    e["dropped"] = d;
    recordings.push_back(e);
  }
  j["recordings"] = recordings;
  WriteFileAtomically(path, j.dump(1) + "\n");
}

}  // namespace facestudy::formats
