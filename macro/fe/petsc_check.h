// SPDX-License-Identifier: MIT
#pragma once
// PETSc calls outside PETSc callbacks: an error code becomes a fe2dem::Error.
#include <petscsys.h>

#include "base/error.h"

#define FE2DEM_PETSC(call)                                                              \
  do {                                                                                  \
    const PetscErrorCode fe2dem_ierr_ = (call);                                         \
    if (fe2dem_ierr_) FE2DEM_FAIL("PETSc error " << fe2dem_ierr_ << " in " << #call);   \
  } while (false)
