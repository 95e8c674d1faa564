// `ramo learn`: the summary on success; on every bad input exit code 2, a file:line
// message on stderr and no model written (an existing model is left untouched).
#include <gtest/gtest.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>

#include "../support/source_path.hpp"
#include "ramo/config/model_loader.hpp"

namespace {

namespace fs = std::filesystem;

struct CliRun {
  int code = -1;
  std::string out, err;
};

fs::path dir() {
  static const fs::path d = [] {
    fs::path p = fs::temp_directory_path() / ("ramo_cli_learn_" + std::to_string(::getpid()));
    fs::create_directories(p);
    return p;
  }();
  return d;
}

std::string slurp(const fs::path& p) {
  std::ifstream f(p);
  std::stringstream ss;
  ss << f.rdbuf();
  return ss.str();
}

CliRun ramo(const std::string& args) {
  const std::string cmd = std::string(RAMO_CLI) + " " + args + " >" + (dir() / "out.txt").string() + " 2>" +
                          (dir() / "err.txt").string();
  const int st = std::system(cmd.c_str());
  CliRun r;
  r.code = WIFEXITED(st) ? WEXITSTATUS(st) : -1;
  r.out = slurp(dir() / "out.txt");
  r.err = slurp(dir() / "err.txt");
  return r;
}

std::string write(const std::string& name, const std::string& text) {
  const fs::path p = dir() / name;
  std::ofstream(p) << text;
  return p.string();
}

std::string demos(const std::string& set) {
  std::string s;
  for (int n = 1; n <= 5; ++n) s += " " + ramo::test::sourcePath("config/demos/" + set + "/demo_" + std::to_string(n) + ".csv");
  return s;
}

TEST(CliLearn, WritesTheModelAndPrintsTheSummary) {
  const std::string out = (dir() / "model.yaml").string();
  const CliRun r = ramo("learn" + demos("bin") + " -o " + out + " --samples 60 --latent 3");
  ASSERT_EQ(r.code, 0) << r.err;
  EXPECT_NE(r.out.find("N = 5 demonstrations"), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("K = 60 samples (arclength), M = 3 latent"), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("explained variance:"), std::string::npos);
  EXPECT_NE(r.out.find("sigma2 = "), std::string::npos);
  const ramo::traj::LearnedModel m = ramo::config::loadLearnedModel(out);
  EXPECT_EQ(m.samplesCount(), 60);
  EXPECT_EQ(m.latentCount(), 3);
  EXPECT_GT(m.sigma2, 0.0);
  const CliRun t = ramo("learn" + demos("gripper") + " -o " + out + " --param time --explained 0.9");
  ASSERT_EQ(t.code, 0) << t.err;
  EXPECT_EQ(ramo::config::loadLearnedModel(out).param, ramo::traj::Parameterisation::kTime);
  EXPECT_GE(ramo::config::loadLearnedModel(out).explained.tail(1)(0), 0.9);
}

TEST(CliLearn, BadInputExitsTwoAndWritesNothing) {
  const std::string good = write("good.csv", "t,x,y,z\n0,0,0,0\n0.1,0.1,0,0\n0.2,0.2,0.01,0\n");
  const std::string good2 = write("good2.csv", "t,x,y,z\n0,0,0,0\n0.1,0.1,0.01,0\n0.2,0.2,0.03,0\n");
  struct Case {
    std::string args, message;
  };
  const std::vector<Case> cases = {
      {write("nocol.csv", "t,x,z\n0,0,0\n"), "nocol.csv:1: header 't,x,z' lacks column(s) y"},
      {write("text.csv", "t,x,y,z\n0,0,0,0\n0.1,0,zero,0\n"), "text.csv:3: column 'y': 'zero' is not a number"},
      {write("nan.csv", "t,x,y,z\n0,0,0,0\n0.1,NaN,0,0\n"), "nan.csv:3: column 'x' is NaN"},
      {write("inf.csv", "t,x,y,z\n0,0,0,0\n0.1,0,0,inf\n"), "inf.csv:3: column 'z' is inf"},
      {write("one.csv", "t,x,y,z\n# a comment\n0,0,0,0\n"), "one.csv:3: only 1 sample(s)"},
      {write("time.csv", "t,x,y,z\n0,0,0,0\n0.2,1,0,0\n0.1,2,0,0\n"), "time.csv:4: time not increasing"},
      {write("still.csv", "t,x,y,z\n0,1,1,1\n0.1,1,1,1\n"), "still.csv:2: zero-length path"},
      {"/nonexistent.csv", "/nonexistent.csv: cannot open demonstration file"},
      {"", "no demonstration files given"},
      {good2 + " --latent 2", "--latent 2 needs more than 2 demonstrations (M < N), got N = 2"},
  };
  const fs::path out = dir() / "never.yaml";
  for (const Case& c : cases) {
    const CliRun r = ramo("learn " + (c.args.empty() ? "" : good + " " + c.args) + " -o " + out.string());
    EXPECT_EQ(r.code, 2) << c.args << "\n" << r.err;
    EXPECT_NE(r.err.find(c.message), std::string::npos) << "expected '" << c.message << "' in: " << r.err;
    EXPECT_FALSE(fs::exists(out)) << c.args;
    EXPECT_FALSE(fs::exists(out.string() + ".tmp"));
  }
  // An existing model survives a failed run unchanged.
  const std::string keep = write("keep.yaml", "unchanged\n");
  const CliRun r = ramo("learn " + good + " " + dir().string() + "/nan.csv -o " + keep);
  EXPECT_EQ(r.code, 2);
  EXPECT_EQ(slurp(keep), "unchanged\n");
  // Usage errors.
  EXPECT_EQ(ramo("learn " + good + " " + good2 + " -o " + out.string() + " --latent 1 --explained 0.9").code, 2);
  EXPECT_EQ(ramo("learn " + good + " " + good2 + " -o " + out.string() + " --param speed").code, 2);
  EXPECT_EQ(ramo("learn " + good + " " + good2 + " -o " + out.string() + " --samples 1").code, 2);
  EXPECT_EQ(ramo("learn " + good + " " + good2).code, 2);  // no -o
  EXPECT_FALSE(fs::exists(out));
}

}  // namespace
