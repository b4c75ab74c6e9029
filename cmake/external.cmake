# Numerical libraries without CMake config files in Debian/Ubuntu:
#   CSDP (libsdp-dev) and/or DSDP (libdsdp-dev) for the Theorem 1 LMIs, SLICOT (libslicot-dev)
#   for CARE/Lyapunov.
# find_path/find_library(... REQUIRED) need CMake 3.18 (Ubuntu 20.04 has 3.16): each result is
# checked here instead, with the package to install, or the variable to set for a source build.
function(ruio_require var what hint)
  if(NOT ${var})
    message(FATAL_ERROR "reset_uio: ${what} not found. ${hint} "
      "Or point CMake at it: -D${var}=<path> (see doc/install.md, \"Solvers and platforms\").")
  endif()
endfunction()

# The SDP solver(s) of the Theorem 1 LMIs (sdp.h): -DRESET_UIO_SDP=csdp | dsdp | both | auto.
# auto (default): every one found, CSDP the run-time default when both are (ruio_design
# design --sdp= / RESET_UIO_SDP picks another); csdp, dsdp, both: exactly those, each required.
set(RESET_UIO_SDP auto CACHE STRING "SDP solver(s) of the Theorem 1 LMIs: auto, csdp, dsdp or both")
set_property(CACHE RESET_UIO_SDP PROPERTY STRINGS auto csdp dsdp both)
if(NOT RESET_UIO_SDP MATCHES "^(auto|csdp|dsdp|both)$")
  message(FATAL_ERROR "reset_uio: RESET_UIO_SDP=${RESET_UIO_SDP}: expected auto, csdp, dsdp or both")
endif()
find_path(RUIO_CSDP_INCLUDE_DIR csdp/declarations.h)
find_library(RUIO_CSDP_LIBRARY sdp)
find_path(RUIO_DSDP_INCLUDE_DIR dsdp/dsdp5.h)
find_library(RUIO_DSDP_LIBRARY dsdp)
set(RUIO_CSDP_HINT "CSDP is an SDP solver of the Theorem 1 LMIs: on Debian install libsdp-dev \
(apt-get install libsdp-dev, or rosdep with rosdep/reset_uio.yaml). Ubuntu 20.04 has no libsdp-dev \
(its coinor-csdp ships no library): build CSDP from source (github.com/coin-or/Csdp), or use DSDP \
(-DRESET_UIO_SDP=dsdp, libdsdp-dev).")
set(RUIO_DSDP_HINT "DSDP is an SDP solver of the Theorem 1 LMIs: install libdsdp-dev (Debian, Ubuntu \
20.04), or use CSDP (-DRESET_UIO_SDP=csdp, libsdp-dev).")
set(RUIO_WANT_CSDP OFF)
set(RUIO_WANT_DSDP OFF)
if(RESET_UIO_SDP STREQUAL "auto")
  if(RUIO_CSDP_INCLUDE_DIR AND RUIO_CSDP_LIBRARY)
    set(RUIO_WANT_CSDP ON)
  endif()
  if(RUIO_DSDP_INCLUDE_DIR AND RUIO_DSDP_LIBRARY)
    set(RUIO_WANT_DSDP ON)
  endif()
  if(NOT RUIO_WANT_CSDP AND NOT RUIO_WANT_DSDP)
    message(FATAL_ERROR "reset_uio: no SDP solver found for the Theorem 1 LMIs: install libsdp-dev (CSDP, "
      "Debian) or libdsdp-dev (DSDP, Debian and Ubuntu 20.04), or point CMake at a source build: "
      "-DRUIO_CSDP_INCLUDE_DIR=<dir holding csdp/> -DRUIO_CSDP_LIBRARY=<libsdp> (or RUIO_DSDP_..., "
      "dsdp/dsdp5.h, libdsdp). See doc/install.md, \"Solvers and platforms\".")
  endif()
endif()
if(RESET_UIO_SDP MATCHES "^(csdp|both)$")
  set(RUIO_WANT_CSDP ON)
  ruio_require(RUIO_CSDP_INCLUDE_DIR "CSDP's header csdp/declarations.h" "${RUIO_CSDP_HINT}")
  ruio_require(RUIO_CSDP_LIBRARY "CSDP's library libsdp" "${RUIO_CSDP_HINT}")
endif()
if(RESET_UIO_SDP MATCHES "^(dsdp|both)$")
  set(RUIO_WANT_DSDP ON)
  ruio_require(RUIO_DSDP_INCLUDE_DIR "DSDP's header dsdp/dsdp5.h" "${RUIO_DSDP_HINT}")
  ruio_require(RUIO_DSDP_LIBRARY "DSDP's library libdsdp" "${RUIO_DSDP_HINT}")
endif()

find_library(RUIO_SLICOT_LIBRARY slicot)
ruio_require(RUIO_SLICOT_LIBRARY "SLICOT's library libslicot"
  "SLICOT solves the CARE/Lyapunov equations: install libslicot-dev (Debian, Ubuntu).")

find_package(LAPACK REQUIRED)
find_package(BLAS REQUIRED)
# What the core needs for the chosen solvers: include dirs, libraries, compile definitions
# (sdp.cpp) and the backend sources not built (src/core/numerics/sdp_csdp.cpp, sdp_dsdp.cpp).
set(RUIO_SDP_INCLUDE_DIRS "")
set(RUIO_SDP_LIBRARIES "")
set(RUIO_SDP_DEFINITIONS "")
set(RUIO_SDP_UNBUILT_SOURCES "")
set(RUIO_SDP_BUILT "")
# One solver's share: built (include dir, library, RUIO_HAVE_<NAME>) or left out (its source).
macro(ruio_sdp_backend name want include_dir library)  # want: ON or OFF
  if("${want}")
    list(APPEND RUIO_SDP_INCLUDE_DIRS ${include_dir})
    list(APPEND RUIO_SDP_LIBRARIES ${library})
    string(TOUPPER ${name} upper_name)
    list(APPEND RUIO_SDP_DEFINITIONS RUIO_HAVE_${upper_name})
    list(APPEND RUIO_SDP_BUILT ${name})
  else()
    list(APPEND RUIO_SDP_UNBUILT_SOURCES ${PROJECT_SOURCE_DIR}/src/core/numerics/sdp_${name}.cpp)
  endif()
endmacro()
ruio_sdp_backend(csdp "${RUIO_WANT_CSDP}" "${RUIO_CSDP_INCLUDE_DIR}/csdp" "${RUIO_CSDP_LIBRARY}")
ruio_sdp_backend(dsdp "${RUIO_WANT_DSDP}" "${RUIO_DSDP_INCLUDE_DIR}" "${RUIO_DSDP_LIBRARY}")
list(APPEND RUIO_SDP_LIBRARIES ${LAPACK_LIBRARIES} ${BLAS_LIBRARIES} m)
message(STATUS "reset_uio: SDP solvers ${RUIO_SDP_BUILT} (RESET_UIO_SDP=${RESET_UIO_SDP}; run-time default: the first)")
set(RUIO_SLICOT_LIBRARIES ${RUIO_SLICOT_LIBRARY} ${LAPACK_LIBRARIES} ${BLAS_LIBRARIES} gfortran)
