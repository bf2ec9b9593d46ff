// The protocol's [audio] table: its defaults by the design's kind, every key read, and each
// bad declaration refused at its line with what is allowed.
#include "runner/protocol/audio_reader.h"

#include <gtest/gtest.h>

#include <string>

#include "facestudy/common/input_error.h"
#include "runner/protocol/protocol.h"
#include "tests/runner/temp_dir.h"

namespace facestudy {
namespace {

using AudioFile = test::TempDir;

// A protocol of design `kind`: [audio] on line 10, its keys from line 11.
std::string AudioProtocol(const std::string& kind, const std::string& keys) {
  return "[study]\nname = \"a\"\nstimuli = \"set\"\nblocks = 2\nseed = 5\n\n[design]\nkind = \"" +
         kind + "\"\n\n[audio]\n" + keys;
}

TEST_F(AudioFile, WithoutTheTableTrialsAreSilent) {
  const protocol::Protocol p = protocol::ReadProtocol(Write("p.toml", test::kProtocol));
  EXPECT_FALSE(p.audio.given);
  EXPECT_FALSE(p.audio.plays());
  EXPECT_EQ(p.audio.play, protocol::SoundClip::kNone);
}

TEST_F(AudioFile, DefaultsFollowTheDesign) {
  protocol::Protocol p = protocol::ReadProtocol(Write("p.toml", AudioProtocol("pairs", "")));
  EXPECT_TRUE(p.audio.given);
  EXPECT_EQ(p.audio.play, protocol::SoundClip::kLeft);
  EXPECT_EQ(p.audio.device, "");
  EXPECT_DOUBLE_EQ(p.audio.volume_db, 0);
  EXPECT_TRUE(p.audio.required);
  EXPECT_EQ(p.audio.headphone_check, "none");
  EXPECT_EQ(p.audio.line, 10);
  p = protocol::ReadProtocol(Write("x.toml", AudioProtocol("xab", "")));
  EXPECT_EQ(p.audio.play, protocol::SoundClip::kReference);
  EXPECT_TRUE(p.audio.plays());
}

// A rating design plays the rated clip's sound (the trial's one clip, its left) or none; a
// side, and any sound in a MUSHRA trial, are refused at their line.
TEST_F(AudioFile, ARatingDesignPlaysTheRatedClipOrNone) {
  protocol::Protocol p = protocol::ReadProtocol(Write("p.toml", AudioProtocol("acr", "")));
  EXPECT_EQ(p.audio.play, protocol::SoundClip::kLeft);
  p = protocol::ReadProtocol(Write("n.toml", AudioProtocol("acr", "play = \"none\"\n")));
  EXPECT_FALSE(p.audio.plays());
  auto refused = [&](const std::string& text, int line, const std::string& needle) {
    try {
      protocol::ReadProtocol(Write("bad.toml", text));
      ADD_FAILURE() << needle;
    } catch (const InputError& e) {
      EXPECT_EQ(e.line(), line) << e.what();
      EXPECT_NE(std::string(e.what()).find(needle), std::string::npos) << e.what();
    }
  };
  refused(AudioProtocol("acr", "play = \"left\"\n"), 11,
          "a rating design plays the rated clip's sound (\"rated\") or none");
  refused(
      "[study]\nname = \"a\"\nstimuli = \"set\"\nblocks = 2\nseed = 5\n\n[design]\nkind = "
      "\"mushra\"\nreference = \"A\"\n\n[audio]\n",
      11, "MUSHRA trials play their clips without sound");
}

TEST_F(AudioFile, EveryKeyIsRead) {
  protocol::Protocol p = protocol::ReadProtocol(
      Write("p.toml", AudioProtocol("pairs",
                                    "play = \"right\"\ndevice = \"USB Audio\"\nvolume_db = -6.5\n"
                                    "required = false\nheadphone_check = \"woods2017\"\n")));
  EXPECT_EQ(p.audio.play, protocol::SoundClip::kRight);
  EXPECT_STREQ(protocol::SoundClipName(p.audio.play), "right");
  EXPECT_EQ(p.audio.device, "USB Audio");
  EXPECT_DOUBLE_EQ(p.audio.volume_db, -6.5);
  EXPECT_FALSE(p.audio.required);
  EXPECT_EQ(p.audio.headphone_check, "woods2017");
  p = protocol::ReadProtocol(
      Write("n.toml", AudioProtocol("pairs", "headphone_check = \"none\"\n")));
  EXPECT_EQ(p.audio.headphone_check, "none");
  // An integer level, the ends of the range, "none" and "reference" in an XAB design.
  p = protocol::ReadProtocol(Write("q.toml", AudioProtocol("pairs", "volume_db = 12\n")));
  EXPECT_DOUBLE_EQ(p.audio.volume_db, 12);
  p = protocol::ReadProtocol(Write("q.toml", AudioProtocol("pairs", "volume_db = -60\n")));
  EXPECT_DOUBLE_EQ(p.audio.volume_db, -60);
  p = protocol::ReadProtocol(Write("q.toml", AudioProtocol("pairs", "play = \"none\"\n")));
  EXPECT_TRUE(p.audio.given);
  EXPECT_FALSE(p.audio.plays());
  p = protocol::ReadProtocol(Write("q.toml", AudioProtocol("xab", "play = \"left\"\n")));
  EXPECT_EQ(p.audio.play, protocol::SoundClip::kLeft);
}

TEST_F(AudioFile, BadDeclarationsAreRefusedAtTheirLine) {
  const struct {
    std::string text;
    int line;
    const char* needle;
  } cases[] = {
      {AudioProtocol("pairs", "play = \"reference\"\n"), 11,
       "play = \"reference\" needs an XAB design ([design] kind = \"xab\"), whose trials show a "
       "reference clip; a pairs design plays \"left\", \"right\" or \"none\""},
      {AudioProtocol("xab", "play = \"both\"\n"), 11,
       "play = \"both\": whose sound a trial plays is \"left\" or \"right\""},
      {AudioProtocol("pairs", "device = \"x\"\nvolume_db = 13\n"), 12,
       "volume_db = 13: the level is -60 to +12 dB"},
      {AudioProtocol("pairs", "volume_db = -61\n"), 11, "volume_db = -61: the level is"},
      {AudioProtocol("pairs", "volume_db = nan\n"), 11, "volume_db = undefined: the level is"},
      {AudioProtocol("pairs", "volume_db = inf\n"), 11, "volume_db = inf: the level is"},
      {AudioProtocol("pairs", "volume_db = \"loud\"\n"), 11, "'volume_db' has the wrong type"},
      {AudioProtocol("pairs", "play = 1\n"), 11, "'play' has the wrong type"},
      {AudioProtocol("pairs", "required = \"yes\"\n"), 11, "'required' has the wrong type"},
      {AudioProtocol("pairs", "device = 3\n"), 11, "'device' has the wrong type"},
      {AudioProtocol("pairs", "play = \"left\"\nheadphone_check = \"huggins\"\n"), 12,
       "headphone_check = \"huggins\": the check before an online study's trials is "
       "\"woods2017\" (Woods et al. 2017's antiphase test) or \"none\""},
      {AudioProtocol("pairs", "headphone_check = true\n"), 11,
       "'headphone_check' has the wrong type"},
      {AudioProtocol("pairs", "play = \"left\"\nvolume = 3\n"), 12,
       "unknown key 'volume' in [audio]"},
      {"audio = \"left\"\n" + std::string(test::kProtocol), 1, "audio must be a table"},
  };
  for (const auto& c : cases) {
    const auto [line, why] = test::ProtocolRefusal(Write("p.toml", c.text));
    EXPECT_EQ(line, c.line) << why;
    EXPECT_NE(why.find(c.needle), std::string::npos) << why;
  }
}

}  // namespace
}  // namespace facestudy
