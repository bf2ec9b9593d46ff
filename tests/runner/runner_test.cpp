#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <map>

#include "facestudy/common/input_error.h"
#include "runner/protocol/protocol.h"
#include "runner/schedule/schedule.h"
#include "runner/store/study_store.h"

namespace facestudy {
namespace {
namespace fs = std::filesystem;

class TempDir : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = fs::temp_directory_path() /
           ("facestudy_runner_" + std::to_string(::getpid()) + "_" +
            ::testing::UnitTest::GetInstance()->current_test_info()->name());
    fs::remove_all(dir_);
    fs::create_directories(dir_);
  }
  void TearDown() override { fs::remove_all(dir_); }
  fs::path Write(const std::string& name, const std::string& text) {
    std::ofstream(dir_ / name) << text;
    return dir_ / name;
  }
  fs::path dir_;
};

const char* kProtocol = R"([study]
name = "t"
blocks = 6
seed = 11

[pairs]
expressions = ["A1", "A2", "A3", "A4"]

[display]
refresh_hz = 90
movie_fps = 30
)";

protocol::Protocol Resolved(const fs::path& file) {
  protocol::Protocol p = protocol::ReadProtocol(file);
  for (const auto& e : p.expressions) p.pairs.push_back({e, e + "_A.mp4", e + "_B.mp4"});
  return p;
}

using ProtocolTest = TempDir;

TEST_F(ProtocolTest, ShippedProtocolsAreValid) {
  const fs::path root = fs::path(FACESTUDY_SOURCE_DIR) / "protocols";
  const protocol::Protocol c = protocol::ReadProtocol(root / "curio2006.toml");
  EXPECT_EQ(c.blocks, 6);
  EXPECT_TRUE(c.pairs_from_manifest);
  EXPECT_EQ(c.frames_per_movie_frame(), 3);
  EXPECT_EQ(c.questionnaire.size(), 6u);
  const protocol::Protocol q = protocol::ReadProtocol(root / "quick.toml");
  EXPECT_EQ(q.blocks, 2);
  EXPECT_EQ(q.expressions.size(), 4u);
}

TEST_F(ProtocolTest, BadProtocolsNameTheLine) {
  auto expect = [&](const std::string& text, int line, const std::string& needle) {
    const fs::path f = Write("p.toml", text);
    try {
      protocol::ReadProtocol(f);
      ADD_FAILURE() << needle;
    } catch (const InputError& e) {
      EXPECT_EQ(e.line(), line) << e.what();
      EXPECT_NE(std::string(e.what()).find(needle), std::string::npos) << e.what();
    }
  };
  std::string p = kProtocol;
  expect(p + "\n[keys]\nleft = \"LEFT\"\ncolour = \"red\"\n", 15, "unknown key 'colour' in [keys]");
  std::string ratio = kProtocol;
  ratio.replace(ratio.find("refresh_hz = 90"), 15, "refresh_hz = 75");
  expect(ratio, 10, "refresh_hz 75 is not an integer multiple of movie_fps 30");
  std::string odd = kProtocol;
  odd.replace(odd.find("blocks = 6"), 10, "blocks = 5");
  expect(odd, 3, "cannot be counterbalanced over 5 blocks");
  expect("[study\nname = 1\n", 1, "");
}

using ScheduleTest = TempDir;

TEST_F(ScheduleTest, CounterbalancedShuffledAndReproducible) {
  const protocol::Protocol p = Resolved(Write("p.toml", kProtocol));
  const auto a = schedule::MakeSchedule(p, "P01");
  ASSERT_EQ(a.size(), 24u);
  std::map<std::string, int> left;
  for (int b = 1; b <= 6; ++b) {
    std::map<std::string, int> in_block;
    for (const auto& t : a)
      if (t.block == b) ++in_block[t.expression];
    EXPECT_EQ(in_block.size(), 4u);  // every pair once per block
  }
  for (const auto& t : a) left[t.expression] += t.a_left;
  for (const auto& [e, n] : left) EXPECT_EQ(n, 3) << e;  // A left in exactly 3 of 6 blocks
  for (size_t i = 0; i < a.size(); ++i) EXPECT_EQ(a[i].index, static_cast<int>(i) + 1);
  const auto again = schedule::MakeSchedule(p, "P01");
  const auto other = schedule::MakeSchedule(p, "P02");
  bool same = true, differs = false;
  for (size_t i = 0; i < a.size(); ++i) {
    same &= a[i].expression == again[i].expression && a[i].a_left == again[i].a_left;
    differs |= a[i].expression != other[i].expression || a[i].a_left != other[i].a_left;
  }
  EXPECT_TRUE(same);
  EXPECT_TRUE(differs);
}

using StoreTest = TempDir;

TEST_F(StoreTest, ResumesAtTheFirstUnansweredTrialAndNeverRecordsTwice) {
  const protocol::Protocol p = Resolved(Write("p.toml", kProtocol));
  const auto plan = schedule::MakeSchedule(p, "P01");
  {
    store::StudyStore s(dir_);
    s.SavePlan("P01", plan);
    const long long session = s.StartSession("P01", {"test", "none", "paced", "0", 60});
    for (int t = 1; t <= 5; ++t)
      s.RecordTrial(session, {"P01", plan[t - 1].expression, plan[t - 1].block, t,
                              plan[t - 1].a_left, true, 1, 0.8, 90, 0});
    EXPECT_THROW(
        s.RecordTrial(session, {"P01", plan[0].expression, 1, 1, true, true, 1, 0.8, 90, 0}),
        std::exception);
  }
  store::StudyStore s(dir_);  // reopened, as after a crash
  EXPECT_EQ(s.FirstUnanswered("P01"), 6);
  EXPECT_EQ(s.Trials().size(), 5u);
  EXPECT_FALSE(s.IsFinished("P01"));
  EXPECT_NO_THROW(s.SavePlan("P01", plan));  // the same list again is fine
  auto changed = plan;
  changed[0].a_left = !changed[0].a_left;
  EXPECT_THROW(s.SavePlan("P01", changed), InputError);
}

}  // namespace
}  // namespace facestudy
