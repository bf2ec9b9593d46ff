#include "stimuli/solve/evaluate.h"

#include <gtest/gtest.h>

#include <filesystem>

#include "facestudy/common/input_error.h"
#include "stimuli/actors/dataset.h"
#include "stimuli/mocap/c3d.h"
#include "stimuli/model/obj.h"
#include "stimuli/solve/bounded_least_squares.h"
#include "stimuli/solve/technique_b.h"
#include "tests/temp_dir.h"

namespace facestudy::solve {
namespace {
namespace fs = std::filesystem;

class ActorsFixture : public ::testing::Test {
 protected:
  static void SetUpTestSuite() {
    dir_ = new fs::path(test::TempPath("solve"));
    actors::ActorDatasetOptions o;
    o.quiet = true;
    actors::WriteActorDataset(*dir_, o);
  }
  static void TearDownTestSuite() {
    fs::remove_all(*dir_);
    delete dir_;
  }
  static fs::path* dir_;
};
fs::path* ActorsFixture::dir_ = nullptr;

// The figures the motion-analysis issue asks for, on the built-in actors (seed 1).
TEST_F(ActorsFixture, TechniqueAReachesTheAccuracyTargets) {
  EvaluationOptions o;
  o.quiet = true;
  const Evaluation ev = EvaluateOnActors(*dir_, o);
  EXPECT_EQ(ev.basis.size(), 17u);
  ASSERT_EQ(ev.expressions.size(), 24u);
  EXPECT_GE(ev.median_correlation_a, 0.95);
  EXPECT_LE(ev.median_rmse_a, 0.05);
  // Residual within twice the marker noise (0.2 mm per coordinate = 0.35 mm in 3D).
  EXPECT_LE(ev.median_residual_a, 2 * ev.noise_mm * std::sqrt(3.0));
  EXPECT_LE(ev.median_jitter_ratio_a, 2.0);  // the marker low-pass: the figure
  for (const auto& e : ev.expressions) EXPECT_GT(e.aus_scored, 0) << e.name;
}

TEST_F(ActorsFixture, EverySolveSatisfiesKktAndBHasTwoChannels) {
  BasisOptions bo;
  bo.aus = CommonBasis(model::ObjFolderLabels(*dir_ / "scan"),
                       {"AU01", "AU02", "AU04", "AU05", "AU06", "AU07", "AU09", "AU10", "AU12",
                        "AU14", "AU15", "AU17", "AU20", "AU23", "AU25", "AU26", "AU45"});
  const MarkerBasis basis = BuildMarkerBasis(*dir_ / "mocap/basis", bo);
  const std::string file = (*dir_ / "mocap/takes/happy.c3d").string();
  const AlignedTake take = AlignTake(mocap::ReadC3d(file), file, basis.reference, {});
  for (const bool upper : {false, true}) {
    DecomposeOptions o;
    o.upper_bound = upper;
    const Decomposition a = Decompose(basis.B, basis.aus, take, o);
    EXPECT_EQ(a.unconverged_frames, 0);
    EXPECT_LT(a.max_kkt_violation, 1e-8);
    EXPECT_GE(a.weights.minCoeff(), 0.0);
    if (upper) {
      EXPECT_LE(a.weights.maxCoeff(), 1.0);
    }
  }
  const Decomposition a = Decompose(basis.B, basis.aus, take, {});
  const TechniqueB tb = MakeTechniqueB(basis, take, a);
  ASSERT_EQ(tb.labels, (std::vector<std::string>{"peak", "AU45"}));
  const Decomposition b = Decompose(tb.B, tb.labels, take, {});
  EXPECT_LT(b.max_kkt_violation, 1e-8);
  // At its own peak frame the compound shape is (nearly) all the expression.
  EXPECT_NEAR(b.weights(0, tb.peak_frame), 1.0, 0.1);
  // B fits worse than A (two channels instead of 17), but not absurdly so.
  EXPECT_GT(b.residual_mm.mean(), a.residual_mm.mean());
}

TEST_F(ActorsFixture, SmoothingReducesJitter) {
  const MarkerBasis basis = BuildMarkerBasis(*dir_ / "mocap/basis", {});
  const std::string file = (*dir_ / "mocap/takes/sad.c3d").string();
  // Unfiltered markers: the temporal term alone against their noise.
  AlignmentOptions raw;
  raw.lowpass.cutoff_hz = 0;
  const AlignedTake take = AlignTake(mocap::ReadC3d(file), file, basis.reference, raw);
  DecomposeOptions smooth;
  smooth.smooth_lambda = 50;
  auto jitter = [](const Eigen::MatrixXd& w) {
    return (w.rightCols(w.cols() - 1) - w.leftCols(w.cols() - 1)).squaredNorm();
  };
  EXPECT_LT(jitter(Decompose(basis.B, basis.aus, take, smooth).weights),
            0.5 * jitter(Decompose(basis.B, basis.aus, take, {}).weights));
}

TEST_F(ActorsFixture, TakeWithOtherMarkersIsRejectedNamingThem) {
  const MarkerBasis basis = BuildMarkerBasis(*dir_ / "mocap/basis", {});
  const std::string file = (*dir_ / "mocap/takes/happy.c3d").string();
  mocap::MarkerSequence seq = mocap::ReadC3d(file);
  seq.labels[3] = "EXTRA1";
  const AlignedTake take = AlignTake(seq, file, basis.reference, {});
  try {
    CheckSameMarkers(basis, take);
    FAIL();
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("missing NOSEB"), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find("extra EXTRA1"), std::string::npos) << e.what();
  }
}

}  // namespace
}  // namespace facestudy::solve
