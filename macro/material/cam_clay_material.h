// SPDX-License-Identifier: MIT
#pragma once
// The `elastic` and `cam_clay` materials of a macro deck (docs/macro.md, "material").
#include <filesystem>
#include <memory>

#include "base/input.h"
#include "macro/material/cam_clay.h"
#include "macro/material/registry.h"

namespace fe2dem {

/// Hencky elasticity (params.plastic false) or Cam Clay: one prototype of HenckyCamClay.
class CamClayMaterial final : public MaterialModel {
 public:
  explicit CamClayMaterial(std::shared_ptr<const CamClayParams> p) : p_(std::move(p)) {}
  std::string name() const override { return p_->plastic ? "cam_clay" : "elastic"; }
  Prototypes make_prototypes(MPI_Comm comm, std::ostream* log) const override;
  const std::shared_ptr<const CamClayParams>& params() const { return p_; }

 private:
  std::shared_ptr<const CamClayParams> p_;
};

/// Reads E and nu and, for Cam Clay (`plastic`), M, beta, K, the initial plastic strain and
/// the hardening table (points, or a CSV file relative to `deck_dir`), then validates them.
std::shared_ptr<const CamClayParams> read_cam_clay_params(InputMap& m, const std::filesystem::path& deck_dir,
                                                          bool plastic);

}  // namespace fe2dem
