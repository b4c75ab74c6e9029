# Subset of the upstream rosdistro file rosdep/python.yaml (github.com/ros/rosdistro,
# as of late 2026): the same entries, re-serialised, for reset_uio's package.xml keys only, so
# that the test command's catkin_lint and key resolution (rosdep/catkin_lint.sh,
# rosdep/resolve_keys.py) run with no network.
# reset_uio's own rules, for the keys upstream lacks, are in rosdep/reset_uio.yaml.
python3-matplotlib:
  alpine: [py3-matplotlib]
  arch: [python-matplotlib]
  debian: [python3-matplotlib]
  fedora: [python3-matplotlib]
  freebsd: [math/py-matplotlib]
  gentoo: [dev-python/matplotlib]
  nixos: [python3Packages.matplotlib]
  openembedded: [python3-matplotlib@meta-python]
  opensuse: [python3-matplotlib]
  osx:
    pip:
      depends: [pkg-config, freetype, libpng12-dev]
      packages: [matplotlib]
  rhel:
    '*': ['python%{python3_pkgversion}-matplotlib']
    '7': null
  slackware: [python3-matplotlib]
  ubuntu: [python3-matplotlib]
python3-numpy:
  alpine: [py3-numpy]
  arch: [python-numpy]
  debian: [python3-numpy]
  fedora: [python3-numpy]
  freebsd: [math/py-numpy]
  gentoo: [dev-python/numpy]
  nixos: [python3Packages.numpy]
  openembedded: [python3-numpy@openembedded-core]
  opensuse: [python3-numpy]
  rhel: ['python%{python3_pkgversion}-numpy']
  ubuntu: [python3-numpy]
python3-yaml:
  alpine: [py3-yaml]
  arch: [python-yaml]
  debian: [python3-yaml]
  fedora: [python3-PyYAML]
  freebsd: [devel/py-pyyaml]
  gentoo: [dev-python/pyyaml]
  nixos: [python3Packages.pyyaml]
  openembedded: [python3-pyyaml@openembedded-core]
  opensuse: [python3-PyYAML]
  osx:
    pip:
      packages: [pyyaml]
  rhel: ['python%{python3_pkgversion}-yaml']
  ubuntu: [python3-yaml]
