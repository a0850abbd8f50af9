// The interaction fields of seed 003 §A for one frame: with the right hand r, left hand
// l, tool t and target object o, the six fields F^{r->t}, F^{t->r}, F^{l->o}, F^{o->l},
// F^{t->o}, F^{o->t}, where F^{a->b} holds for every vertex of mesh a the distance to
// the nearest vertex of mesh b (metres). Each target mesh gets one KD-tree per frame
// (nearest_neighbor.h), shared by the fields that look it up; a field is computed when
// both of its meshes are given.
#pragma once

#include <Eigen/Core>
#include <array>
#include <limits>
#include <map>
#include <string>
#include <utility>

namespace hoikit {

// The seed's six fields as (from, to) mesh letters, in its order; named from + to
// ("rt", "tr", ...), as io/benchmarks/fields_file.h stores them.
inline constexpr std::array<std::pair<char, char>, 6> kInteractionFieldPairs = {
    {{'r', 't'}, {'t', 'r'}, {'l', 'o'}, {'o', 'l'}, {'t', 'o'}, {'o', 't'}}};

// `posed_vertices`: by mesh letter (r, l, t, o), the vertices in one common frame
// (metres). Distances above `clamp` are clamped (ARCTIC clamps at 0.1 m; the default
// is the seed's unclamped definition). A mesh without vertices gives fields of +inf
// (to it) or empty fields (from it).
std::map<std::string, Eigen::VectorXd> ComputeInteractionFields(
    const std::map<char, Eigen::Matrix3Xd>& posed_vertices,
    double clamp = std::numeric_limits<double>::infinity());

}  // namespace hoikit
