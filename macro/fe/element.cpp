// SPDX-License-Identifier: MIT
#include "macro/fe/element.h"

#include <cmath>

#include "base/error.h"

namespace fe2dem {

namespace {

ReferenceElement make(int dim) {
  ReferenceElement e;
  e.dim = dim;
  const double g = 1 / std::sqrt(3.0);
  if (dim == 2) {
    e.nodes = 4;
    e.node_xi = {{-1, -1, 0}, {1, -1, 0}, {1, 1, 0}, {-1, 1, 0}};
    e.vtk_order = {0, 1, 2, 3};
    for (double y : {-g, g})
      for (double x : {-g, g}) e.gauss_xi.emplace_back(x, y, 0);
    e.gauss_w.assign(4, 1.0);
  } else {
    e.nodes = 8;
    e.node_xi = {{-1, -1, -1}, {-1, 1, -1}, {1, 1, -1}, {1, -1, -1},
                 {-1, -1, 1},  {1, -1, 1},  {1, 1, 1},  {-1, 1, 1}};
    e.vtk_order = {0, 3, 2, 1, 4, 5, 6, 7};
    for (double z : {-g, g})
      for (double y : {-g, g})
        for (double x : {-g, g}) e.gauss_xi.emplace_back(x, y, z);
    e.gauss_w.assign(8, 1.0);
  }
  return e;
}

}  // namespace

const ReferenceElement& ReferenceElement::get(int dim) {
  static const ReferenceElement quad = make(2), hex = make(3);
  FE2DEM_CHECK(dim == 2 || dim == 3, "elements exist for dim 2 and 3, not " << dim);
  return dim == 2 ? quad : hex;
}

void ReferenceElement::shape(const Eigen::Vector3d& xi, Eigen::VectorXd& N,
                             Eigen::MatrixXd& dN) const {
  N.resize(nodes);
  dN.resize(nodes, dim);
  for (int a = 0; a < nodes; ++a) {
    double n = 1;
    Eigen::Vector3d d = Eigen::Vector3d::Ones();
    for (int k = 0; k < dim; ++k) {
      const double f = 0.5 * (1 + node_xi[a][k] * xi[k]);
      n *= f;
      for (int j = 0; j < dim; ++j) d[j] *= j == k ? 0.5 * node_xi[a][k] : f;
    }
    N[a] = n;
    dN.row(a) = d.head(dim).transpose();
  }
}

}  // namespace fe2dem
