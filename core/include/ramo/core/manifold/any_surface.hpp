#pragma once
/// A closed, heap-free, virtual-free choice of one surface type at start-up (the task
/// YAML names the surface). `BasicAnySurface<S...>` is a tagged union (std::variant)
/// over surface types; it satisfies `Surface` itself, so the controller holds an
/// `AllowableManifold<T, AnySurface>` and never names a concrete surface.
///
/// Adding a surface: write one type satisfying `Surface` (surface.hpp), then either use
/// it directly (`AllowableManifold<T, MySurface>`) or append it to the `AnySurface`
/// list below and give the loader its YAML keys. No controller code changes.

#include <utility>
#include <variant>

#include "ramo/core/manifold/surfaces.hpp"

namespace ramo::manifold {

template <Surface... Ss>
class BasicAnySurface {
 public:
  BasicAnySurface() = default;
  template <class S>
    requires(std::is_same_v<S, Ss> || ...)
  BasicAnySurface(const S& s) : v_(s) {}  // NOLINT(google-explicit-constructor): a surface is an AnySurface

  [[nodiscard]] SurfacePoint evaluate(double u, double v) const {
    return std::visit([u, v](const auto& s) { return s.evaluate(u, v); }, v_);
  }
  [[nodiscard]] SurfaceDomain domain() const {
    return std::visit([](const auto& s) { return s.domain(); }, v_);
  }
  void nonlinearBounds(double u, double v, NonlinearBounds& out) const {
    std::visit([&](const auto& s) { surfaceNonlinearBounds(s, u, v, out); }, v_);
  }
  /// The `kName` of the held surface (e.g. "cylinder_side"); "surface" if it has none.
  [[nodiscard]] const char* name() const {
    return std::visit(
        [](const auto& s) -> const char* {
          using S = std::decay_t<decltype(s)>;
          if constexpr (requires { S::kName; }) {
            return S::kName;
          } else {
            return "surface";
          }
        },
        v_);
  }
  /// Pointer to the held surface if it is an S, else nullptr.
  template <class S>
  [[nodiscard]] const S* get() const {
    return std::get_if<S>(&v_);
  }

 private:
  std::variant<Ss...> v_;
};

/// The surfaces the task YAML can name.
using AnySurface = BasicAnySurface<PlanePatch, Disk, CylinderSide, Sphere, BoxFace>;
static_assert(SurfaceWithNonlinearBounds<AnySurface>);

}  // namespace ramo::manifold
