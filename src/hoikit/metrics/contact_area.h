// The hand surface in contact with an object (seed 003 §F asks for the contact area
// beside Con.R): a hand vertex is in contact when its nearest object vertex is strictly
// closer than `contact_distance` or it is inside the closed object (the rule of
// metrics/interaction.h), and each vertex carries a third of the area of its faces, so
// the area of a hand entirely in contact is the hand's whole area (m^2).
#pragma once

#include "hoikit/geometry/triangle_mesh.h"

namespace hoikit {

double ContactArea(const TriangleMesh& hand, const TriangleMesh& object,
                   double contact_distance);

}  // namespace hoikit
