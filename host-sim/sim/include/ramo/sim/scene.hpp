#pragma once
/// Scene geometry of host-sim: where the scripted solids are at a time, signed distances
/// (ground-truth clearance), the skin cells' distance model and the depth camera's
/// surface sampling. Host-side code (allocates freely; not in the firmware cycle).

#include <cstdint>
#include <vector>

#include "ramo/sim/scenario.hpp"

namespace ramo::sim {

/// Small, fast deterministic generator for the sensors (xoshiro256**, seeded through
/// splitmix64). gauss() is the Irwin-Hall sum of four uniforms scaled to unit variance:
/// a near-Gaussian with tails cut at +-3.46 sigma (plenty for sensor noise, ~10x cheaper
/// than std::normal_distribution).
class SensorRng {
 public:
  explicit SensorRng(std::uint64_t seed) {
    for (std::uint64_t& w : s_) {
      seed += 0x9E3779B97F4A7C15ull;
      std::uint64_t z = seed;
      z = (z ^ (z >> 30)) * 0xBF58476D1CE4E5B9ull;
      z = (z ^ (z >> 27)) * 0x94D049BB133111EBull;
      w = z ^ (z >> 31);
    }
  }
  std::uint64_t next() {
    const std::uint64_t r = rotl(s_[1] * 5, 7) * 9;
    const std::uint64_t t = s_[1] << 17;
    s_[2] ^= s_[0];
    s_[3] ^= s_[1];
    s_[1] ^= s_[2];
    s_[0] ^= s_[3];
    s_[2] ^= t;
    s_[3] = rotl(s_[3], 45);
    return r;
  }
  /// Uniform in [0, 1).
  double uniform() { return static_cast<double>(next() >> 11) * 0x1.0p-53; }
  /// Uniform in [-1, 1).
  double symmetric() { return 2.0 * uniform() - 1.0; }
  /// Near-Gaussian, zero mean, unit variance.
  double gauss() { return (uniform() + uniform() + uniform() + uniform() - 2.0) * 1.7320508075688772; }

 private:
  static std::uint64_t rotl(std::uint64_t x, int k) { return (x << k) | (x >> (64 - k)); }
  std::uint64_t s_[4]{};
};

/// A solid placed in the world at one instant.
struct PlacedSolid {
  Shape shape;
  Pose pose;
  bool in_cloud = true;
  bool on_skin = true;
};

/// Position of a waypoint path at `t` (linear interpolation, ends held).
[[nodiscard]] Vec3 pathPosition(const std::vector<Waypoint>& path, double t);
/// Whether a moving solid exists at `t`.
[[nodiscard]] bool visibleAt(const MovingSolid& m, double t);
/// The object's true pose at `t` given its start pose and scripted moves.
[[nodiscard]] Pose objectPoseAt(const Pose& start, const std::vector<ObjectMove>& moves, double t);

/// Distance from a point to the segment a-b (a capsule's axis: subtract its radius).
[[nodiscard]] double segmentDistance(const Vec3& p, const Vec3& a, const Vec3& b);
/// Signed distance from a point to a solid's surface (m, < 0 inside).
[[nodiscard]] double signedDistance(const PlacedSolid& s, const Vec3& p);
/// The closest point of a solid's surface to `p` (for an outside `p`; inside: `p` itself).
[[nodiscard]] Vec3 closestPoint(const PlacedSolid& s, const Vec3& p);
/// Distance a proximity cell at `origin` looking along unit `n` measures to `s`: the ray
/// distance when the ray hits, else the distance to the closest point when that lies within
/// the half-angle `fov` of the cone; < 0 when the cell does not see the solid.
[[nodiscard]] double cellDistance(const PlacedSolid& s, const Vec3& origin, const Vec3& n, double fov);

/// Appends points on the camera-visible surface of `s` (every face except those facing
/// down) at `density` points per m², each with isotropic Gaussian noise `sigma`.
/// A point whose noise-free position lies inside (or on) one of `hidden_by` is not seen: the
/// stand's top under the object, the bin's floor under a box (occlusion by contact; the
/// camera's line of sight is not traced otherwise).
void sampleSurface(const PlacedSolid& s, double density, double sigma, SensorRng& rng, std::vector<Vec3>& out,
                   const std::vector<const PlacedSolid*>& hidden_by = {});
/// Appends points on a capsule (segment a-b, radius r; world) as sampleSurface() does:
/// side and end caps, faces looking down left out. The robot's links in the camera's frame.
void sampleCapsule(const Vec3& a, const Vec3& b, double r, double density, double sigma, SensorRng& rng,
                   std::vector<Vec3>& out);
/// Surface area sampleCapsule() covers before the downward faces go (m²).
[[nodiscard]] double capsuleArea(double length, double r);
/// Surface area sampleSurface() covers (m²).
[[nodiscard]] double sampledArea(const Shape& s);

}  // namespace ramo::sim
