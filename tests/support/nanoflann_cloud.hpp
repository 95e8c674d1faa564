#pragma once
// nanoflann as the reference for the point-cloud index (oracle tests and benchmarks):
// a KD-tree over the same points, and a result set that keeps the nearest point within
// a maximum distance (the query ramo's CloudIndex answers).
#include <nanoflann.hpp>

#include <vector>

#include "ramo/core/so3.hpp"

namespace ramo::test {

struct NanoflannCloud {
  const std::vector<Vec3>* pts;
  [[nodiscard]] std::size_t kdtree_get_point_count() const { return pts->size(); }
  [[nodiscard]] double kdtree_get_pt(std::size_t i, std::size_t d) const { return (*pts)[i][static_cast<Eigen::Index>(d)]; }
  template <class Box>
  bool kdtree_get_bbox(Box&) const {
    return false;
  }
};

using NanoflannTree =
    nanoflann::KDTreeSingleIndexAdaptor<nanoflann::L2_Simple_Adaptor<double, NanoflannCloud>, NanoflannCloud, 3, std::size_t>;

/// Nearest point strictly within sqrt(worst) (squared distances, as nanoflann's L2 metric).
struct NearestWithin {
  double worst;
  std::size_t index = 0;
  bool found = false;
  explicit NearestWithin(double max_dist) : worst(max_dist * max_dist) {}
  [[nodiscard]] double worstDist() const { return worst; }
  [[nodiscard]] bool full() const { return found; }
  bool addPoint(double dist, std::size_t i) {
    if (dist < worst) {
      worst = dist;
      index = i;
      found = true;
    }
    return true;
  }
};

inline bool nanoflannNearest(const NanoflannTree& tree, const Vec3& c, double max_dist, std::size_t& index, double& d2) {
  NearestWithin r(max_dist);
  const double q[3] = {c.x(), c.y(), c.z()};
  tree.findNeighbors(r, q, nanoflann::SearchParams());
  index = r.index;
  d2 = r.worst;
  return r.found;
}

}  // namespace ramo::test
