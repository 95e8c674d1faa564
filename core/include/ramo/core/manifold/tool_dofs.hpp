#pragma once
/// Tool DOF sets (paper sec. IV-B, fig. 5): translations phi along and rotations theta
/// about the axes of the task frame {tf}, in a configured order. chi_tool lists them in
/// that order; the rotations compose in that order in eq. (10) (intrinsic: each about the
/// axis of the frame already turned by the previous ones).

#include <array>
#include <cstdint>

namespace ramo::manifold {

enum class ToolDofKind : std::uint8_t {
  kTranslation,  ///< phi, m
  kRotation,     ///< theta, rad
};

/// One tool DOF: a translation along or a rotation about axis 0 (x), 1 (y) or 2 (z) of {tf}.
struct ToolDof {
  ToolDofKind kind = ToolDofKind::kRotation;
  int axis = 2;
  friend bool operator==(const ToolDof&, const ToolDof&) = default;
};

/// "phi_x", "phi_y", "phi_z", "theta_x", "theta_y", "theta_z".
[[nodiscard]] const char* toolDofName(const ToolDof& d);

/// The ordered tool DOF of one deployment; T = Dims::kToolDofs.
template <int T>
struct ToolDofSet {
  static_assert(T >= 0);
  std::array<ToolDof, static_cast<std::size_t>(T)> dofs{};
  [[nodiscard]] const ToolDof& operator[](int i) const { return dofs[static_cast<std::size_t>(i)]; }
  [[nodiscard]] ToolDof& operator[](int i) { return dofs[static_cast<std::size_t>(i)]; }
};

/// Fig. 5, 2-finger gripper: chi_tool = [phi_x, phi_z, theta_x].
[[nodiscard]] inline ToolDofSet<3> gripperToolDofs() {
  return {{ToolDof{ToolDofKind::kTranslation, 0}, ToolDof{ToolDofKind::kTranslation, 2},
           ToolDof{ToolDofKind::kRotation, 0}}};
}

/// Fig. 5, suction cup: chi_tool = [theta_z].
[[nodiscard]] inline ToolDofSet<1> suctionToolDofs() { return {{ToolDof{ToolDofKind::kRotation, 2}}}; }

/// Which frame's axes the translations phi follow in eq. (9).
enum class TranslationFrame : std::uint8_t {
  /// Axes of the goal frame R_G (after the tool rotations of eq. 10): the goal is
  /// Gamma_obj * Gamma_perp(u, v) * Rot(Theta) * Trans(Phi). phi_z is then the stand-off
  /// along the tool's own (possibly tilted) approach axis. The default.
  kGoal,
  /// Axes of the normal frame R_obj ^obj R_perp (before the tool rotations): the
  /// translations do not depend on the theta's.
  kNormal,
};

}  // namespace ramo::manifold
