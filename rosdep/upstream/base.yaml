# Subset of the upstream rosdistro file rosdep/base.yaml (github.com/ros/rosdistro,
# as of late 2026): the same entries, re-serialised, for reset_uio's package.xml keys only, so
# that the test command's catkin_lint and key resolution (rosdep/catkin_lint.sh,
# rosdep/resolve_keys.py) run with no network.
# reset_uio's own rules, for the keys upstream lacks, are in rosdep/reset_uio.yaml.
boost:
  alpine: [boost-dev]
  arch: [boost]
  cygwin: [libboost-devel, libboost1.40]
  debian: [libboost-all-dev]
  fedora: [boost-devel]
  freebsd: [py27-boost-libs]
  gentoo: ['dev-libs/boost[python]']
  macports: [boost]
  nixos: [boost]
  openembedded: [boost@openembedded-core]
  opensuse: [libboost_atomic1_66_0-devel, libboost_headers1_66_0-devel, libboost_system1_66_0-devel, libboost_thread1_66_0-devel,
    libboost_chrono1_66_0-devel, libboost_date_time1_66_0-devel, libboost_serialization1_66_0-devel, libboost_filesystem1_66_0-devel,
    libboost_program_options1_66_0-devel, libboost_python-py2_7-1_66_0-devel, libboost_python-py3-1_66_0-devel,
    libboost_signals1_66_0-devel, libboost_regex1_66_0-devel, libboost_iostreams1_66_0-devel]
  rhel: [boost-devel, 'boost-python%{python3_pkgversion}-devel']
  slackware:
    slackpkg:
      packages: [boost]
  ubuntu: [libboost-all-dev]
eigen:
  alpine: [eigen-dev]
  arch: [eigen]
  debian: [libeigen3-dev]
  fedora: [eigen3-devel]
  freebsd: [eigen]
  gentoo: [dev-cpp/eigen]
  macports: [eigen3]
  nixos: [eigen]
  openembedded: [libeigen@meta-oe]
  opensuse: [eigen3-devel]
  rhel: [eigen3-devel]
  slackware:
    slackpkg:
      packages: [eigen3]
  ubuntu: [libeigen3-dev]
gfortran:
  arch: [gcc-fortran]
  debian: [gfortran]
  fedora: [gcc-gfortran]
  gentoo: ['sys-devel/gcc[fortran]']
  nixos: [gfortran]
  ubuntu: [gfortran]
gtest:
  alpine: [gtest-dev, gtest]
  arch: [gtest]
  debian: [libgtest-dev]
  fedora: [gtest-devel]
  freebsd: [googletest]
  gentoo: [dev-cpp/gtest]
  macports: [ros-gtest]
  nixos: [gtest]
  openembedded: [gtest@meta-oe]
  opensuse: [gtest]
  rhel: [gtest-devel]
  slackware: [gtest]
  ubuntu: [libgtest-dev]
libblas-dev:
  arch: [cblas]
  debian: [libblas-dev]
  fedora: [blas-devel]
  gentoo: [virtual/blas]
  nixos: [blas]
  openembedded: [openblas@meta-ros-common]
  rhel: [blas-devel]
  ubuntu: [libblas-dev]
libceres-dev:
  arch: [ceres-solver]
  debian: [libceres-dev]
  fedora: [ceres-solver-devel, suitesparse-devel, flexiblas-devel]
  gentoo: ['sci-libs/ceres-solver[sparse,lapack]']
  nixos: [ceres-solver]
  openembedded: [ceres-solver@meta-oe]
  rhel:
    '*': [ceres-solver-devel, suitesparse-devel, flexiblas-devel]
    '8': [ceres-solver-devel]
  ubuntu: [libceres-dev]
libgoogle-glog-dev:
  arch: [google-glog]
  debian: [libgoogle-glog-dev]
  fedora: [glog-devel]
  gentoo: [dev-cpp/glog]
  nixos: [glog]
  openembedded: [glog@meta-oe]
  opensuse: [glog-devel]
  rhel: [glog-devel]
  ubuntu: [libgoogle-glog-dev]
liblapack-dev:
  arch: [lapack]
  debian: [liblapack-dev]
  fedora: [lapack-devel]
  gentoo: [virtual/lapack]
  nixos: [liblapack]
  openembedded: [lapack@meta-oe]
  opensuse: [lapack-devel]
  rhel: [lapack-devel]
  ubuntu: [liblapack-dev]
nlohmann-json-dev:
  arch: [nlohmann-json]
  debian:
    '*': [nlohmann-json3-dev]
    stretch: [nlohmann-json-dev]
  fedora: [json-devel]
  gentoo: [dev-cpp/nlohmann_json]
  nixos: [nlohmann_json]
  openembedded: [nlohmann-json@meta-oe]
  rhel: [json-devel]
  ubuntu:
    '*': [nlohmann-json3-dev]
    bionic: [nlohmann-json-dev]
yaml-cpp:
  alpine: [yaml-cpp-dev]
  arch: [yaml-cpp]
  debian: [libyaml-cpp-dev]
  fedora: [yaml-cpp-devel]
  freebsd: [yaml-cpp]
  gentoo: [dev-cpp/yaml-cpp]
  macports: [yaml-cpp]
  nixos: [yaml-cpp]
  openembedded: [yaml-cpp@meta-ros-common]
  opensuse: [yaml-cpp-devel]
  rhel: [yaml-cpp-devel]
  slackware: [yaml-cpp]
  ubuntu: [libyaml-cpp-dev]
