#pragma once
/// Topology of the eight-node hexahedron shared by the element kernels and the contact surfaces.
#include <array>

namespace crumple {

/// Local node numbers of the six faces of a hex in LS-DYNA order (nodes 1-4 the bottom face,
/// 5-8 above them), each ordered so that its right-hand-rule normal points out of the element.
inline constexpr std::array<std::array<int, 4>, 6> hex8_faces = {{
    {0, 3, 2, 1}, // bottom
    {4, 5, 6, 7}, // top
    {0, 1, 5, 4},
    {1, 2, 6, 5},
    {2, 3, 7, 6},
    {3, 0, 4, 7},
}};

} // namespace crumple
