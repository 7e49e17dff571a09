// SPDX-License-Identifier: MIT
#pragma once
// PETSc calls outside PETSc callbacks: an error code becomes a fe2dem::Error carrying
// PETSc's own message (captured by the handler capture_petsc_errors() installs; without it
// the generic text of the code).
#include <petscsys.h>

#include <string>

#include "base/error.h"

namespace fe2dem {

/// Replaces PETSc's error handler (which prints a traceback) by one that keeps the message
/// of the error for FE2DEM_PETSC. Call once after PetscInitialize.
void capture_petsc_errors();
/// The message of the last PETSc error on this thread (cleared), or the text of `code`.
std::string take_petsc_error(PetscErrorCode code);

}  // namespace fe2dem

#define FE2DEM_PETSC(call)                                                                       \
  do {                                                                                           \
    const PetscErrorCode fe2dem_ierr_ = (call);                                                  \
    if (fe2dem_ierr_)                                                                            \
      FE2DEM_FAIL("PETSc error " << fe2dem_ierr_ << " in " << #call << ": "                     \
                                 << ::fe2dem::take_petsc_error(fe2dem_ierr_));                   \
  } while (false)
