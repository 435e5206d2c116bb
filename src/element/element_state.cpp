#include "element/element_state.hpp"

#include <stdexcept>
#include <vector>

namespace crumple::element {

ElementState make_element_state(ElementType t, const material::Law& law,
                                const SolidControls& controls, std::size_t count) {
  const auto tr = traits(t);
  const auto vars = material::state_variables(law);
  if (vars.size() > static_cast<std::size_t>(kMaxStateVariables))
    throw std::logic_error("a material declares more state variables than an element holds");
  std::vector<double> initial;
  for (int p = 0; p < tr.points; ++p)
    for (const auto& v : vars) initial.push_back(v.initial);
  ElementState s;
  s.stress = BatchedArray(count, 6 * tr.points);
  s.material = BatchedArray(count, static_cast<int>(initial.size()), initial);
  if (t == ElementType::Hex8 && controls.hourglass.form() == HourglassForm::Stiffness)
    s.hourglass = BatchedArray(count, 12);
  return s;
}

void ElementReduction::merge(const ElementReduction& o) {
  if (o.dt_min < dt_min) {
    dt_min = o.dt_min;
    dt_element = o.dt_element;
  }
  d_internal += o.d_internal;
  d_hourglass += o.d_hourglass;
  if (bad_element < 0 && o.bad_element >= 0) {
    bad_element = o.bad_element;
    bad_volume = o.bad_volume;
  }
}

} // namespace crumple::element
