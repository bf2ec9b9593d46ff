#include <gtest/gtest.h>

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <set>

#include "facestudy/formats/ground_truth.h"
#include "stimuli/actors/dataset.h"
#include "stimuli/actors/facs_table.h"
#include "stimuli/actors/ict_head.h"
#include "stimuli/actors/mocap_actor.h"
#include "stimuli/actors/scan_actor.h"
#include "stimuli/mocap/c3d.h"
#include "stimuli/model/obj.h"
#include "tests/temp_dir.h"

namespace facestudy::actors {
namespace {
namespace fs = std::filesystem;

const ScanActor& Scan() {
  static const ScanActor a = MakeScanActor(1);
  return a;
}

// The scan actor's vertex of Multi-PIE landmark k (0-67).
int Lm(int k) {
  return Landmark(BuiltinFaceAsset(), k);
}

Eigen::Vector3d Shape(const std::string& label, int vertex) {
  const int k = Scan().model.Find(label);
  EXPECT_GE(k, 0) << label;
  return Scan().model.deltas[k].col(vertex);
}

TEST(ScanActor, TheIctHeadWithEveryAuOfTheTable) {
  const auto& m = Scan().model;
  EXPECT_EQ(m.neutral.vertex_count(), 25959);
  EXPECT_EQ(m.shape_count(), static_cast<int>(FacsTable().size()));
  EXPECT_EQ(m.shape_count(), 57);
  for (const char* l : {"AU01", "AU02", "AU04", "AU05", "AU06",  "AU07",  "AU09",  "AU10",
                        "AU12", "AU14", "AU15", "AU16", "AU17",  "AU20",  "AU23",  "AU24",
                        "AU25", "AU26", "AU27", "AU45", "AU12L", "AU12R", "AU45L", "AU45R"})
    EXPECT_GE(m.Find(l), 0) << l;
  for (const char* part : {"face", "head_neck", "mouth_socket", "gums_tongue", "teeth_front_upper",
                           "eyeball_iris_left", "eyelashes_right"})
    EXPECT_NE(std::find(m.neutral.part_names.begin(), m.neutral.part_names.end(), part),
              m.neutral.part_names.end())
        << part;
  EXPECT_EQ(m.neutral.face_parts.size(), static_cast<size_t>(m.neutral.face_count()));
  EXPECT_EQ(Scan().texture_png.substr(1, 3), "PNG");
  // A face of adult size, in millimetres: the jaw landmarks 0 and 16 about 15 cm apart.
  const double width = (m.neutral.vertices.col(Lm(0)) - m.neutral.vertices.col(Lm(16))).norm();
  EXPECT_GT(width, 120.0);
  EXPECT_LT(width, 170.0);
}

TEST(ScanActor, ShapesMoveWhereFacsSays) {
  EXPECT_GT(Shape("AU01", Lm(21)).y(), 3.0);             // inner brow up (right brow, inner end)
  EXPECT_GT(Shape("AU02", Lm(26)).y(), 3.0);             // outer brow up (left brow, outer end)
  EXPECT_LT(Shape("AU04", Lm(22)).y(), -1.5);            // brow down
  const Eigen::Vector3d corner = Shape("AU12", Lm(54));  // the actor's left mouth corner
  EXPECT_GT(corner.x(), 2.0);                            // pulled outwards...
  EXPECT_GT(corner.y(), 2.0);                            // ...and up
  EXPECT_LT(Shape("AU15", Lm(54)).y(), -2.0);            // corner down
  EXPECT_LT(Shape("AU26", Lm(8)).y(), -8.0);             // chin drops
  EXPECT_LT(Shape("AU27", Lm(8)).y(), Shape("AU26", Lm(8)).y());
  EXPECT_LT(Shape("AU45", Lm(44)).y(), -4.0);  // upper lid down
  EXPECT_GT(Shape("AU05", Lm(44)).y(), 1.0);   // upper lid up
}

TEST(ScanActor, UnilateralShapesStayOnTheirSide) {
  const auto& d = Scan().model.deltas[Scan().model.Find("AU12L")];
  const int left = Lm(54), right = Lm(48);
  EXPECT_GT(d.col(left).norm(), 5.0);
  EXPECT_LT(d.col(right).norm(), 0.05 * d.col(left).norm());
  const auto& both = Scan().model.deltas[Scan().model.Find("AU12")];
  EXPECT_TRUE(both.isApprox(d + Scan().model.deltas[Scan().model.Find("AU12R")], 1e-6));
}

TEST(FacsTable, EveryShapeExistsAndArkitNamesMap) {
  for (const auto* table : {&FacsTable(), &MocapOnlyActions()})
    for (const auto& e : *table) {
      EXPECT_FALSE(e.terms.empty()) << e.label;
      for (const auto& t : e.terms)
        EXPECT_NE(BuiltinFaceAsset().FindShape(t.shape), nullptr) << e.label << " " << t.shape;
    }
  EXPECT_EQ(IctShapeName("mouthSmileLeft"), "mouthSmile_L");
  EXPECT_EQ(IctShapeName("eyeBlinkRight"), "eyeBlink_R");
  EXPECT_EQ(IctShapeName("jawOpen"), "jawOpen");
  EXPECT_EQ(IctShapeName("browInnerUp_L"), "browInnerUp_L");
  EXPECT_EQ(IctShapeName("smile"), "");
  // The mocap-only actions are not scan shapes.
  for (const auto& e : MocapOnlyActions()) EXPECT_LT(Scan().model.Find(e.label), 0) << e.label;
}

TEST(MocapActor, MarkersActionsAndCommonBasis) {
  const MocapActor a = MakeMocapActor(1);
  EXPECT_EQ(a.sites.size(), 72u);
  std::set<std::string> labels;
  std::set<int> vertices;
  for (const auto& s : a.sites) {
    labels.insert(s.label);
    if (!s.head_target) vertices.insert(s.vertex);
  }
  EXPECT_EQ(labels.size(), 72u);
  EXPECT_EQ(vertices.size(), 69u);  // every face marker on a vertex of its own
  EXPECT_EQ(MocapActorLabels().size(), 20u);
  std::vector<std::string> common;
  const auto scan = ScanActorLabels();
  for (const auto& l : MocapActorLabels())
    if (std::find(scan.begin(), scan.end(), l) != scan.end()) common.push_back(l);
  EXPECT_EQ(common.size(), 17u);
  // Another person: the two heads differ by millimetres, not micrometres.
  const Person p = MakePerson(BuiltinFaceAsset(), a.identity);
  const double diff = (p.neutral - Scan().model.neutral.vertices).colwise().norm().mean();
  EXPECT_GT(diff, 3.0);
  // Markers sit on the skin they move with: LMC (mouth corner) moves with AU12.
  const auto it = std::find_if(a.sites.begin(), a.sites.end(),
                               [](const MarkerSite& s) { return s.label == "LMC"; });
  ASSERT_NE(it, a.sites.end());
  EXPECT_GT(a.Delta("AU12").col(it - a.sites.begin()).norm(), 4.0);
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
  EXPECT_NEAR(mean, 160.0, 0.2);  // HEADL and HEADR 160 mm apart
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
    dir_ = new fs::path(test::TempPath("actors"));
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
  ASSERT_EQ(gt.recordings.size(), 32u);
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
  EXPECT_EQ(model.shape_count(), 57);
  EXPECT_EQ(model.neutral.part_names, Scan().model.neutral.part_names);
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
