// SPDX-License-Identifier: MIT
#pragma once
// The project's two checking macros (see docs/design.md, "Errors"):
//   FE2DEM_ASSERT(cond, msg)  debug-only precondition, compiled out with NDEBUG;
//   FE2DEM_CHECK(cond, msg)   always-on run-time check; throws fe2dem::Error.
// `msg` is a stream expression: FE2DEM_CHECK(n > 0, "n = " << n).
// main() catches fe2dem::Error (and std::exception), prints it and exits non-zero; a
// failed check's " [check failed: ...]" source location is printed with FE2DEM_VERBOSE=1 only.
#include <sstream>
#include <stdexcept>
#include <string>

namespace fe2dem {

/// Every error the project raises on purpose: bad input, failed checks, I/O failures.
class Error : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

}  // namespace fe2dem

#define FE2DEM_CHECK(cond, msg)                                                   \
  do {                                                                            \
    if (!(cond)) {                                                                \
      std::ostringstream fe2dem_os_;                                              \
      fe2dem_os_ << msg << " [check failed: " #cond " at " << __FILE__ << ":"     \
                 << __LINE__ << "]";                                              \
      throw ::fe2dem::Error(fe2dem_os_.str());                                    \
    }                                                                             \
  } while (false)

#define FE2DEM_FAIL(msg)                          \
  do {                                            \
    std::ostringstream fe2dem_os_;                \
    fe2dem_os_ << msg;                            \
    throw ::fe2dem::Error(fe2dem_os_.str());      \
  } while (false)

#ifdef NDEBUG
#define FE2DEM_ASSERT(cond, msg) ((void)0)
#else
#define FE2DEM_ASSERT(cond, msg) FE2DEM_CHECK(cond, msg)
#endif
