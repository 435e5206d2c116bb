#pragma once
/// Internal forces of four-node constant-strain tetrahedra (solid ELFORM 10), one batch of
/// kLanes elements at a time, as hex8_forces does for the hexahedron: gather -> kinematics at
/// the mid-step -> objective stress update and the law's batched update -> bulk viscosity,
/// stable step -> corner forces f_a = -(sigma - q I) b_a. No hourglass modes, no control.
#include "element/element_state.hpp"

#include <cstdint>
#include <span>

namespace crumple::element {

/// As hex8_forces, with 4 nodes per element: corner[12 (e - f) + 3 a + i].
ElementReduction tet4_forces(const material::Law& law, const SolidControls& controls,
                             std::span<const std::int32_t> conn, std::size_t count,
                             const NodalFields& nodes, double dt, std::size_t batch_begin,
                             std::size_t batch_end, ElementState& state, double* corner);

/// Speed that bounds the highest frequency of a free tetrahedron with tet4_step_length:
/// sqrt(max(3K, 2G) / rho), the largest eigenvalue of the isotropic elasticity tensor.
double tet4_step_wave_speed(const material::Elastic& el);

} // namespace crumple::element
