#include "ramo/config/model_loader.hpp"

#include <yaml-cpp/yaml.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <sstream>

#include "ramo/config/file_check.hpp"
#include "ramo/config/yaml_reader.hpp"

namespace ramo::config {
namespace {


class Reader {
 public:
  explicit Reader(std::string path) : path_(std::move(path)) {}

  [[noreturn]] void fail(const YAML::Node& n, const std::string& what) const { throw ConfigError(path_, lineOf(n), what); }

  YAML::Node require(const YAML::Node& map, const char* key) const {
    const YAML::Node n = map[key];
    if (!n) throw ConfigError(path_, lineOf(map), std::string("missing key '") + key + "'");
    return n;
  }

  double number(const YAML::Node& n, const std::string& what) const {
    if (!n.IsScalar()) fail(n, what + ": expected a number");
    double v = 0.0;
    try {
      v = n.as<double>();
    } catch (const YAML::Exception&) {
      fail(n, what + ": '" + n.Scalar() + "' is not a number");
    }
    if (!std::isfinite(v)) fail(n, what + " is not finite (" + n.Scalar() + ")");
    return v;
  }

  Eigen::VectorXd vector(const YAML::Node& n, const std::string& what) const {
    if (!n.IsSequence()) fail(n, what + ": expected a list of numbers");
    Eigen::VectorXd v(static_cast<Eigen::Index>(n.size()));
    for (std::size_t i = 0; i < n.size(); ++i) v(static_cast<Eigen::Index>(i)) = number(n[i], what + "[" + std::to_string(i) + "]");
    return v;
  }

  Vec3 vec3(const YAML::Node& n, const std::string& what) const {
    if (!n.IsSequence() || n.size() != 3) fail(n, what + ": expected [x, y, z]");
    const Vec3 v(number(n[0], what + ".x"), number(n[1], what + ".y"), number(n[2], what + ".z"));
    if (!(v.cwiseAbs().maxCoeff() <= kMaxCoordinate)) {
      fail(n, outOfRange(what + " coordinate (m)", v.cwiseAbs().maxCoeff(), -kMaxCoordinate, kMaxCoordinate, kWhyCoordinate));
    }
    return v;
  }

  // Paths, basis vectors and their variances live in a robot cell (docs/learning.md).
  static constexpr double kMaxCoordinate = 10.0;  // m
  static constexpr const char* kWhyCoordinate = "a demonstrated path lies in the robot's cell, within 10 m of its origin";

  /// A list of K [x, y, z] rows.
  Eigen::MatrixXd rows3(const YAML::Node& n, Eigen::Index K, const std::string& what) const {
    if (!n.IsSequence()) fail(n, what + ": expected a list of [x, y, z]");
    if (static_cast<Eigen::Index>(n.size()) != K) {
      fail(n, what + " has " + std::to_string(n.size()) + " rows, samples has " + std::to_string(K));
    }
    Eigen::MatrixXd m(K, 3);
    for (Eigen::Index k = 0; k < K; ++k) {
      m.row(k) = vec3(n[static_cast<std::size_t>(k)], what + "[" + std::to_string(k) + "]").transpose();
    }
    return m;
  }

  const std::string& path() const { return path_; }

 private:
  std::string path_;
};

}  // namespace

traj::LearnedModel loadLearnedModel(const std::string& path) {
  YAML::Node root;
  const std::string text = readInputFile(path, "model file");
  try {
    root = YAML::Load(text);
  } catch (const YAML::ParserException& e) {
    throw ConfigError(path, e.mark.line + 1, "YAML syntax error: " + e.msg);
  }
  const Reader r(path);
  if (!root.IsMap()) throw ConfigError(path, lineOf(root), "a model file is a YAML map (samples, mean, basis, ...)");
  YamlReader(path).allowKeys(root, {"format", "param", "samples", "mean", "basis", "sigma2", "eigenvalues", "explained",
                                    "d_aux", "source"}, "the model file");
  traj::LearnedModel m;

  if (const YAML::Node f = root["format"]) {
    if (!f.IsScalar() || f.Scalar() != "ramo-motion-model/1") r.fail(f, "unknown format '" + f.Scalar() + "', expected ramo-motion-model/1");
  }
  if (const YAML::Node p = root["param"]) {
    if (p.IsScalar() && p.Scalar() == "arclength") {
      m.param = traj::Parameterisation::kArcLength;
    } else if (p.IsScalar() && p.Scalar() == "time") {
      m.param = traj::Parameterisation::kTime;
    } else {
      r.fail(p, "param must be 'arclength' or 'time'");
    }
  }

  const YAML::Node samples = r.require(root, "samples");
  m.samples = r.vector(samples, "samples");
  const Eigen::Index K = m.samples.size();
  if (K < 2) r.fail(samples, "samples needs at least 2 values, has " + std::to_string(K));
  if (std::abs(m.samples(0)) > 1e-9 || std::abs(m.samples(K - 1) - 1.0) > 1e-9) {
    r.fail(samples, "samples must run from 0 to 1");
  }
  for (Eigen::Index k = 1; k < K; ++k) {
    if (!(m.samples(k) > m.samples(k - 1))) {
      r.fail(samples[static_cast<std::size_t>(k)], "samples must be strictly increasing (value " + std::to_string(k) + ")");
    }
  }

  m.mean = r.rows3(r.require(root, "mean"), K, "mean");

  const YAML::Node basis = r.require(root, "basis");
  if (!basis.IsSequence() || basis.size() == 0) r.fail(basis, "basis: expected a list of M >= 1 lists of [x, y, z]");
  const auto M = static_cast<Eigen::Index>(basis.size());
  m.basis.resize(3 * K, M);
  for (Eigen::Index j = 0; j < M; ++j) {
    const Eigen::MatrixXd col = r.rows3(basis[static_cast<std::size_t>(j)], K, "basis[" + std::to_string(j) + "]");
    for (Eigen::Index k = 0; k < K; ++k) m.basis.block<3, 1>(3 * k, j) = col.row(k).transpose();
  }

  const YAML::Node s2 = r.require(root, "sigma2");
  m.sigma2 = r.number(s2, "sigma2");
  if (m.sigma2 < 0.0) r.fail(s2, "sigma2 must be >= 0");
  if (m.sigma2 > 1.0) r.fail(s2, outOfRange("sigma2 (m^2)", m.sigma2, 0.0, 1.0, "a residual variance of more than 1 m^2 is no learned path"));

  const YAML::Node ev = r.require(root, "eigenvalues");
  m.eigenvalues = r.vector(ev, "eigenvalues");
  for (Eigen::Index j = 0; j < m.eigenvalues.size(); ++j) {
    if (!(m.eigenvalues(j) >= 0.0 && m.eigenvalues(j) <= 100.0)) {
      r.fail(ev, outOfRange("eigenvalues[" + std::to_string(j) + "] (m^2)", m.eigenvalues(j), 0.0, 100.0,
                            "variances of paths inside a 10 m cell"));
    }
  }
  if (m.eigenvalues.size() != M) {
    r.fail(ev, "eigenvalues has " + std::to_string(m.eigenvalues.size()) + " values, basis has M = " + std::to_string(M));
  }
  const YAML::Node ex = r.require(root, "explained");
  m.explained = r.vector(ex, "explained");
  if (m.explained.size() != M) {
    r.fail(ex, "explained has " + std::to_string(m.explained.size()) + " values, basis has M = " + std::to_string(M));
  }
  for (Eigen::Index j = 0; j < M; ++j) {
    if (m.explained(j) < 0.0 || m.explained(j) > 1.0 + 1e-12 || (j > 0 && m.explained(j) < m.explained(j - 1))) {
      r.fail(ex[static_cast<std::size_t>(j)], "explained must be cumulative fractions in [0, 1]");
    }
  }

  const YAML::Node da = r.require(root, "d_aux");
  const Vec3 d = r.vec3(da, "d_aux");
  if (d.norm() < 1e-9) r.fail(da, "d_aux must be a non-zero direction");
  m.d_aux = d.normalized();

  const YAML::Node src = r.require(root, "source");
  if (!src.IsMap()) r.fail(src, "source: expected {files: [...], N: n}");
  const YAML::Node files = r.require(src, "files");
  if (!files.IsSequence()) r.fail(files, "source.files: expected a list of file names");
  for (const auto& f : files) {
    if (!f.IsScalar()) r.fail(f, "source.files: expected file names");
    m.source_files.push_back(f.Scalar());
  }
  const YAML::Node n = r.require(src, "N");
  const double nd = r.number(n, "source.N");
  if (nd < 1.0 || nd != std::floor(nd)) r.fail(n, "source.N must be a positive integer");
  m.source_count = static_cast<int>(nd);
  return m;
}

std::string emitLearnedModel(const traj::LearnedModel& m) {
  YAML::Emitter out;
  out.SetDoublePrecision(17);
  const Eigen::Index K = m.samples.size();
  const Eigen::Index M = m.basis.cols();
  auto row = [&out](double x, double y, double z) { out << YAML::Flow << YAML::BeginSeq << x << y << z << YAML::EndSeq; };
  out << YAML::Comment("ramo motion model (PPCA, paper eq. 1), written by ramo learn; format: docs/learning.md");
  out << YAML::BeginMap;
  out << YAML::Key << "format" << YAML::Value << "ramo-motion-model/1";
  out << YAML::Key << "param" << YAML::Value << traj::toString(m.param);
  out << YAML::Key << "samples" << YAML::Value << YAML::Flow << YAML::BeginSeq;
  for (Eigen::Index k = 0; k < K; ++k) out << m.samples(k);
  out << YAML::EndSeq;
  out << YAML::Key << "mean" << YAML::Comment("K x [x, y, z], m") << YAML::Value << YAML::BeginSeq;
  for (Eigen::Index k = 0; k < K; ++k) row(m.mean(k, 0), m.mean(k, 1), m.mean(k, 2));
  out << YAML::EndSeq;
  out << YAML::Key << "basis" << YAML::Comment("M lists of K x [x, y, z]: columns of W, m") << YAML::Value << YAML::BeginSeq;
  for (Eigen::Index j = 0; j < M; ++j) {
    out << YAML::BeginSeq;
    for (Eigen::Index k = 0; k < K; ++k) row(m.basis(3 * k, j), m.basis(3 * k + 1, j), m.basis(3 * k + 2, j));
    out << YAML::EndSeq;
  }
  out << YAML::EndSeq;
  out << YAML::Key << "sigma2" << YAML::Value << m.sigma2 << YAML::Comment("m^2");
  out << YAML::Key << "eigenvalues" << YAML::Value << YAML::Flow << YAML::BeginSeq;
  for (Eigen::Index j = 0; j < m.eigenvalues.size(); ++j) out << m.eigenvalues(j);
  out << YAML::EndSeq;
  out << YAML::Key << "explained" << YAML::Value << YAML::Flow << YAML::BeginSeq;
  for (Eigen::Index j = 0; j < m.explained.size(); ++j) out << m.explained(j);
  out << YAML::EndSeq;
  out << YAML::Key << "d_aux" << YAML::Value;
  row(m.d_aux.x(), m.d_aux.y(), m.d_aux.z());
  out << YAML::Key << "source" << YAML::Value << YAML::BeginMap;
  out << YAML::Key << "files" << YAML::Value << YAML::BeginSeq;
  for (const auto& f : m.source_files) out << f;
  out << YAML::EndSeq;
  out << YAML::Key << "N" << YAML::Value << m.source_count;
  out << YAML::EndMap;
  out << YAML::EndMap;
  return std::string(out.c_str()) + "\n";
}

void saveLearnedModel(const traj::LearnedModel& m, const std::string& path) {
  requireOutputFile(path, "model file");  // never rename over a device, a directory or a FIFO
  const std::string text = emitLearnedModel(m);
  const std::string tmp = path + ".tmp";
  {
    std::ofstream f(tmp, std::ios::binary | std::ios::trunc);
    if (!f) throw ConfigError(path, 0, "cannot write model file");
    f << text;
    f.close();
    if (!f) {
      std::error_code ec;
      std::filesystem::remove(tmp, ec);
      throw ConfigError(path, 0, "cannot write model file");
    }
  }
  std::error_code ec;
  std::filesystem::rename(tmp, path, ec);
  if (ec) {
    std::filesystem::remove(tmp, ec);
    throw ConfigError(path, 0, "cannot write model file: " + ec.message());
  }
}

}  // namespace ramo::config
