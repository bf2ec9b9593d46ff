#pragma once
// What the analysis tests that compare with R share: whether Rscript can load a package,
// and running one of the reference scripts in tests/tools/ on an input given as text.
// scripts/setup-debian.sh installs R and the packages, so the live comparisons run on the
// README's machine. Where a package is missing they skip with a message, except in CI
// (CI=true, as .ci/run is started) or with FACESTUDY_REQUIRE_REFERENCES=1, where a
// missing reference fails the test: a comparison that skips in CI proves nothing there.

#include <unistd.h>

#include <cstdio>
#include <cstdlib>
#include <string>
#include <vector>

namespace facestudy::test {

// True when `Rscript` runs and loads `package` (e.g. "lme4").
inline bool HasRPackage(const std::string& package) {
  const std::string cmd = "Rscript -e 'suppressMessages(library(" + package + "))' >/dev/null 2>&1";
  return std::system(cmd.c_str()) == 0;
}

// True when a missing reference must fail the test instead of skipping it.
inline bool ReferencesRequired() {
  const char* ci = std::getenv("CI");
  const char* req = std::getenv("FACESTUDY_REQUIRE_REFERENCES");
  return (ci && std::string(ci) == "true") || (req && std::string(req) == "1");
}

// Runs tests/tools/<script> [args] with `input` on its standard input (through a temporary
// file, removed after) and returns what it printed on its standard output; R's messages
// on standard error are dropped. Empty when Rscript cannot be run.
// The numbers of one line an R script printed, in order.
inline std::vector<double> ParseNumbers(const std::string& line) {
  std::vector<double> r;
  for (const char* c = line.c_str();;) {
    char* end = nullptr;
    const double v = std::strtod(c, &end);
    if (end == c) break;
    r.push_back(v), c = end;
  }
  return r;
}

// The rows of a case file for the R scripts: per row "y group1 group2 x_1 ... x_p", the
// x values with 17 significant digits (x: rows x p, row-major access through `x(i, j)`).
template <typename Matrix>
std::string CaseRows(const std::vector<int>& y, const std::vector<int>& group1,
                     const std::vector<int>& group2, const Matrix& x) {
  std::string in;
  char b[64];
  for (size_t i = 0; i < y.size(); ++i) {
    in += std::to_string(y[i]) + " " + std::to_string(group1[i]) + " " + std::to_string(group2[i]);
    for (long j = 0; j < static_cast<long>(x.cols()); ++j) {
      std::snprintf(b, sizeof b, " %.17g", x(static_cast<long>(i), j));
      in += b;
    }
    in += "\n";
  }
  return in;
}

inline std::string RunRScript(const std::string& script, const std::string& input,
                              const std::string& args = {}) {
  const std::string file = "/tmp/facestudy_r_input_" + std::to_string(::getpid()) + ".txt";
  if (FILE* f = std::fopen(file.c_str(), "w")) {
    std::fputs(input.c_str(), f);
    std::fclose(f);
  }
  const std::string cmd = "Rscript " FACESTUDY_SOURCE_DIR "/tests/tools/" + script +
                          (args.empty() ? "" : " " + args) + " < " + file + " 2>/dev/null";
  std::string out;
  if (FILE* r = ::popen(cmd.c_str(), "r")) {
    char buf[4096];
    for (size_t got; (got = std::fread(buf, 1, sizeof buf, r)) > 0;) out.append(buf, got);
    ::pclose(r);
  }
  std::remove(file.c_str());
  return out;
}

}  // namespace facestudy::test

// At the top of a live comparison: skips (or, where references are required, fails) with
// a message naming the Debian package when R cannot load `package`.
#define FACESTUDY_REQUIRE_R_PACKAGE(package, debian)                              \
  do {                                                                            \
    if (!::facestudy::test::HasRPackage(package)) {                               \
      if (::facestudy::test::ReferencesRequired())                                \
        FAIL() << "R with " package " (" debian                                   \
                  ") is required here (CI): run "                                 \
                  "scripts/setup-debian.sh";                                      \
      GTEST_SKIP() << "R with " package " (" debian                               \
                      ") is not installed: compared with the "                    \
                      "known answers only (scripts/setup-debian.sh installs it)"; \
    }                                                                             \
  } while (0)
