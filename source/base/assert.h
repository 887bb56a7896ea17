/**
 * @file
 * deal.II's Assert and AssertDimension for the core library.  Private.
 *
 * In a debug build (deal.II's debug configuration defines DEBUG) this is
 * deal.II's exceptions.h itself, so the invariants are checked with
 * deal.II's messages.  In a release build deal.II's Assert expands to
 * nothing, but its header still brings OpenMPI's C++ bindings and the
 * static initialisers of Teuchos and Kokkos into every translation unit
 * that includes it, and with them a dozen shared libraries that every
 * program linking libintact must load and initialise at start-up (about
 * 6 ms of the 10 ms intact-mesh needed to start, doc/quality.md).  A
 * release build therefore gets the same empty expansion without the
 * header.
 */
#pragma once

#ifdef DEBUG
#  include <deal.II/base/exceptions.h>
#else
#  ifndef Assert
#    define Assert(condition, exception) \
      do                                 \
        {                                \
        }                                \
      while (false)
#  endif
#  ifndef AssertDimension
#    define AssertDimension(a, b) \
      do                          \
        {                         \
        }                         \
      while (false)
#  endif
#endif
