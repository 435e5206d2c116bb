#pragma once
/// Two-node discrete elements (*ELEMENT_DISCRETE with a translational *SECTION_DISCRETE): an
/// axial spring or damper between its nodes. The force F acts along the current axis n from
/// N1 to N2, tension positive: N1 takes +F n, N2 takes -F n. The elongation is
/// delta = l - l0 + OFFSET and the rate its time derivative n . (v2 - v1). Discrete elements have
/// no mass of their own (their nodes' masses come from other elements or *ELEMENT_MASS).
#include "element/element_state.hpp"

#include <cstdint>
#include <span>
#include <vector>

namespace crumple::element {

/// The force law of a block of discrete elements (its *MAT_S0x material).
struct DiscreteLaw {
  enum class Kind {
    Elastic,         ///< *MAT_SPRING_ELASTIC (S01): F = K delta
    Damper,          ///< *MAT_DAMPER_VISCOUS (S02): F = DC rate
    NonlinearElastic ///< *MAT_SPRING_NONLINEAR_ELASTIC (S04): F = curve(delta)
  };
  Kind kind = Kind::Elastic;
  double k = 0, c = 0;
  std::vector<double> x, y; ///< the force-deflection curve (NonlinearElastic)
  /// F(delta, rate) before the element's scale factor.
  double force(double delta, double rate) const;
  /// The largest stiffness dF/ddelta (springs) of the law.
  double max_stiffness() const;
};

/// What a block of discrete elements keeps besides its connectivity.
struct DiscreteBlock {
  DiscreteLaw law;
  std::vector<double> length0; ///< initial length of each element
  std::vector<double> scale;   ///< S of *ELEMENT_DISCRETE (force scale factor)
  std::vector<double> offset;  ///< OFFSET of *ELEMENT_DISCRETE (initial elongation)
  std::vector<double> step;    ///< stable step of each element, set from its nodes' masses
};

/// As hex8_forces, with 2 nodes per element: corner[6 (e - f) + 3 a + i]. The element state's
/// `material` holds, per element, the force and the elongation of the last evaluation; the
/// internal energy takes the trapezoidal work (F^n + F^{n+1}) / 2 (delta^{n+1} - delta^n) of
/// springs and F rate dt of dampers (rate at the mid-step velocities).
ElementReduction discrete_forces(const DiscreteBlock& block, std::span<const std::int32_t> conn,
                                 std::size_t count, const NodalFields& nodes, double dt,
                                 std::size_t batch_begin, std::size_t batch_end,
                                 ElementState& state, double* corner);

/// Stable step of a discrete element between nodal masses m1 and m2: 2 / omega with omega^2 =
/// k (1/m1 + 1/m2) for a spring of stiffness k; for a damper, the explicit limit
/// 2 / (c (1/m1 + 1/m2)). Infinite where the law adds no stiffness or damping.
double discrete_step(const DiscreteLaw& law, double scale, double m1, double m2);

} // namespace crumple::element
