// `facestudy links` as a library call: every link it writes joins a study that requires
// signed links, by the server's own check (WebStudy::Join), and a tampered one does not;
// the CSV reads back as the links, the file is its owner's alone, and a bad address is
// refused before anything is written.
#include "runner/web/signed_links.h"

#include <gtest/gtest.h>

#include <filesystem>
#include <functional>
#include <map>
#include <nlohmann/json.hpp>
#include <set>
#include <string>

#include "facestudy/common/csv.h"
#include "facestudy/common/input_error.h"
#include "runner/web/web_study.h"
#include "tests/runner/temp_dir.h"

namespace facestudy::web {
namespace {
namespace fs = std::filesystem;

class SignedLinksTest : public test::TempDir {
 protected:
  // The runner tests' small protocol, with [online] require_signed_links as given.
  fs::path Protocol(bool require) {
    return Write("p.toml", std::string(test::kProtocol) + "\n[online]\nrequire_signed_links = " +
                               (require ? "true" : "false") + "\n");
  }
  SignedLinksOptions Options(bool require, int count) {
    SignedLinksOptions o;
    o.protocol = Protocol(require);
    o.study = dir_ / "study";
    o.base_url = "https://lab.example/study";
    o.count = count;
    return o;
  }
  // The value of `key` in the query of `link` (up to the next '&').
  static std::string QueryValue(const std::string& link, const std::string& key) {
    const size_t at = link.find(key + "=");
    if (at == std::string::npos) return {};
    const size_t from = at + key.size() + 1;
    return link.substr(from, link.find('&', from) - from);
  }
  // The status of `f`: a WebError's, else 200.
  static int Status(const std::function<void()>& f) {
    try {
      f();
    } catch (const WebError& e) {
      return e.status;
    }
    return 200;
  }
};

TEST_F(SignedLinksTest, EveryLinkJoinsByTheServersCheckAndATamperedOneDoesNot) {
  const SignedLinksSummary s = WriteSignedLinks(Options(true, 5));
  ASSERT_EQ(s.links.size(), 5u);
  EXPECT_TRUE(s.warnings.empty());
  const protocol::Protocol p = test::ResolvedWithStandIns(dir_ / "p.toml");
  ASSERT_TRUE(p.online.require_signed_links);
  std::map<std::string, std::string> urls;
  for (const auto& pair : p.pairs) urls[pair.movie_a] = "/a", urls[pair.movie_b] = "/b";
  WebStudy w(p, dir_ / "study", urls);  // the same study: the secret the links were signed by
  std::set<std::string> ids;
  for (const SignedLink& l : s.links) {
    ids.insert(l.participant);
    ASSERT_EQ(l.participant.size(), 13u);
    EXPECT_EQ(l.participant[0], 'p');
    EXPECT_EQ(l.participant.find_first_not_of("0123456789abcdef", 1), std::string::npos);
    EXPECT_EQ(l.link.rfind("https://lab.example/study?participant=" + l.participant + "&sig=", 0),
              0u);
    EXPECT_EQ(QueryValue(l.link, "participant"), l.participant);
    const std::string sig = QueryValue(l.link, "sig");
    EXPECT_EQ(sig, w.LinkSignature(l.participant));
    const nlohmann::json joined = nlohmann::json::parse(
        w.Join(nlohmann::json{{"participant", l.participant}, {"sig", sig}}.dump()));
    EXPECT_EQ(joined["participant"], w.Pseudonym(l.participant));
    std::string wrong = sig;
    wrong[0] = wrong[0] == '0' ? '1' : '0';
    EXPECT_EQ(Status([&] {
                w.Join(nlohmann::json{{"participant", l.participant}, {"sig", wrong}}.dump());
              }),
              403);
  }
  EXPECT_EQ(ids.size(), 5u);
}

TEST_F(SignedLinksTest, TheCsvReadsBackAsTheLinksAndIsItsOwnersAlone) {
  SignedLinksOptions o = Options(false, 3);
  o.base_url = "https://lab.example/s?lang=de,en";  // a query, and a comma that is quoted
  const SignedLinksSummary s = WriteSignedLinks(o);
  EXPECT_EQ(s.out, dir_ / "study" / "links.csv");
  EXPECT_EQ(s.BriefReport(), "wrote 3 signed links to " + (dir_ / "study" / "links.csv").string());
  ASSERT_EQ(s.warnings.size(), 1u);
  EXPECT_EQ(s.warnings[0], (dir_ / "p.toml").string() +
                               ": [online] require_signed_links is not set: serve accepts "
                               "unsigned ids too");
  const CsvTable t = ReadCsvTable(s.out);
  EXPECT_EQ(t.header, (std::vector<std::string>{"participant", "link"}));
  ASSERT_EQ(t.rows.size(), 3u);
  for (size_t i = 0; i < t.rows.size(); ++i) {
    EXPECT_EQ(t.rows[i][0], s.links[i].participant);
    EXPECT_EQ(t.rows[i][1], s.links[i].link);
    EXPECT_EQ(s.links[i].link.rfind("https://lab.example/s?lang=de,en&participant=", 0), 0u);
  }
  const fs::perms group_or_others = fs::perms::group_all | fs::perms::others_all;
  EXPECT_EQ(fs::status(s.out).permissions() & group_or_others, fs::perms::none);
  EXPECT_EQ(fs::status(dir_ / "study" / "web_secret").permissions() & group_or_others,
            fs::perms::none);
  o.out = dir_ / "elsewhere.csv";
  EXPECT_EQ(WriteSignedLinks(o).out, dir_ / "elsewhere.csv");
  EXPECT_TRUE(fs::exists(dir_ / "elsewhere.csv"));
}

TEST_F(SignedLinksTest, ABadAddressIsRefusedBeforeAnythingIsWritten) {
  SignedLinksOptions o = Options(true, 2);
  o.base_url = "ftp://x";
  try {
    WriteSignedLinks(o);
    ADD_FAILURE() << "an ftp address was taken";
  } catch (const InputError& e) {
    EXPECT_STREQ(e.what(), "`base_url`: must start with https:// or http://");
  }
  EXPECT_FALSE(fs::exists(dir_ / "study"));
  for (const char* url : {"https://lab.example/a b", "https://lab.example/#x",
                          "https://lab.example/\"", "http://lab.example/\x7f"}) {
    EXPECT_THROW(CheckBaseUrl(url), InputError) << url;
  }
  EXPECT_NO_THROW(CheckBaseUrl("http://127.0.0.1:8080/"));
  o.base_url = "https://lab.example/";
  o.count = 0;
  EXPECT_THROW(WriteSignedLinks(o), InputError);
  EXPECT_FALSE(fs::exists(dir_ / "study"));
}

TEST(ParticipantLink, TakesAQueryThatIsThereAlready) {
  EXPECT_EQ(ParticipantLink("https://x/", "p1", "ab"), "https://x/?participant=p1&sig=ab");
  EXPECT_EQ(ParticipantLink("https://x/?a=1", "p1", "ab"), "https://x/?a=1&participant=p1&sig=ab");
}

}  // namespace
}  // namespace facestudy::web
