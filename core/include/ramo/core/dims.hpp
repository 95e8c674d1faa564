#pragma once
/// Compile-time sizes of one deployment (DESIGN.md, "Compile-time sizes").
/// Every core type that needs a count is a template on one of these structs.

namespace ramo {

/// Counts shared by the paper's deployments; a deployment derives and overrides.
template <int Joints, int Latent, int Bumps, int ToolDofs>
struct DimsBase {
  static constexpr int kJoints = Joints;      ///< arm joints
  static constexpr int kLatent = Latent;      ///< M, PPCA basis functions (eq. 1)
  static constexpr int kBumps = Bumps;        ///< H, local deformation basis functions (eq. 2)
  static constexpr int kToolDofs = ToolDofs;  ///< |chi_tool| (fig. 5)
  static constexpr int kSurfaceDofs = 2;      ///< u, v
  /// |chi| = 1 + M + 2H + 2 + |chi_tool| (sec. V).
  static constexpr int kFeatures = 1 + kLatent + 2 * kBumps + kSurfaceDofs + kToolDofs;
  static constexpr int kSamples = 100;        ///< K, samples of the learned model
  static constexpr int kToolHullSpheres = 4;  ///< spheres on the tool frame
  static constexpr int kTrajHullSpheres = 3;  ///< spheres per trajectory instance (H instances)
  static constexpr int kLinkHullSpheres = 40; ///< spheres on the arm's links, maximum (issue 18)
  static constexpr int kSelfPairs = 320;      ///< self-collision sphere pairs, maximum
  static constexpr int kSkinCells = 16;       ///< proximity cells, maximum
  static constexpr int kConvexObstacles = 8;  ///< libccd obstacles, maximum
  static constexpr int kCloudCapacity = 131072;  ///< points in the point-cloud index
  static constexpr int kQpIterationCap = 200;    ///< hard active-set iteration cap per cycle
  static constexpr int kMaxDistanceRows = 32;    ///< constraint-7 rows per cycle (the nearest are kept)
  static_assert(Joints >= 1 && Latent >= 1 && Bumps >= 1 && ToolDofs >= 0);
};

/// Use case A (sec. VI-A): 6 joints, M = 4, H = 5, gripper phi_x phi_z theta_x -> 20 features.
struct GripperDims : DimsBase<6, 4, 5, 3> {};
static_assert(GripperDims::kFeatures == 20);

/// Use case B (sec. VI-B): 6 joints, M = 4, H = 5, suction theta_z -> 18 features (the paper's count).
struct SuctionDims : DimsBase<6, 4, 5, 1> {};
static_assert(SuctionDims::kFeatures == 18);

/// A 7-joint arm (Panda-class) with the suction tool.
struct Suction7Dims : DimsBase<7, 4, 5, 1> {};

}  // namespace ramo

namespace ramo {

/// A 7-joint arm (Panda-class) with the 2-finger gripper (use case A): 20 features, as GripperDims.
struct Gripper7Dims : DimsBase<7, 4, 5, 3> {};
static_assert(Gripper7Dims::kFeatures == 20);

}  // namespace ramo
