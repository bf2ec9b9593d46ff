// Benchmark of the per-frame AU decomposition (the motion-analysis issue's figures):
// our warm-started active-set NNLS on the Gram form, B'd included, against a textbook
// Lawson-Hanson on the full matrix, on the 12 complex expressions of the built-in
// actors (69 face markers + 3 head markers, 17 AUs), one core. Prints medians over
// repeats and the ratio, and the time of a whole 10 s take at 120 Hz.
//
//   build/release/bench/solve_bench [repeats]

#include <unistd.h>
#include <algorithm>
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <filesystem>

#include "bench/bench_util.h"
#include "stimuli/actors/dataset.h"
#include "stimuli/mocap/marker_file.h"
#include "stimuli/model/obj.h"
#include "stimuli/solve/bounded_least_squares.h"
#include "stimuli/solve/decompose.h"
#include "stimuli/solve/evaluate.h"
#include "stimuli/solve/marker_basis.h"

using namespace facestudy;
namespace fs = std::filesystem;
using bench::Clock;
using bench::Median;

int main(int argc, char** argv) {
  const int repeats = argc > 1 ? std::atoi(argv[1]) : 21;
  const fs::path dir =
      fs::temp_directory_path() / ("facestudy_bench_" + std::to_string(::getpid()));
  actors::ActorDatasetOptions ao;
  ao.quiet = true;
  actors::WriteActorDataset(dir, ao);
  std::vector<std::string> mocap;
  for (const auto& [label, path] : solve::ListAuRecordings(dir / "mocap/basis"))
    mocap.push_back(label);
  solve::BasisOptions bo;
  bo.aus = solve::CommonBasis(model::ObjFolderLabels(dir / "scan"), mocap);
  const solve::MarkerBasis basis = solve::BuildMarkerBasis(dir / "mocap/basis", bo);
  std::vector<solve::AlignedTake> takes;
  long frames = 0;
  for (const auto& e : fs::directory_iterator(dir / "mocap/takes")) {
    takes.push_back(
        solve::AlignTake(mocap::ReadMarkerFile(e.path()), e.path().string(), basis.reference, {}));
    frames += takes.back().frames();
  }
  const Eigen::MatrixXd& B = basis.B;
  const int k = basis.size();
  // d per frame, precomputed: the benchmark times B'd and the solve.
  std::vector<Eigen::MatrixXd> D;
  for (const auto& t : takes) D.push_back(t.aligned.colwise() - t.neutral);

  std::vector<double> ours, textbook;
  double checksum = 0;
  for (int r = 0; r < repeats; ++r) {
    solve::BoundedLsSolver solver;
    solver.SetGram(B.transpose() * B);
    Eigen::VectorXd w(k), c(k);
    auto t0 = Clock::now();
    for (const auto& d : D) {
      w.setZero();
      for (Eigen::Index f = 0; f < d.cols(); ++f) {
        c.noalias() = B.transpose() * d.col(f);
        solver.Solve(c, w);
        checksum += w[0];
      }
    }
    ours.push_back(std::chrono::duration<double>(Clock::now() - t0).count() / frames);
    t0 = Clock::now();
    for (const auto& d : D)
      for (Eigen::Index f = 0; f < d.cols(); ++f) checksum += solve::TextbookNnls(B, d.col(f))[0];
    textbook.push_back(std::chrono::duration<double>(Clock::now() - t0).count() / frames);
  }
  // A 10 s take at 120 Hz: the longest take tiled to 1200 frames, the whole Decompose.
  const solve::AlignedTake* longest = &takes[0];
  for (const auto& t : takes)
    if (t.frames() > longest->frames()) longest = &t;
  solve::AlignedTake ten = *longest;
  ten.aligned.resize(longest->aligned.rows(), 1200);
  for (int f = 0; f < 1200; ++f) ten.aligned.col(f) = longest->aligned.col(f % longest->frames());
  std::vector<double> take_ms;
  for (int r = 0; r < repeats; ++r) {
    const auto t0 = Clock::now();
    const solve::Decomposition dec = solve::Decompose(B, basis.aus, ten, {});
    take_ms.push_back(std::chrono::duration<double, std::milli>(Clock::now() - t0).count());
    checksum += dec.weights(0, 0);
  }
  fs::remove_all(dir);

  const double a = Median(ours) * 1e6, b = Median(textbook) * 1e6;
  std::printf(
      "AU decomposition: %zu takes, %ld frames, %ld markers x %d AUs, %d repeats (medians)\n",
      takes.size(), frames, static_cast<long>(B.rows() / 3), k, repeats);
  std::printf("  %-52s %8.3f us/frame\n", "active set, Gram form, warm start (B'd included)", a);
  std::printf("  %-52s %8.3f us/frame\n", "textbook Lawson-Hanson, full matrix, cold start", b);
  std::printf("  %-52s %8.1fx\n", "ratio (textbook / ours)", b / a);
  std::printf("  %-52s %8.3f ms\n", "whole 10 s take at 120 Hz (Decompose, 1200 frames)",
              Median(take_ms));
  std::printf("(checksum %.3f)\n", checksum);
  return 0;
}
