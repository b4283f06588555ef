#pragma once
// Smoothing of a per-element vector field over a patch of elements: each round takes every
// node's mean of the elements around it, then every element's mean of its four nodes. P1
// gradients in a sheet one or two elements thick vary with each element's shape; a couple of
// rounds leave the field's direction and remove that noise.
#include <array>
#include <vector>

#include <Eigen/Core>

namespace pneuma::fibres {

void smooth_element_vectors(const std::vector<std::array<int, 4>>& tets, std::vector<Eigen::Vector3d>& field, int rounds);

}  // namespace pneuma::fibres
