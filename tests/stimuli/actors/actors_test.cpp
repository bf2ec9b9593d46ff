#include <gtest/gtest.h>

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <set>

#include "facestudy/formats/ground_truth.h"
#include "stimuli/actors/action_units.h"
#include "stimuli/actors/dataset.h"
#include "stimuli/actors/mocap_actor.h"
#include "stimuli/actors/scan_actor.h"
#include "stimuli/mocap/c3d.h"
#include "stimuli/model/obj.h"

namespace facestudy::actors {
namespace {
namespace fs = std::filesystem;

const ScanActor& Scan() {
  static const ScanActor a = MakeScanActor(1);
  return a;
}

// Index of the scan-actor vertex nearest to the face point (s, t) (upper-lip copies win).
int Nearest(double s, double t) {
  const Eigen::Vector3d p = FacePoint(Scan().identity, s, t);
  Eigen::Index best;
  (Scan().model.neutral.vertices.colwise() - p).colwise().squaredNorm().minCoeff(&best);
  return static_cast<int>(best);
}

Eigen::Vector3d Shape(const std::string& label, int vertex) {
  const int k = Scan().model.Find(label);
  EXPECT_GE(k, 0) << label;
  return Scan().model.deltas[k].col(vertex);
}

TEST(ScanActor, MeshSizeAndShapes) {
  const auto& m = Scan().model;
  EXPECT_GT(m.neutral.vertex_count(), 3900);
  EXPECT_LT(m.neutral.vertex_count(), 4100);
  EXPECT_GE(m.shape_count(), 30);
  for (const char* l : {"AU01", "AU02", "AU04", "AU05", "AU06",  "AU07",  "AU09",  "AU10",
                        "AU12", "AU14", "AU15", "AU16", "AU17",  "AU20",  "AU23",  "AU24",
                        "AU25", "AU26", "AU27", "AU45", "AU12L", "AU12R", "AU45L", "AU45R"})
    EXPECT_GE(m.Find(l), 0) << l;
  EXPECT_EQ(m.neutral.uvs.cols(), m.neutral.vertex_count());
  EXPECT_FALSE(Scan().texture_png.empty());
  EXPECT_EQ(Scan().texture_png.substr(1, 3), "PNG");
}

TEST(ScanActor, LipsHaveAPartingLine) {
  // Between the mouth corners, upper and lower lip vertices coincide in the neutral
  // pose and separate when the jaw drops.
  const auto& v = Scan().model.neutral.vertices;
  const Eigen::Matrix3Xd& jaw = Scan().model.deltas[Scan().model.Find("AU26")];
  int pairs = 0;
  for (Eigen::Index i = 0; i + 1 < v.cols(); ++i)
    if ((v.col(i) - v.col(i + 1)).norm() < 1e-9 && (jaw.col(i) - jaw.col(i + 1)).norm() > 1.0)
      ++pairs;
  EXPECT_GE(pairs, 15);
}

TEST(ScanActor, ShapesMoveWhereFacsSays) {
  const double M = kMouthT;
  EXPECT_GT(Shape("AU01", Nearest(0.14, 0.46)).y(), 5.0);   // inner brow up
  EXPECT_GT(Shape("AU02", Nearest(0.5, 0.45)).y(), 5.0);    // outer brow up
  EXPECT_LT(Shape("AU04", Nearest(0.18, 0.43)).y(), -3.0);  // brow down
  const Eigen::Vector3d corner = Shape("AU12", Nearest(0.30, M));
  EXPECT_GT(corner.x(), 3.0);  // lip corner pulled outwards (the +s corner)...
  EXPECT_GT(corner.y(), 3.0);  // ...and up
  EXPECT_LT(Shape("AU15", Nearest(0.30, M)).y(), -3.0);              // corner down
  EXPECT_LT(Shape("AU26", Nearest(0.0, -0.8)).y(), -8.0);            // chin drops
  EXPECT_GT(Shape("AU17", Nearest(0.0, -0.8)).y(), 3.0);             // chin up
  EXPECT_LT(Shape("AU45", Nearest(kEyeS, kEyeT + 0.03)).y(), -6.0);  // upper lid down
  EXPECT_GT(Shape("AU05", Nearest(kEyeS, kEyeT + 0.045)).y(), 2.0);  // upper lid up
  EXPECT_GT(Shape("AU09", Nearest(0.09, 0.16)).y(), 2.0);            // nose sides up
}

TEST(ScanActor, UnilateralShapesStayOnTheirSide) {
  const auto& d = Scan().model.deltas[Scan().model.Find("AU12L")];
  const int left = Nearest(0.30, kMouthT), right = Nearest(-0.30, kMouthT);
  EXPECT_GT(d.col(left).norm(), 5.0);
  EXPECT_LT(d.col(right).norm(), 0.05 * d.col(left).norm());
  const auto& both = Scan().model.deltas[Scan().model.Find("AU12")];
  EXPECT_TRUE(both.isApprox(d + Scan().model.deltas[Scan().model.Find("AU12R")], 1e-6));
}

TEST(MocapActor, MarkersActionsAndCommonBasis) {
  const MocapActor a = MakeMocapActor(1);
  EXPECT_EQ(a.sites.size(), 72u);
  std::set<std::string> labels;
  for (const auto& s : a.sites) labels.insert(s.label);
  EXPECT_EQ(labels.size(), 72u);
  EXPECT_EQ(MocapActorLabels().size(), 25u);
  std::vector<std::string> common;
  const auto scan = ScanActorLabels();
  for (const auto& l : MocapActorLabels())
    if (std::find(scan.begin(), scan.end(), l) != scan.end()) common.push_back(l);
  EXPECT_EQ(common.size(), 17u);
  // Another identity: the mocap actor's face is narrower and longer.
  EXPECT_LT(a.identity.half_width_mm, Scan().identity.half_width_mm);
  EXPECT_GT(a.identity.half_height_mm, Scan().identity.half_height_mm);
}

TEST(MocapActor, SingleAuRecordingPeaksInTheMiddleAndHeadTargetIsRigid) {
  const MocapActor a = MakeMocapActor(1);
  Random rng(3);
  const Recording r = PerformSingleAu(a, "AU12", rng);
  EXPECT_EQ(r.markers.markers(), 72);
  EXPECT_EQ(r.markers.rate_hz, 120.0);
  const auto& w = r.weights.at("AU12");
  EXPECT_DOUBLE_EQ(w.front(), 0.0);
  EXPECT_NEAR(*std::max_element(w.begin(), w.end()), 1.0, 1e-12);  // the peak is its own scale
  // Distances between head-target markers vary by noise only (0.1 mm per coordinate).
  std::vector<double> d;
  for (int f = 0; f < r.markers.frames(); ++f)
    if (!r.markers.missing(f, 69) && !r.markers.missing(f, 70))
      d.push_back((r.markers.at(f, 69) - r.markers.at(f, 70)).norm());
  double mean = 0, var = 0;
  for (double x : d) mean += x / d.size();
  for (double x : d) var += (x - mean) * (x - mean) / (d.size() - 1);
  EXPECT_NEAR(std::sqrt(var), kHeadMarkerNoiseMm * std::sqrt(2.0), 0.03);
  EXPECT_NEAR(mean, 150.0, 0.2);
}

TEST(MocapActor, TwelveComplexExpressionsOfTwoToEightSeconds) {
  const auto scripts = ComplexExpressions();
  ASSERT_EQ(scripts.size(), 12u);
  std::set<std::string> names;
  for (const auto& s : scripts) {
    names.insert(s.name);
    EXPECT_GE(s.duration_s, 2.0) << s.name;
    EXPECT_LE(s.duration_s, 8.0) << s.name;
    for (const auto& e : s.aus)
      EXPECT_LE(e.onset_s + e.rise_s + e.hold_s + e.fall_s, s.duration_s - 0.2 + 1e-9)
          << s.name << " " << e.au;
  }
  for (const char* n :
       {"Agreement Continue", "Agreement Yes", "Confusion", "Disagreement", "Disgust",
        "Staged Fear", "Fear", "Happy", "Sad", "Surprise", "Thinking Problem", "Thinking Remember"})
    EXPECT_TRUE(names.count(n)) << n;
}

class DatasetTest : public ::testing::Test {
 protected:
  static void SetUpTestSuite() {
    dir_ = new fs::path(fs::temp_directory_path() /
                        ("facestudy_actors_" + std::to_string(::getpid())));
    ActorDatasetOptions o;
    o.quiet = true;
    summary_ = WriteActorDataset(*dir_, o);
  }
  static void TearDownTestSuite() {
    fs::remove_all(*dir_);
    delete dir_;
  }
  static fs::path* dir_;
  static ActorDatasetSummary summary_;
};
fs::path* DatasetTest::dir_ = nullptr;
ActorDatasetSummary DatasetTest::summary_;

TEST_F(DatasetTest, EveryRecordingReadsBackWithItsGroundTruth) {
  const formats::GroundTruth gt = formats::ReadGroundTruth(*dir_ / "ground_truth.json");
  ASSERT_EQ(gt.recordings.size(), 37u);
  int complex = 0;
  for (const auto& r : gt.recordings) {
    const auto seq = mocap::ReadC3d(*dir_ / r.file);
    EXPECT_EQ(seq.markers(), 72);
    EXPECT_EQ(seq.rate_hz, 120.0);
    EXPECT_EQ(seq.frames(), r.frames);
    // Missing samples are exactly the recorded dropouts, none longer than 0.3 s.
    long dropped = 0;
    for (const auto& d : r.dropped) {
      const int m = seq.Find(d.marker);
      ASSERT_GE(m, 0);
      EXPECT_LE(d.frames, 36);
      for (int k = 0; k < d.frames; ++k) EXPECT_TRUE(seq.missing(d.first_frame + k, m));
      dropped += d.frames;
    }
    EXPECT_EQ(mocap::CountMissing(seq), dropped) << r.name;
    EXPECT_EQ(r.head_translation_mm.size(), static_cast<size_t>(seq.frames()));
    if (!r.single_au) {
      ++complex;
      EXPECT_TRUE(r.weights.count("AU45")) << "spontaneous blinks in " << r.name;
    }
  }
  EXPECT_EQ(complex, 12);
  const auto model = model::ReadObjFolder(*dir_ / "scan");
  EXPECT_EQ(model.shape_count(), 38);
  EXPECT_FALSE(model.texture.empty());
}

TEST_F(DatasetTest, SameSeedSameBytesOtherSeedOtherNoise) {
  const fs::path again = *dir_ / "../facestudy_actors_again";
  ActorDatasetOptions o;
  o.quiet = true;
  WriteActorDataset(again, o);
  auto bytes = [](const fs::path& p) {
    std::ifstream in(p, std::ios::binary);
    return std::string((std::istreambuf_iterator<char>(in)), {});
  };
  EXPECT_EQ(bytes(again / "mocap/takes/happy.c3d"), bytes(*dir_ / "mocap/takes/happy.c3d"));
  EXPECT_EQ(bytes(again / "scan/AU12.obj"), bytes(*dir_ / "scan/AU12.obj"));
  o.seed = 2;
  WriteActorDataset(again, o);
  EXPECT_NE(bytes(again / "mocap/takes/happy.c3d"), bytes(*dir_ / "mocap/takes/happy.c3d"));
  fs::remove_all(again);
}

}  // namespace
}  // namespace facestudy::actors
