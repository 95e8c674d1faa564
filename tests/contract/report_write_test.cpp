// writeReport()/renderReport(): the data is embedded verbatim (up to the two documented
// escapes), parses back to the same JSON, cannot close its <script> element, and I/O
// failures throw.
#include <gtest/gtest.h>

#include <cctype>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <random>
#include <sstream>
#include <stdexcept>
#include <string>
#include <unistd.h>

#include "ramo/sim/report.hpp"

namespace {

constexpr std::string_view kOpen = R"(<script id="ramo-report-data" type="application/json">)";

/// The text of the data <script> element, as a browser's HTML parser delimits it (the first
/// "</script" after the opening tag ends it).
std::string embeddedData(const std::string& html) {
  const std::size_t open = html.find(kOpen);
  EXPECT_NE(open, std::string::npos);
  if (open == std::string::npos) return {};
  const std::size_t begin = open + kOpen.size();
  std::string lower = html;
  for (char& c : lower) c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
  const std::size_t end = lower.find("</script", begin);  // end tags are case-insensitive
  EXPECT_NE(end, std::string::npos);
  return html.substr(begin, end - begin);
}

std::string unescape(std::string s) {
  for (const auto& [from, to] : {std::pair<std::string, std::string>{"<\\/", "</"}, {"\\u003c!--", "<!--"}}) {
    for (std::size_t p = s.find(from); p != std::string::npos; p = s.find(from, p + to.size())) {
      s.replace(p, from.size(), to);
    }
  }
  return s;
}

std::string readFile(const std::filesystem::path& p) {
  std::ifstream in(p, std::ios::binary);
  std::ostringstream s;
  s << in.rdbuf();
  return s.str();
}

std::filesystem::path tempDir() {
  const auto* info = ::testing::UnitTest::GetInstance()->current_test_info();
  auto dir = std::filesystem::temp_directory_path() / (std::string("ramo_report_test_") + info->name() + "_" + std::to_string(::getpid()));
  std::filesystem::remove_all(dir);
  std::filesystem::create_directories(dir);
  return dir;
}

TEST(Report, TemplateKindMatchesTheBuild) {
  EXPECT_EQ(ramo::sim::reportTemplateAvailable(), RAMO_EXPECT_REPORT_TEMPLATE != 0);
  const std::string html = ramo::sim::renderReport("{}");
  if (ramo::sim::reportTemplateAvailable()) {
    EXPECT_NE(html.find("uplot"), std::string::npos);    // uPlot's CSS is inlined
    EXPECT_NE(html.find("viewer"), std::string::npos);   // the 3D replay container
    EXPECT_GT(html.size(), 200000U);                     // three.js is in it
  } else {
    EXPECT_NE(html.find("report template was not built"), std::string::npos);
    EXPECT_NE(html.find("report_data.json"), std::string::npos);
  }
  EXPECT_EQ(html.find("@@RAMO_REPORT_DATA@@"), std::string::npos);
}

TEST(Report, PlainDataIsEmbeddedByteForByte) {
  const std::string data = R"({"version":1,"scenario":"A","plots":{"t":[0,0.5e-3,1],"clearance":[null,0.1,-2.5]},"s":"a\\b \"q\" $& $1 é"})";
  EXPECT_EQ(embeddedData(ramo::sim::renderReport(data)), data);
}

TEST(Report, ScriptEndTagsAndCommentsInStringsAreEscaped) {
  const nlohmann::json doc = {
      {"scenario", "</script><script>window.pwned = 1</script>"},
      {"description", "<!-- <script> </SCRIPT > </style> a\\</script"},
      {"nested", {{"k</script>", {"</", "<", "/", "<\\/"}}}},
  };
  const std::string data = doc.dump();
  const std::string html = ramo::sim::renderReport(data);
  const std::string embedded = embeddedData(html);

  EXPECT_EQ(embedded.find("</"), std::string::npos);
  EXPECT_EQ(embedded.find("<!--"), std::string::npos);
  EXPECT_EQ(unescape(embedded), data);                 // verbatim up to the escapes
  EXPECT_EQ(nlohmann::json::parse(embedded), doc);     // and it parses back to the same data
  // the page's own script still follows the data element
  const std::size_t after = html.find(kOpen) + kOpen.size() + embedded.size();
  EXPECT_EQ(html.compare(after, 9, "</script>"), 0);
}

TEST(Report, RandomStringsRoundTrip) {
  std::mt19937_64 rng(20261213);
  const std::string alphabet = "<>/!-\\\"'sScript ";
  std::uniform_int_distribution<std::size_t> pick(0, alphabet.size() - 1);
  std::uniform_int_distribution<int> len(0, 40);
  for (int k = 0; k < 300; ++k) {
    std::string s;
    for (int n = len(rng); n > 0; --n) s += alphabet[pick(rng)];
    const nlohmann::json doc = {{"description", s}, {"v", k}};
    const std::string embedded = embeddedData(ramo::sim::renderReport(doc.dump()));
    ASSERT_EQ(nlohmann::json::parse(embedded), doc) << s;
    ASSERT_EQ(unescape(embedded), doc.dump()) << s;
  }
}

TEST(Report, WriteReportWritesTheRenderedPage) {
  const auto dir = tempDir();
  const std::string data = R"({"scenario":"B_suction_bin","frames":{"t":[0,1]},"x":"</script>"})";
  ramo::sim::writeReport((dir / "report.html").string(), data);
  EXPECT_EQ(readFile(dir / "report.html"), ramo::sim::renderReport(data));
  // overwrites an existing file
  ramo::sim::writeReport((dir / "report.html").string(), "{}");
  EXPECT_EQ(readFile(dir / "report.html"), ramo::sim::renderReport("{}"));
  std::filesystem::remove_all(dir);
}

TEST(Report, IoErrorsThrow) {
  const auto dir = tempDir();
  EXPECT_THROW(ramo::sim::writeReport((dir / "missing" / "report.html").string(), "{}"), std::runtime_error);
  EXPECT_THROW(ramo::sim::writeReport(dir.string(), "{}"), std::runtime_error);  // a directory
  try {
    ramo::sim::writeReport((dir / "missing" / "report.html").string(), "{}");
  } catch (const std::runtime_error& e) {
    EXPECT_NE(std::string(e.what()).find("missing/report.html"), std::string::npos) << e.what();
  }
  std::filesystem::remove_all(dir);
}

}  // namespace
