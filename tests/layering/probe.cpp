// SPDX-License-Identifier: MIT
// Compiled by the Layering test (tests/layering/check.cmake) as part of targets that link
// one library each: FE2DEM_PROBE_HEADER is a header of the project, which compiles only
// where the target links the library that owns it.
#include FE2DEM_PROBE_HEADER

int fe2dem_layering_probe() { return 0; }
