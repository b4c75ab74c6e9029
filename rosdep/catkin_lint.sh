#!/usr/bin/env bash
# catkin_lint with a rosdep database loaded, offline and writing nothing outside DB_DIR:
#   bash rosdep/catkin_lint.sh DB_DIR [PACKAGE_DIR] [catkin_lint options...]
# (default PACKAGE_DIR: this repo; default options: -W1 --strict). Without a database
# catkin_lint only warns "unknown dependencies will be ignored" and passes any key; with it a
# package.xml key that no rule resolves is an error. The database is built by `rosdep update`
# (python3-rosdep2) from the repo's files only: rosdep/upstream/ (the upstream rules for our
# keys and a one-distribution rosdistro index for noetic) and rosdep/reset_uio.yaml (ours).
# ROS_HOME (rosdep's cache and metadata), ROSDEP_SOURCE_PATH (the sources list) and
# ROSDISTRO_INDEX_URL all point into DB_DIR or the repo, so no network and no ~/.ros.
set -eo pipefail
export PATH="/usr/bin:/bin:${PATH}"
HERE="$(cd "$(dirname "${BASH_SOURCE[0]}")" && pwd)"
DB="${1:?usage: $0 DB_DIR [PACKAGE_DIR] [catkin_lint options...]}"; shift
PKG="${1:-$(dirname "$HERE")}"; shift || true
[ $# -gt 0 ] || set -- -W1 --strict
command -v rosdep >/dev/null || { echo "catkin_lint.sh: rosdep missing (apt-get install python3-rosdep2)" >&2; exit 2; }
mkdir -p "$DB/sources.list.d"
DB="$(cd "$DB" && pwd)"
printf 'yaml file://%s\n' "$HERE/upstream/base.yaml" "$HERE/upstream/python.yaml" "$HERE/reset_uio.yaml" \
  >"$DB/sources.list.d/20-reset_uio.list"
export ROS_HOME="$DB/ros_home" ROSDEP_SOURCE_PATH="$DB/sources.list.d"
export ROSDISTRO_INDEX_URL="file://$HERE/upstream/index-v4.yaml" ROS_DISTRO=noetic
rosdep update --rosdistro noetic >"$DB/rosdep_update.log" 2>&1 || {
  cat "$DB/rosdep_update.log" >&2; echo "catkin_lint.sh: rosdep update failed" >&2; exit 2; }
cd "$DB"   # nothing else reads the cwd
# catkin_lint checks that each key exists; whether it resolves on ubuntu:focal and
# debian:bookworm is rosdep/resolve_keys.py (the test command's rosdep_keys_resolve case).
exec catkin_lint --disable-cache --rosdistro noetic "$@" "$PKG"
