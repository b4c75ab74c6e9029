# Sourced by scripts/ruio and scripts/sanitize_tests.sh: the catkin source space of a workspace
# of this repo, WS/.src, holding the package as WS/.src/reset_uio.
#   ruio_source_space WS REPO    -> prints WS/.src, made or refreshed
# The package dir is a real directory with one link per top-level entry of the repo, all but
# the one the workspace lies in (build/) and the dot entries (.git, ...). A single link
# reset_uio -> REPO (the old layout) made a loop whenever the workspace lies in the repo:
# rosrun runs `find -L` over the package, and REPO/build/.src/reset_uio led back to REPO
# ("find: File system loop detected", twice, on every rosrun). Without build/ in the view
# nothing under the package leads back to it. The paths stay in the workspace, so several
# clones or worktrees never share a source space, and compiler caches keyed on relative
# paths keep hitting. Links are remade at every call (a new or removed top-level entry).
ruio_source_space() {
  local ws="$1" repo="$2" pkg entry name
  mkdir -p "$ws/.src"
  ws="$(cd "$ws" && pwd -P)"; repo="$(cd "$repo" && pwd -P)"
  pkg="$ws/.src/reset_uio"
  [ -L "$pkg" ] && rm -f "$pkg"   # the old layout's link
  mkdir -p "$pkg"
  find "$pkg" -mindepth 1 -maxdepth 1 -type l -delete
  for entry in "$repo"/*; do
    name="$(basename "$entry")"
    case "$ws/" in "$entry"/*) continue ;; esac   # the entry holding this workspace
    ln -s "$entry" "$pkg/$name"
  done
  # A build dir configured for another source space (moved, or a hand-made one): CMake
  # refuses its cache and catkin_make re-runs CMake only without a Makefile; devel/.catkin
  # would keep listing the old source space in ROS_PACKAGE_PATH. The objects are kept.
  if [ -f "$ws/build/Makefile" ] && \
     ! grep -qsx "CMAKE_HOME_DIRECTORY:INTERNAL=$ws/.src" "$ws/build/CMakeCache.txt"; then
    rm -rf "$ws/build/CMakeCache.txt" "$ws/build/Makefile" "$ws/build/CMakeFiles" "$ws/devel/.catkin"
  fi
  printf '%s\n' "$ws/.src"
}
