# rosdep rules for the system keys of reset_uio's package.xml that the upstream rosdistro
# (rosdep/base.yaml, rosdep/python.yaml) has no rule for. A custom source: one line
#   yaml file:///PATH/TO/reset_uio/rosdep/reset_uio.yaml
# in /etc/ros/rosdep/sources.list.d/50-reset_uio.list, then `rosdep update` (README, "rosdep").
# Only the platforms where the package exists are listed: rosdep then names the key and the
# OS it lacks a rule for instead of resolving it to nothing.
#
# CSDP, the SDP solver of the Theorem 1 LMIs (src/core/sdp.cpp): Debian's libsdp-dev (source
# package coinor-csdp, 6.2.0-4 in bookworm). Ubuntu 20.04 has none: its coinor-csdp 6.2.0-1
# ships the csdp binary only, no library and headers; build CSDP from source there (README).
libsdp-dev:
  debian:
    bookworm: [libsdp-dev]
# DSDP, the other SDP solver of the Theorem 1 LMIs (src/core/sdp_dsdp.cpp), the one Ubuntu
# 20.04 has: Debian and Ubuntu libdsdp-dev (source package dsdp, 5.8-10 in bookworm; upstream
# rosdistro has no dsdp key as of late 2026).
libdsdp-dev:
  debian:
    bookworm: [libdsdp-dev]
  ubuntu:
    focal: [libdsdp-dev]
# SLICOT, the CARE / Lyapunov solvers (riccati.h, lyapunov.h): Debian and Ubuntu libslicot-dev
# (source package slicot, 5.0+20101122).
libslicot-dev:
  debian:
    bookworm: [libslicot-dev]
  ubuntu:
    focal: [libslicot-dev]
