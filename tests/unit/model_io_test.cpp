// Model YAML: exact round trip, file:line errors, the shipped models load into the
// compiled deployment and reproduce what ramo learn computes from the shipped demos.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <random>

#include "../support/source_path.hpp"
#include "../support/trajectory_models.hpp"
#include "ramo/config/model_loader.hpp"
#include "ramo/core/dims.hpp"
#include "ramo/core/trajectory/position_profile.hpp"
#include "ramo/learn/ppca.hpp"

namespace ramo::config {
namespace {

namespace fs = std::filesystem;

fs::path tempDir() {
  const fs::path d = fs::temp_directory_path() / ("ramo_model_io_" + std::to_string(::getpid()));
  fs::create_directories(d);
  return d;
}

void expectSame(const traj::LearnedModel& a, const traj::LearnedModel& b) {
  EXPECT_EQ(a.samples, b.samples);
  EXPECT_EQ(a.mean, b.mean);
  EXPECT_EQ(a.basis, b.basis);
  EXPECT_EQ(a.sigma2, b.sigma2);
  EXPECT_EQ(a.eigenvalues, b.eigenvalues);
  EXPECT_EQ(a.explained, b.explained);
  EXPECT_EQ(a.d_aux, b.d_aux);
  EXPECT_EQ(a.param, b.param);
  EXPECT_EQ(a.source_files, b.source_files);
  EXPECT_EQ(a.source_count, b.source_count);
}

TEST(ModelIo, RoundTripsBitExactly) {
  traj::LearnedModel m = test::syntheticModel(37, 3, 5);
  m.d_aux.normalize();
  m.param = traj::Parameterisation::kTime;
  m.source_files = {"a.csv", "dir with space/b.csv", "c: d.csv"};
  const fs::path p = tempDir() / "rt.yaml";
  saveLearnedModel(m, p.string());
  const traj::LearnedModel r = loadLearnedModel(p.string());
  expectSame(m, r);
  EXPECT_EQ(emitLearnedModel(r), emitLearnedModel(m));
  EXPECT_FALSE(fs::exists(p.string() + ".tmp"));
}

TEST(ModelIo, ShippedModelsAreWhatRamoLearnComputes) {
  for (const char* set : {"gripper", "bin"}) {
    const std::string path = test::sourcePath(std::string("config/models/") + set + ".yaml");
    traj::MotionModelFor<SuctionDims> mm;
    loadMotionModel(path, mm);
    EXPECT_TRUE(mm.loaded());
    const traj::LearnedModel shipped = loadLearnedModel(path);
    EXPECT_EQ(shipped.samplesCount(), 100);
    EXPECT_EQ(shipped.latentCount(), 4);
    std::vector<learn::Demonstration> demos;
    for (const auto& f : shipped.source_files) demos.push_back(learn::readDemonstrationCsv(test::sourcePath(f)));
    learn::LearnOptions o;
    o.latent = 4;
    traj::LearnedModel fresh = learn::learnModel(demos, o);
    fresh.source_files = shipped.source_files;
    EXPECT_LT((fresh.mean - shipped.mean).norm(), 1e-12) << set;
    EXPECT_LT((fresh.basis - shipped.basis).norm(), 1e-9) << set;
    EXPECT_LT((fresh.d_aux - shipped.d_aux).norm(), 1e-9) << set;
  }
}

std::string loadError(const std::string& text) {
  const fs::path p = tempDir() / "bad.yaml";
  {
    std::ofstream f(p);
    f << text;
  }
  try {
    loadLearnedModel(p.string());
  } catch (const ConfigError& e) {
    return std::string(e.what()).substr(p.string().size());
  }
  return "no error";
}

std::string validModel() { return emitLearnedModel(test::syntheticModel(3, 1)); }

std::string replaceLine(std::string text, const std::string& key, const std::string& line) {
  const auto b = text.find("\n" + key);
  const auto e = text.find('\n', b + 1);
  return text.replace(b + 1, e - b - 1, line);
}

TEST(ModelIo, BadFilesNameTheLine) {
  const std::string good = validModel();
  EXPECT_EQ(loadError(good), "no error");
  EXPECT_EQ(loadError("samples: [0, 1\nmean: x\n").substr(0, 21), ":2: YAML syntax error");
  EXPECT_EQ(loadError("- 1\n- 2\n"), ":1: a model file is a YAML map (samples, mean, basis, ...)");
  EXPECT_EQ(loadError(replaceLine(good, "sigma2", "sigma2: -1")), ":14: sigma2 must be >= 0");
  EXPECT_EQ(loadError(replaceLine(good, "sigma2", "sigma2: abc")), ":14: sigma2: 'abc' is not a number");
  EXPECT_EQ(loadError(replaceLine(good, "sigma2", "sigma2: .nan")), ":14: sigma2 is not finite (.nan)");
  EXPECT_EQ(loadError(replaceLine(good, "sigma2", "")), ":2: missing key 'sigma2'");
  EXPECT_EQ(loadError(replaceLine(good, "samples", "samples: [0, 0.7, 0.5, 1]")),
            ":4: samples must be strictly increasing (value 2)");
  EXPECT_EQ(loadError(replaceLine(good, "samples", "samples: [0, 1]")), ":6: mean has 3 rows, samples has 2");
  EXPECT_EQ(loadError(replaceLine(good, "samples", "samples: [0, 0.5, 0.9]")), ":4: samples must run from 0 to 1");
  EXPECT_EQ(loadError(replaceLine(good, "eigenvalues", "eigenvalues: [1, 2]")), ":15: eigenvalues has 2 values, basis has M = 1");
  EXPECT_EQ(loadError(replaceLine(good, "d_aux", "d_aux: [0, 0, 0]")), ":17: d_aux must be a non-zero direction");
  EXPECT_EQ(loadError(replaceLine(good, "d_aux", "d_aux: [0, 1]")), ":17: d_aux: expected [x, y, z]");
  EXPECT_EQ(loadError(replaceLine(good, "param", "param: space")), ":3: param must be 'arclength' or 'time'");
  try {
    loadLearnedModel("/nonexistent/model.yaml");
    FAIL();
  } catch (const ConfigError& e) {
    EXPECT_EQ(std::string(e.what()), "/nonexistent/model.yaml: cannot open model file");
  }
}

TEST(ModelIo, ShippedModelDerivativesMatchFiniteDifferences) {
  for (const char* set : {"gripper", "bin"}) {
    traj::MotionModel<100, 4> mm;
    loadMotionModel(test::sourcePath(std::string("config/models/") + set + ".yaml"), mm);
    const auto def = traj::LocalDeformation<5>::evenlySpaced();
    std::mt19937_64 rng(5);
    std::uniform_real_distribution<double> us(0.001, 0.999), uc(-1.0, 1.0);
    for (int i = 0; i < 100; ++i) {
      Eigen::Matrix<double, 14, 1> chi;
      for (int j = 0; j < 14; ++j) chi(j) = j < 4 ? uc(rng) : 0.03 * uc(rng);
      const double s = us(rng), h = 1e-6;
      traj::PositionPoint<4, 5> p, a, b;
      traj::evaluatePosition(mm, def, s, chi, p);
      ASSERT_TRUE(p.p.allFinite());
      traj::evaluatePosition(mm, def, s + h, chi, a);
      traj::evaluatePosition(mm, def, s - h, chi, b);
      EXPECT_LT(((a.p - b.p) / (2 * h) - p.dp_ds).norm(), 1e-5 * (1.0 + p.dp_ds.norm())) << set << " s=" << s;
      for (int j = 0; j < 14; ++j) {
        auto c1 = chi, c2 = chi;
        c1(j) += h;
        c2(j) -= h;
        traj::evaluatePosition(mm, def, s, c1, a);
        traj::evaluatePosition(mm, def, s, c2, b);
        EXPECT_LT(((a.p - b.p) / (2 * h) - p.dp_dchi.col(j)).norm(), 1e-6 * (1.0 + p.dp_dchi.col(j).norm())) << set;
      }
    }
  }
}

TEST(ModelIo, WrongDeploymentSizeSaysWhichCount) {
  const std::string path = test::sourcePath("config/models/bin.yaml");
  traj::MotionModel<100, 3> mm;
  try {
    loadMotionModel(path, mm);
    FAIL();
  } catch (const ConfigError& e) {
    EXPECT_NE(std::string(e.what()).find("M = 4 latent variables, the compiled deployment expects K = 100, M = 3"),
              std::string::npos)
        << e.what();
  }
}

}  // namespace
}  // namespace ramo::config
