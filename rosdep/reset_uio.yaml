# rosdep rules for the system keys of reset_uio's package.xml that the upstream rosdistro
# (rosdep/base.yaml, rosdep/python.yaml) has no rule for. A custom source: one line
#   yaml file:///PATH/TO/reset_uio/rosdep/reset_uio.yaml
# in /etc/ros/rosdep/sources.list.d/50-reset_uio.list, then `rosdep update` (README, "rosdep").
# Only the platforms reset_uio is written for are listed (Debian bookworm, Ubuntu focal for
# Noetic): elsewhere rosdep names the key and the OS it lacks a rule for instead of guessing.
# `[]` is upstream's "nothing to install on this platform" (as language-pack-en's debian: []);
# rosdep/resolve_keys.py (the test command) resolves every package.xml key on both platforms.
#
# CSDP, one of the two SDP solvers of the Theorem 1 LMIs (src/core/numerics/sdp_csdp.cpp): Debian's
# libsdp-dev (source package coinor-csdp, 6.2.0-4 in bookworm). Ubuntu 20.04 has none: its
# coinor-csdp 6.2.0-1 ships the csdp binary only, no library or headers. CSDP is optional
# there: the build's RESET_UIO_SDP=auto (cmake/external.cmake) builds every solver it finds,
# and DSDP (libdsdp-dev, below, resolved on both) is always installed, so focal's rule is
# deliberately empty (doc/install.md, "rosdep"). A CSDP built from source is still used:
# -DRUIO_CSDP_INCLUDE_DIR=... -DRUIO_CSDP_LIBRARY=... (doc/install.md).
libsdp-dev:
  debian:
    bookworm: [libsdp-dev]
  ubuntu:
    focal: []
# DSDP, the other SDP solver of the Theorem 1 LMIs (src/core/numerics/sdp_dsdp.cpp), the one Ubuntu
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
