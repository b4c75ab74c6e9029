# Numerical libraries without CMake config files in Debian:
#   CSDP (libsdp-dev) for the Theorem 1 LMIs, SLICOT (libslicot-dev) for CARE/Lyapunov.
find_path(RUIO_CSDP_INCLUDE_DIR csdp/declarations.h REQUIRED)
find_library(RUIO_CSDP_LIBRARY sdp REQUIRED)
find_library(RUIO_SLICOT_LIBRARY slicot REQUIRED)
find_package(LAPACK REQUIRED)
find_package(BLAS REQUIRED)
set(RUIO_CSDP_INCLUDE_DIRS ${RUIO_CSDP_INCLUDE_DIR}/csdp)
set(RUIO_CSDP_LIBRARIES ${RUIO_CSDP_LIBRARY} ${LAPACK_LIBRARIES} ${BLAS_LIBRARIES} m)
set(RUIO_SLICOT_LIBRARIES ${RUIO_SLICOT_LIBRARY} ${LAPACK_LIBRARIES} ${BLAS_LIBRARIES} gfortran)
