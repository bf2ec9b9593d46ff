#include "stimuli/build/stimulus_set.h"

#include <cairo.h>
#include <stb_image.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <fstream>
#include <nlohmann/json.hpp>

#include "facestudy/common/atomic_output.h"
#include "facestudy/common/input_error.h"
#include "facestudy/common/progress.h"
#include "facestudy/common/version.h"
#include "stimuli/metrics/stimulus_metrics.h"
#include "stimuli/mocap/marker_file.h"
#include "stimuli/model/gltf_export.h"
#include "stimuli/model/obj.h"
#include "stimuli/model/subdivision.h"
#include "stimuli/render/offscreen_renderer.h"
#include "stimuli/retarget/retarget.h"
#include "stimuli/solve/evaluate.h"
#include "stimuli/solve/technique_b.h"
#include "stimuli/solve/weights_file.h"
#include "stimuli/video/h264_writer.h"

namespace facestudy::build {

namespace fs = std::filesystem;
using nlohmann::json;
using Clock = std::chrono::steady_clock;

namespace {

double Since(Clock::time_point t) {
  return std::chrono::duration<double>(Clock::now() - t).count();
}

struct Texture {
  std::vector<uint8_t> rgba;
  int width = 1, height = 1;
};

Texture LoadTexture(const model::BlendshapeModel& m) {
  Texture t;
  if (m.texture.empty()) {
    t.rgba = {200, 160, 140, 255};
    return t;
  }
  int n = 0;
  unsigned char* p = stbi_load(m.texture.c_str(), &t.width, &t.height, &n, 4);
  if (!p) throw InputError(m.texture.string(), 0, "is not a readable PNG");
  t.rgba.assign(p, p + static_cast<size_t>(t.width) * t.height * 4);
  stbi_image_free(p);
  return t;
}

// Per-vertex UVs (2 x V): the first UV each vertex is used with.
Eigen::Matrix2Xf VertexUvs(const model::TriangleMesh& m) {
  Eigen::Matrix2Xf uv = Eigen::Matrix2Xf::Constant(2, m.vertex_count(), 0.5f);
  if (m.uvs.cols() == 0) return uv;
  for (int f = 0; f < m.face_count(); ++f)
    for (int k = 0; k < 3; ++k) uv.col(m.faces(k, f)) = m.uvs.col(m.face_uvs(k, f)).cast<float>();
  return uv;
}

// A grid of RGB images with captions, as PNG bytes (cairo).
std::string Sheet(const std::vector<std::vector<uint8_t>>& images,
                  const std::vector<std::string>& captions, int w, int h, int columns,
                  int scale_down) {
  const int tw = w / scale_down, th = h / scale_down, caption = 18;
  const int rows = static_cast<int>((images.size() + columns - 1) / columns);
  cairo_surface_t* s =
      cairo_image_surface_create(CAIRO_FORMAT_RGB24, columns * tw, rows * (th + caption));
  cairo_t* cr = cairo_create(s);
  cairo_set_source_rgb(cr, 1, 1, 1);
  cairo_paint(cr);
  for (size_t i = 0; i < images.size(); ++i) {
    cairo_surface_t* img = cairo_image_surface_create(CAIRO_FORMAT_RGB24, tw, th);
    cairo_surface_flush(img);
    unsigned char* d = cairo_image_surface_get_data(img);
    const int stride = cairo_image_surface_get_stride(img);
    for (int y = 0; y < th; ++y)
      for (int x = 0; x < tw; ++x) {
        unsigned sum[3] = {0, 0, 0};
        for (int yy = 0; yy < scale_down; ++yy)
          for (int xx = 0; xx < scale_down; ++xx)
            for (int c = 0; c < 3; ++c)
              sum[c] +=
                  images[i]
                        [(static_cast<size_t>(y * scale_down + yy) * w + x * scale_down + xx) * 3 +
                         c];
        const unsigned q = static_cast<unsigned>(scale_down * scale_down);
        uint32_t* px = reinterpret_cast<uint32_t*>(d + y * stride) + x;
        *px = (sum[0] / q) << 16 | (sum[1] / q) << 8 | (sum[2] / q);
      }
    cairo_surface_mark_dirty(img);
    const int cx = static_cast<int>(i % columns) * tw,
              cy = static_cast<int>(i / columns) * (th + caption);
    cairo_set_source_surface(cr, img, cx, cy);
    cairo_paint(cr);
    cairo_surface_destroy(img);
    cairo_set_source_rgb(cr, 0.1, 0.1, 0.1);
    cairo_select_font_face(cr, "DejaVu Sans", CAIRO_FONT_SLANT_NORMAL, CAIRO_FONT_WEIGHT_NORMAL);
    cairo_set_font_size(cr, 12);
    cairo_move_to(cr, cx + 4, cy + th + 13);
    cairo_show_text(cr, captions[i].c_str());
  }
  cairo_destroy(cr);
  std::string png;
  cairo_surface_write_to_png_stream(
      s,
      [](void* c, const unsigned char* data, unsigned int len) {
        static_cast<std::string*>(c)->append(reinterpret_cast<const char*>(data), len);
        return CAIRO_STATUS_SUCCESS;
      },
      &png);
  cairo_surface_destroy(s);
  return png;
}

// Fraction of pixels that differ from the background (the face's share of the frame).
double Coverage(const std::vector<uint8_t>& rgb, const Eigen::Vector3f& bg) {
  long n = 0;
  const int b[3] = {int(std::lround(bg.x() * 255)), int(std::lround(bg.y() * 255)),
                    int(std::lround(bg.z() * 255))};
  for (size_t i = 0; i < rgb.size(); i += 3)
    n += std::abs(rgb[i] - b[0]) + std::abs(rgb[i + 1] - b[1]) + std::abs(rgb[i + 2] - b[2]) > 6;
  return static_cast<double>(n) / static_cast<double>(rgb.size() / 3);
}

// True when any pixel of the outermost row or column is not background.
bool TouchesBorder(const std::vector<uint8_t>& rgb, int w, int h, const Eigen::Vector3f& bg) {
  const int b[3] = {int(std::lround(bg.x() * 255)), int(std::lround(bg.y() * 255)),
                    int(std::lround(bg.z() * 255))};
  auto off = [&](int x, int y) {
    const size_t i = (static_cast<size_t>(y) * w + x) * 3;
    return std::abs(rgb[i] - b[0]) + std::abs(rgb[i + 1] - b[1]) + std::abs(rgb[i + 2] - b[2]) > 24;
  };
  for (int x = 0; x < w; ++x)
    if (off(x, 0) || off(x, h - 1)) return true;
  for (int y = 0; y < h; ++y)
    if (off(0, y) || off(w - 1, y)) return true;
  return false;
}

}  // namespace

std::string StimulusSetSummary::BriefReport() const {
  char b[512];
  std::snprintf(b, sizeof b,
                "%d expressions, %d movies, %d frames in %.1f s (solve %.2f s, mesh %.2f s, render "
                "%.2f s, encode %.2f s)\n"
                "renderer: %s",
                expressions, movies, frames, seconds_total, seconds_solve, seconds_mesh,
                seconds_render, seconds_encode, renderer.c_str());
  return b;
}

StimulusSetOptions ActorsStimulusOptions(const fs::path& actors) {
  StimulusSetOptions o;
  o.basis = actors / "mocap" / "basis";
  o.takes = actors / "mocap" / "takes";
  o.model = actors / "scan";
  if (fs::exists(actors / "ground_truth.json")) o.ground_truth = actors / "ground_truth.json";
  return o;
}

StimulusSetSummary BuildStimulusSet(const StimulusSetOptions& o, const fs::path& out_dir) {
  const auto t_start = Clock::now();
  StimulusSetSummary sum;
  // Inputs first: every problem with them is found before anything is rendered.
  std::vector<std::string> warnings;
  const model::BlendshapeModel scan = model::ReadObjFolder(o.model, &warnings);
  std::vector<std::string> mocap_aus;
  for (const auto& [label, path] : solve::ListAuRecordings(o.basis)) mocap_aus.push_back(label);
  solve::BasisOptions bo;
  bo.aus = o.aus.empty() ? solve::CommonBasis(scan.labels, mocap_aus) : o.aus;
  if (bo.aus.empty())
    throw InputError(o.model.string(), 0, "shares no AU label with the basis " + o.basis.string());
  const solve::MarkerBasis basis = solve::BuildMarkerBasis(o.basis, bo);
  const retarget::Rig rig_a = retarget::RigForAus(scan, basis.aus, o.model.string());
  const int blink_scan = scan.Find("AU45");
  std::vector<fs::path> takes;
  if (!fs::is_directory(o.takes)) throw InputError(o.takes.string(), 0, "is not a folder");
  for (const auto& e : fs::directory_iterator(o.takes)) {
    try {
      mocap::MarkerFormatOf(e.path());
      takes.push_back(e.path());
    } catch (const InputError&) {
    }
  }
  std::sort(takes.begin(), takes.end());
  if (takes.empty()) throw InputError(o.takes.string(), 0, "has no takes (.c3d, .trc, .csv)");
  std::map<std::string, std::string> names;  // file stem -> expression name
  if (!o.ground_truth.empty()) {
    std::ifstream in(o.ground_truth);
    const json gt = json::parse(in, nullptr, false);
    if (gt.is_object() && gt.contains("recordings"))
      for (const auto& r : gt["recordings"])
        names[fs::path(r.value("file", "")).stem().string()] = r.value("name", "");
  }

  AtomicFolder folder(out_dir);
  const fs::path root = folder.staging();
  fs::create_directories(root / "weights");
  fs::create_directories(root / "pictures");
  fs::create_directories(root / "gltf");

  render::RendererOptions ro;
  ro.width = o.width, ro.height = o.height, ro.msaa_samples = o.msaa_samples;
  render::OffscreenRenderer renderer(ro);
  sum.renderer = renderer.driver();
  const model::LoopSubdivision sub =
      model::MakeLoopSubdivision(scan.neutral.faces, scan.neutral.vertex_count());
  const Texture tex = LoadTexture(scan);
  const Eigen::Matrix2Xf uv = VertexUvs(scan.neutral) * sub.uvs_t;
  renderer.SetMesh(sub.faces, uv, tex.rgba, tex.width, tex.height);
  render::Camera cam;
  cam.vertical_fov_deg = 16.0f;
  cam.target = Eigen::Vector3f(0, -4, 0);
  std::vector<uint8_t> rgb;
  auto draw = [&](const Eigen::Matrix3Xf& base) {
    const Eigen::Matrix3Xf v = base * sub.positions_t;
    renderer.Render(v, render::VertexNormals(v, sub.faces), cam, &rgb);
  };

  // Contact sheet: neutral and every shape at full weight.
  {
    std::vector<std::vector<uint8_t>> images;
    std::vector<std::string> captions{"neutral"};
    draw(scan.neutral.vertices.cast<float>());
    images.push_back(rgb);
    for (int k = 0; k < scan.shape_count(); ++k) {
      draw((scan.neutral.vertices + scan.deltas[k]).cast<float>());
      images.push_back(rgb);
      captions.push_back(scan.labels[k]);
    }
    WriteFileAtomically(root / "pictures" / "contact_sheet.png",
                        Sheet(images, captions, o.width, o.height, 8, 4));
  }

  json manifest;
  manifest["generator"] = std::string("facestudy stimuli ") + kVersion;
  manifest["fps"] = o.fps;
  manifest["width"] = o.width;
  manifest["height"] = o.height;
  manifest["codec"] = "h264";
  manifest["pixel_format"] = "yuv420p";
  manifest["renderer"] = sum.renderer;
  manifest["basis"] = basis.aus;
  manifest["motion_blur_subframes"] = 4;
  video::H264Options vo;
  vo.width = o.width, vo.height = o.height, vo.fps = o.fps;
  Progress progress("stimuli", static_cast<int>(takes.size()), o.quiet);
  const Eigen::Vector3f bg = ro.background;
  for (const fs::path& path : takes) {
    const std::string stem = path.stem().string();
    const std::string name = names.count(stem) && !names[stem].empty() ? names[stem] : stem;
    auto t0 = Clock::now();
    const solve::AlignedTake take =
        solve::AlignTake(mocap::ReadMarkerFile(path), path.string(), basis.reference, {});
    solve::CheckSameMarkers(basis, take);
    const solve::Decomposition a = solve::Decompose(basis.B, basis.aus, take, {});
    const solve::TechniqueB tb = solve::MakeTechniqueB(basis, take, a);
    const solve::Decomposition b = solve::Decompose(tb.B, tb.labels, take, {});
    sum.seconds_solve += Since(t0);
    if (name == o.plot_expression) sum.plot_a = a, sum.plot_b = b, sum.plot_rate_hz = take.rate_hz;
    solve::WriteWeightsCsv(a, take.rate_hz, root / "weights" / (stem + "_A.csv"));
    solve::WriteWeightsCsv(b, take.rate_hz, root / "weights" / (stem + "_B.csv"));
    solve::WriteHeadPoseCsv(take.head_to_lab, take.rate_hz,
                            root / "weights" / (stem + "_head_pose.csv"));

    // Technique B's rig: the compound peak shape on the scan model, and the blink.
    retarget::Rig rig_b;
    rig_b.neutral = rig_a.neutral;
    Eigen::Matrix3Xf compound = Eigen::Matrix3Xf::Zero(3, rig_a.neutral.cols());
    for (size_t k = 0; k < rig_a.deltas.size(); ++k)
      compound +=
          static_cast<float>(tb.peak_weights[static_cast<Eigen::Index>(k)]) * rig_a.deltas[k];
    rig_b.deltas.push_back(compound);
    if (tb.labels.size() > 1 && blink_scan >= 0)
      rig_b.deltas.push_back(scan.deltas[blink_scan].cast<float>());

    // Rigid head motion: relative to frame 0, about the face centre of the neutral start.
    Eigen::Vector3d centre_head = Eigen::Vector3d::Zero();
    for (int m = 0; m < take.markers(); ++m)
      centre_head += take.neutral.segment<3>(3 * m) / take.markers();
    const Eigen::Vector3d centre_lab = take.head_to_lab.front() * centre_head;
    const auto motion = retarget::ModelHeadMotion(take.head_to_lab, centre_lab);

    const int sub_per_frame = static_cast<int>(std::lround(take.rate_hz / o.fps));
    const int frames = take.frames() / sub_per_frame;
    metrics::MeshDifference diff;
    json movies, residuals, coverage;
    bool leaves = false;
    for (const char* technique : {"A", "B"}) {
      const bool is_a = technique[0] == 'A';
      const std::string file = stem + "_" + technique + ".mp4";
      video::H264Mp4Writer writer(root / file, vo);
      std::vector<uint16_t> acc(static_cast<size_t>(o.width) * o.height * 3);
      std::vector<uint8_t> frame(acc.size());
      std::vector<std::vector<uint8_t>> strip;
      std::vector<std::string> strip_captions;
      for (int n = 0; n < frames; ++n) {
        std::fill(acc.begin(), acc.end(), 0);
        for (int s = 0; s < sub_per_frame; ++s) {
          const int f = n * sub_per_frame + s;
          auto tm = Clock::now();
          Eigen::Matrix3Xf mesh =
              retarget::Pose(is_a ? rig_a : rig_b, (is_a ? a : b).weights.col(f));
          if (is_a) {
            diff.Add(mesh, retarget::Pose(rig_b, b.weights.col(f)));
          }
          const Eigen::Matrix3f r = motion[f].linear().cast<float>();
          const Eigen::Vector3f t = motion[f].translation().cast<float>();
          mesh = (r * mesh).colwise() + t;
          const Eigen::Matrix3Xf v = mesh * sub.positions_t;
          const Eigen::Matrix3Xf nrm = render::VertexNormals(v, sub.faces);
          sum.seconds_mesh += Since(tm);
          tm = Clock::now();
          renderer.Render(v, nrm, cam, &rgb);
          sum.seconds_render += Since(tm);
          for (size_t i = 0; i < acc.size(); ++i) acc[i] += rgb[i];
        }
        for (size_t i = 0; i < acc.size(); ++i)
          frame[i] = static_cast<uint8_t>((acc[i] + sub_per_frame / 2) / sub_per_frame);
        if (n == 0) coverage[technique] = Coverage(frame, bg);
        leaves |= TouchesBorder(frame, o.width, o.height, bg);
        const auto te = Clock::now();
        writer.Add(frame);
        sum.seconds_encode += Since(te);
        if (n % std::max(1, frames / 8) == 0 && strip.size() < 8) {
          strip.push_back(frame);
          char cap[32];
          std::snprintf(cap, sizeof cap, "%.2f s", n / static_cast<double>(o.fps));
          strip_captions.push_back(cap);
        }
      }
      const auto te = Clock::now();
      writer.Finish();
      sum.seconds_encode += Since(te);
      WriteFileAtomically(root / "pictures" / (stem + "_" + technique + "_filmstrip.png"),
                          Sheet(strip, strip_captions, o.width, o.height, 8, 4));
      movies[technique] = file;
      const Eigen::VectorXd& res = (is_a ? a : b).residual_mm;
      residuals[technique] =
          std::sqrt(res.squaredNorm() / static_cast<double>(std::max<Eigen::Index>(1, res.size())));
      ++sum.movies;
      sum.frames += frames;
    }
    // glTF 2.0 of both techniques: mesh, morph targets, weight and head animation.
    {
      std::ifstream tin(scan.texture, std::ios::binary);
      const std::string png = scan.texture.empty()
                                  ? std::string()
                                  : std::string((std::istreambuf_iterator<char>(tin)), {});
      model::GltfAnimation ga;
      for (int f = 0; f < take.frames(); ++f) ga.times_s.push_back(f / take.rate_hz);
      ga.head = motion;
      ga.weights = a.weights;
      model::WriteGlb(root / "gltf" / (stem + "_A.glb"), scan.neutral, basis.aus, rig_a.deltas, ga,
                      png, name + " (A)");
      ga.weights = b.weights;
      std::vector<std::string> b_names{"peak"};
      if (rig_b.deltas.size() > 1) b_names.push_back("AU45");
      model::WriteGlb(root / "gltf" / (stem + "_B.glb"), scan.neutral, b_names, rig_b.deltas, ga,
                      png, name + " (B)");
    }
    json e;
    e["name"] = name;
    e["gltf"] = {{"A", "gltf/" + stem + "_A.glb"}, {"B", "gltf/" + stem + "_B.glb"}};
    e["take"] = fs::relative(path, o.takes).string();
    e["frames"] = frames;
    e["duration_s"] = frames / static_cast<double>(o.fps);
    e["head_speed_mm_s"] = metrics::HeadSpeedMmPerS(motion, take.rate_hz);
    e["mesh_difference_mm"] = diff.Mean();
    e["movies"] = movies;
    e["residual_mm_rms"] = residuals;
    e["face_coverage_start"] = coverage;
    e["face_touches_frame_border"] = leaves;
    e["peak_frame_120hz"] = tb.peak_frame;
    e["weights"] = {{"A", "weights/" + stem + "_A.csv"},
                    {"B", "weights/" + stem + "_B.csv"},
                    {"head_pose", "weights/" + stem + "_head_pose.csv"}};
    manifest["expressions"].push_back(e);
    ++sum.expressions;
    progress.Step(name);
  }
  progress.Finish();
  WriteFileAtomically(root / "manifest.json", manifest.dump(2) + "\n");
  folder.Commit();
  sum.seconds_total = Since(t_start);
  return sum;
}

}  // namespace facestudy::build
