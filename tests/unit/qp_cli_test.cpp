// ramo qp solve FILE.json: the documented output and exit codes.
#include <gtest/gtest.h>
#include <sys/wait.h>

#include <cstdio>
#include <fstream>
#include <nlohmann/json.hpp>
#include <string>

namespace {

struct CliRun {
  int code = -1;
  std::string out;
};

CliRun solve(const std::string& name, const std::string& content) {
  const std::string path = testing::TempDir() + "qp_cli_" + name + ".json";
  std::ofstream(path) << content;
  const std::string cmd = std::string(RAMO_CLI) + " qp solve " + path + " 2>/dev/null";
  CliRun r;
  FILE* f = popen(cmd.c_str(), "r");
  if (f == nullptr) return r;
  char buf[4096];
  std::size_t k = 0;
  while ((k = fread(buf, 1, sizeof buf, f)) > 0) r.out.append(buf, k);
  const int st = pclose(f);
  r.code = WIFEXITED(st) ? WEXITSTATUS(st) : -1;
  return r;
}

TEST(CliQp, SolvesAndPrintsTheDocumentedJson) {
  // HS21 without its constant: x* = (2, 0), objective 0.04.
  const CliRun r = solve("hs21", R"({"H":[[0.02,0],[0,2]],"A":[[10,-1]],"lbA":[10],"ubA":[null],
                                   "lb":[2,-50],"ub":[50,50]})");
  ASSERT_EQ(r.code, 0) << r.out;
  const auto j = nlohmann::json::parse(r.out);
  EXPECT_EQ(j.at("status"), "optimal");
  EXPECT_NEAR(j.at("x")[0].get<double>(), 2.0, 1e-12);
  EXPECT_NEAR(j.at("x")[1].get<double>(), 0.0, 1e-12);
  EXPECT_NEAR(j.at("objective").get<double>(), 0.04, 1e-12);
  EXPECT_GE(j.at("iterations").get<int>(), 1);
  EXPECT_EQ(r.out.rfind("{\"status\":", 0), 0u);  // status first, as documented
}

TEST(CliQp, StatusesOtherThanOptimalExitOne) {
  const CliRun inf = solve("infeasible", R"({"H":[[1,0],[0,1]],"A":[[1,1],[1,1]],"lbA":[2,null],"ubA":[null,1]})");
  EXPECT_EQ(inf.code, 1);
  EXPECT_EQ(nlohmann::json::parse(inf.out).at("status"), "infeasible");
  const CliRun nc = solve("notconvex", R"({"H":[[1,0],[0,-1]]})");
  EXPECT_EQ(nc.code, 1);
  EXPECT_EQ(nlohmann::json::parse(nc.out).at("status"), "not_convex");
}

TEST(CliQp, BadInputExitsTwo) {
  EXPECT_EQ(solve("syntax", R"({"H":[[1]])").code, 2);
  EXPECT_EQ(solve("noH", R"({"g":[1]})").code, 2);
  EXPECT_EQ(solve("gsize", R"({"H":[[1,0],[0,1]],"g":[1]})").code, 2);
  EXPECT_EQ(solve("square", R"({"H":[[1,0],[0]]})").code, 2);
  EXPECT_EQ(solve("asym", R"({"H":[[1,0.5],[0,1]]})").code, 2);
  EXPECT_EQ(solve("arow", R"({"H":[[1]],"A":[[1,2]],"lbA":[0]})").code, 2);
  EXPECT_EQ(solve("lbasize", R"({"H":[[1]],"A":[[1]],"lbA":[0,1]})").code, 2);
  EXPECT_EQ(solve("overflow", R"({"H":[[1e999]]})").code, 2);
  EXPECT_EQ(solve("string", R"({"H":[["1"]]})").code, 2);
  EXPECT_EQ(solve("nullH", R"({"H":[[null]]})").code, 2);
  EXPECT_EQ(solve("key", R"({"H":[[1]],"c":[1]})").code, 2);
  std::string big = "{\"H\":[";
  for (int i = 0; i < 65; ++i) {
    big += i ? ",[" : "[";
    for (int j = 0; j < 65; ++j) big += std::string(j ? "," : "") + (i == j ? "1" : "0");
    big += "]";
  }
  big += "]}";
  EXPECT_EQ(solve("capacity", big).code, 2);
  EXPECT_EQ(solve("capacity_ok", big.substr(0, 0) + R"({"H":[[1]]})").code, 0);
}

}  // namespace
