// SPDX-License-Identifier: MIT
// Built only with FE2DEM_SANITIZE: the sanitizers' defaults for every program of the build,
// whatever environment a test starts it in (the MPI tests start fe2dem under `env -i`).
// Leak checking is off: Open MPI and PETSc leave their start-up allocations at exit, from
// plugins unloaded by then, which LeakSanitizer can neither attribute nor suppress.
extern "C" const char* __asan_default_options() { return "detect_leaks=0"; }
extern "C" const char* __ubsan_default_options() { return "print_stacktrace=1:halt_on_error=1"; }
