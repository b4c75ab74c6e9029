# Numerical libraries without CMake config files in Debian/Ubuntu:
#   CSDP (libsdp-dev) for the Theorem 1 LMIs, SLICOT (libslicot-dev) for CARE/Lyapunov.
# find_path/find_library(... REQUIRED) need CMake 3.18 (Ubuntu 20.04 has 3.16): each result is
# checked here instead, with the package to install, or the variable to set for a source build.
function(ruio_require var what hint)
  if(NOT ${var})
    message(FATAL_ERROR "reset_uio: ${what} not found. ${hint} "
      "Or point CMake at it: -D${var}=<path> (see README, \"Supported platforms\").")
  endif()
endfunction()

find_path(RUIO_CSDP_INCLUDE_DIR csdp/declarations.h)
find_library(RUIO_CSDP_LIBRARY sdp)
set(RUIO_CSDP_HINT "CSDP is the SDP solver of the Theorem 1 LMIs: on Debian install libsdp-dev \
(apt-get install libsdp-dev, or rosdep with rosdep/reset_uio.yaml). Ubuntu 20.04 has no libsdp-dev \
(its coinor-csdp ships no library): build CSDP from source (github.com/coin-or/Csdp).")
ruio_require(RUIO_CSDP_INCLUDE_DIR "CSDP's header csdp/declarations.h" "${RUIO_CSDP_HINT}")
ruio_require(RUIO_CSDP_LIBRARY "CSDP's library libsdp" "${RUIO_CSDP_HINT}")

find_library(RUIO_SLICOT_LIBRARY slicot)
ruio_require(RUIO_SLICOT_LIBRARY "SLICOT's library libslicot"
  "SLICOT solves the CARE/Lyapunov equations: install libslicot-dev (Debian, Ubuntu).")

find_package(LAPACK REQUIRED)
find_package(BLAS REQUIRED)
set(RUIO_CSDP_INCLUDE_DIRS ${RUIO_CSDP_INCLUDE_DIR}/csdp)
set(RUIO_CSDP_LIBRARIES ${RUIO_CSDP_LIBRARY} ${LAPACK_LIBRARIES} ${BLAS_LIBRARIES} m)
set(RUIO_SLICOT_LIBRARIES ${RUIO_SLICOT_LIBRARY} ${LAPACK_LIBRARIES} ${BLAS_LIBRARIES} gfortran)
