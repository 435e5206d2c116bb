#pragma once
/// What an element block keeps from cycle to cycle, in element-batched structure of arrays
/// (core/batch.hpp), and the controls of its kernel. The layout is the element type's: stress and
/// the material's declared variables per integration point, and whatever the element itself
/// integrates (the stiffness-form hourglass displacements of the one-point hex).
#include "core/batch.hpp"
#include "element/element_type.hpp"
#include "material/material.hpp"

#include <cstdint>
#include <limits>

namespace crumple::element {

enum class HourglassForm { Viscous, Stiffness };

struct HourglassControl {
  int ihq = 1; ///< LS-DYNA type 1-5
  double qh = 0.1;
  HourglassForm form() const {
    return ihq >= 4 ? HourglassForm::Stiffness : HourglassForm::Viscous;
  }
  /// IHQ 1 uses the raw base vectors Gamma; 2-5 the orthogonalized gamma of F&B.
  bool orthogonal() const { return ihq != 1; }
};

/// Controls of a solid element kernel.
struct SolidControls {
  HourglassControl hourglass;
  double q1 = 1.5, q2 = 0.06; ///< bulk viscosity (quadratic, linear)
};

/// Largest number of state variables a law may declare per integration point.
inline constexpr int kMaxStateVariables = 16;

struct ElementState {
  BatchedArray stress;    ///< Cauchy stress at t^n, 6 per integration point (Voigt order)
  BatchedArray material;  ///< the law's declared variables, per integration point
  BatchedArray hourglass; ///< stiffness-form hourglass displacements (12 per hex), else empty
  friend bool operator==(const ElementState&, const ElementState&) = default;
};

/// The initial state of `count` elements of type t with law `law`.
ElementState make_element_state(ElementType t, const material::Law& law,
                                const SolidControls& controls, std::size_t count);

/// What a range of elements reports back: a min-reduction for the stable step, sums of energy
/// increments, and the first element whose volume went non-positive.
struct ElementReduction {
  double dt_min = std::numeric_limits<double>::infinity();
  std::int64_t dt_element = -1;  ///< index in block of the element that governs dt
  double d_internal = 0.0;       ///< internal work increment (stress and bulk viscosity)
  double d_hourglass = 0.0;      ///< hourglass work increment
  std::int64_t bad_element = -1; ///< index in block of a negative-volume element
  double bad_volume = 0.0;
  void merge(const ElementReduction& o);
};

/// Nodal positions x^{n+1} and velocities v^{n+1/2} the kernels gather from.
struct NodalFields {
  const double *x, *y, *z;
  const double *vx, *vy, *vz;
};

} // namespace crumple::element
