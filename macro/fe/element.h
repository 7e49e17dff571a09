// SPDX-License-Identifier: MIT
#pragma once
// Trilinear hexahedra and bilinear quadrilaterals with full Gauss integration (2 points per
// direction). Nodes are numbered in DMPlex's closure order, so element arrays come straight
// from DMPlexVecGetClosure: quadrilateral (-1,-1), (1,-1), (1,1), (-1,1); hexahedron bottom
// (-1,-1,-1), (-1,1,-1), (1,1,-1), (1,-1,-1), then top (-1,-1,1), (1,-1,1), (1,1,1), (-1,1,1).
#include <Eigen/Core>
#include <array>
#include <vector>

namespace fe2dem {

struct ReferenceElement {
  int dim = 3, nodes = 8;
  std::vector<Eigen::Vector3d> node_xi;  ///< natural coordinates of the nodes
  std::vector<Eigen::Vector3d> gauss_xi;
  std::vector<double> gauss_w;
  /// Order of the nodes as VTK/XDMF number them (index into the closure order).
  std::vector<int> vtk_order;

  static const ReferenceElement& get(int dim);
  /// Shape functions and their natural derivatives (nodes x dim) at xi.
  void shape(const Eigen::Vector3d& xi, Eigen::VectorXd& N, Eigen::MatrixXd& dN) const;
};

}  // namespace fe2dem
