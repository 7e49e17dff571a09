// SPDX-License-Identifier: MIT
#include "macro/fe/petsc_check.h"

namespace fe2dem {

namespace {

thread_local std::string g_message;

// PETSc calls the handler where an error is raised (PETSC_ERROR_INITIAL, with the
// formatted message) and again in every function it passes through on the way up.
PetscErrorCode keep_message(MPI_Comm, int, const char* function, const char*, PetscErrorCode code,
                            PetscErrorType type, const char* message, void*) {
  if (type == PETSC_ERROR_INITIAL)
    g_message = std::string(message ? message : "") + " (in " + (function ? function : "?") + ")";
  return code;
}

}  // namespace

void capture_petsc_errors() { PetscPushErrorHandler(keep_message, nullptr); }

std::string take_petsc_error(PetscErrorCode code) {
  std::string m;
  m.swap(g_message);
  if (m.empty()) {
    const char* text = nullptr;
    PetscErrorMessage(code, &text, nullptr);
    m = text ? text : "unknown error";
  }
  return m;
}

}  // namespace fe2dem
