// SPDX-License-Identifier: MIT
// The suite reads macro decks with every material of the project, as the fe2dem binary
// does: coupling/'s dem_rve joins the registry before the tests run.
#include "coupling/dem_rve_material.h"

namespace {
const bool kRegistered = (fe2dem::register_dem_rve_material(), true);
}  // namespace
