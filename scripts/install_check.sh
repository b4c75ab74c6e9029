#!/usr/bin/env bash
# reset_uio as a user gets it from `catkin_make install`, and nothing else (the install-space check):
#   scripts/install_check.sh WS SRC [PREFIX]
# WS: a built catkin workspace (scripts/ruio's build/), SRC its source space, PREFIX the
# install prefix (default: a new temporary folder, removed at the end).
# 1. `catkin_make install/fast -DCMAKE_INSTALL_PREFIX=PREFIX` in WS (already built: /fast skips
#    make's walk over the build): a configure and the copy, no compile (no install prefix is
#    compiled in: python_script.h). The devel space keeps its content; WS's cache keeps PREFIX
#    until the next catkin_make (every `scripts/ruio build`), which configures WS's own prefix
#    back (catkin_make always passes one): restoring it here would cost another configure.
# 2. In an environment holding only the system ROS and PREFIX/setup.bash (not WS/devel, not
#    the source tree): `rosrun reset_uio ruio_design --help`; `roslaunch --files` and the
#    nodes' command lines of paper_example.launch (rviz:=true too) all resolve inside PREFIX;
#    the nodelet's plugin xml and library are installed and exported (rospack plugins);
#    a headless `roslaunch reset_uio paper_example.launch` publishes /reset_uio/estimate.
set -eo pipefail
export PATH="/usr/bin:/bin:/usr/sbin:/sbin"
WS="$(cd "${1:?usage: $0 WS SRC [PREFIX]}" && pwd)"
SRC="$(cd "${2:?usage: $0 WS SRC [PREFIX]}" && pwd)"
PREFIX="${3:-}"
own_prefix=false
if [ -z "$PREFIX" ]; then PREFIX="$(mktemp -d /tmp/ruio_install.XXXXXX)"; own_prefix=true; fi
mkdir -p "$PREFIX"
PREFIX="$(cd "$PREFIX" && pwd)"
step() { printf '== %s (%ds)\n' "$*" "$SECONDS"; }
fail() { echo "install_check: $*" >&2; exit 1; }

cleanup() {
  stop_launch
  if $own_prefix; then rm -rf "$PREFIX"; fi
}
# roslaunch and its nodes: SIGINT, then SIGTERM after 15 s, SIGKILL after 20 s.
stop_launch() {
  [ -n "${LAUNCH_PID:-}" ] || return 0
  local i
  kill -INT "$LAUNCH_PID" 2>/dev/null || true
  for i in $(seq 1 40); do kill -0 "$LAUNCH_PID" 2>/dev/null || break; sleep 0.5
    [ "$i" -ne 30 ] || kill -TERM "$LAUNCH_PID" 2>/dev/null || true; done
  kill -KILL "$LAUNCH_PID" 2>/dev/null || true
  wait "$LAUNCH_PID" 2>/dev/null || true
  LAUNCH_PID=""
}
trap cleanup EXIT

step "catkin_make install into $PREFIX"
# In a clean environment: catkin records the CMAKE_PREFIX_PATH of the configure as the install
# space's parent workspaces, and the test command runs this with WS/devel sourced (seen in a
# fresh clone: the install's setup.bash then put WS/devel and the source space back).
env -i HOME="$HOME" PATH=/usr/bin:/bin LANG=C.UTF-8 bash -c '
  [ ! -f /opt/ros/noetic/setup.bash ] || source /opt/ros/noetic/setup.bash
  cd "$0" && catkin_make --source "$1" install/fast -DCMAKE_INSTALL_PREFIX="$2"' "$WS" "$SRC" "$PREFIX" \
   >"$WS/install_check_build.log" 2>&1 || { tail -n 40 "$WS/install_check_build.log"; fail "catkin_make install failed"; }
if grep -E '^\[ *[0-9]+%\] Building' "$WS/install_check_build.log"; then
  fail "catkin_make install recompiled the lines above (an install prefix in a compile flag?)"
fi
[ -f "$PREFIX/setup.bash" ] || fail "no $PREFIX/setup.bash"

# Everything below runs in a fresh environment: the system ROS, then the install space only.
cat >"$PREFIX/.install_check_env.bash" <<EOF
[ ! -f /opt/ros/noetic/setup.bash ] || source /opt/ros/noetic/setup.bash
source "$PREFIX/setup.bash"
export ROS_HOME="$PREFIX/.ros_home" ROS_LOG_DIR="$PREFIX/.ros_home/log"
EOF
in_install() {
  # (positional arguments cleared before sourcing: setup.bash passes them to setup.sh's options)
  env -i HOME="$HOME" PATH=/usr/bin:/bin LANG=C.UTF-8 \
    bash -c 'prefix="$0"; cmd=("$@"); set --; source "$prefix/.install_check_env.bash" && "${cmd[@]}"' "$PREFIX" "$@"
}
inside() { case "$1" in "$PREFIX"/*) return 0 ;; *) return 1 ;; esac; }

step "environment, rosrun reset_uio ruio_design --help"
env_out="$(in_install bash -c 'rospack find reset_uio; echo "$ROS_PACKAGE_PATH:$CMAKE_PREFIX_PATH:$LD_LIBRARY_PATH"')"
pkg="$(printf '%s\n' "$env_out" | head -n 1)"
echo "rospack find reset_uio: $pkg"
inside "$pkg" || fail "reset_uio resolves to $pkg, not inside $PREFIX"
case ":$(printf '%s\n' "$env_out" | tail -n 1):" in
  *"$WS/devel"*|*"$SRC"*) fail "the install environment still sees the workspace: $env_out" ;;
esac
help="$(in_install rosrun reset_uio ruio_design --help 2>&1)" || { echo "$help"; fail "ruio_design --help failed"; }
printf '%s\n' "$help" | head -n 1
printf '%s' "$help" | grep -q "^usage: ruio_design" || fail "rosrun did not run ruio_design"

step "roslaunch --files reset_uio paper_example.launch"
files="$(in_install roslaunch --files reset_uio paper_example.launch)" || fail "roslaunch --files failed"
for f in $files; do
  inside "$f" && [ -f "$f" ] || fail "launch file $f is not an installed file"
  echo "  $f"
done
# The nodes' executables and the parameters (loading the config reads every YAML file the launch
# loads: a missing one fails), in one Python process; rviz:=true's config.
in_install python3 - "$PREFIX" <<'PY' || fail "paper_example.launch does not resolve to the install space"
import sys
import roslaunch.config, roslaunch.rlutil, roslib.packages
prefix = sys.argv[1] + "/"
config = roslaunch.config.load_config_default(
    roslaunch.rlutil.resolve_launch_arguments(["reset_uio", "paper_example.launch"]), None)
bad = []
for node in config.nodes:
    exe = roslib.packages.find_node(node.package, node.type)
    print("  %s: %s" % (node.name, exe[0] if exe else "not found"))
    if not exe or not exe[0].startswith(prefix):
        bad.append("%s runs %s" % (node.name, exe))
plant = config.params["/plant_sim/plant_file"].value
print("  /plant_sim/plant_file: %s; %d /reset_uio params" % (
    plant, sum(k.startswith("/reset_uio/") for k in config.params)))
if not plant.startswith(prefix): bad.append("plant_file " + plant)
if not any(k.startswith("/reset_uio/") for k in config.params):
    bad.append("no /reset_uio parameters")
sys.exit("\n".join(bad) if bad else 0)
PY
[ -f "$pkg/rviz/reset_uio.rviz" ] || fail "rviz:=true's $pkg/rviz/reset_uio.rviz is not installed"

step "reset_uio/ResetUioNodelet: plugin description and library"
plugins="$(in_install rospack plugins --attrib=plugin nodelet)" || fail "rospack plugins failed"
xml="$(printf '%s\n' "$plugins" | awk '$1 == "reset_uio" {print $2}')"
echo "  $xml"
inside "$xml" && [ -f "$xml" ] || fail "nodelet_plugins.xml is not exported from the install space ($plugins)"
grep -q 'name="reset_uio/ResetUioNodelet"' "$xml" || fail "$xml declares no reset_uio/ResetUioNodelet"
[ -f "$PREFIX/lib/libreset_uio_nodelet.so" ] || fail "the nodelet library is not installed in $PREFIX/lib"

step "headless paper_example.launch: first estimates"
port="$(python3 -c 'import socket; s = socket.socket(); s.bind(("127.0.0.1", 0)); print(s.getsockname()[1])')"
master="http://127.0.0.1:$port"
# A simple command in the background: $! is roslaunch itself (env and bash exec), which stops
# its nodes on SIGINT (a subshell in between would ignore the signal).
env -i HOME="$HOME" PATH=/usr/bin:/bin LANG=C.UTF-8 ROS_MASTER_URI="$master" \
  bash -c 'source "$0/.install_check_env.bash" && exec roslaunch -p "$1" reset_uio paper_example.launch kalman:=false' \
  "$PREFIX" "$port" >"$PREFIX/.roslaunch.log" 2>&1 &
LAUNCH_PID=$!
estimates="$(in_install env ROS_MASTER_URI="$master" bash -c '
  for _ in $(seq 1 60); do rostopic list >/dev/null 2>&1 && break; sleep 0.5; done
  timeout 30 rostopic echo -n 3 -p /reset_uio/estimate/x_hat' 2>&1)" || true
stop_launch
printf '%s\n' "$estimates" | head -n 4
if [ "$(printf '%s\n' "$estimates" | grep -c '^[0-9]')" -lt 3 ]; then
  tail -n 30 "$PREFIX/.roslaunch.log"
  fail "no estimates on /reset_uio/estimate from the install space"
fi
step "ok: the install space at $PREFIX runs ruio_design, resolves paper_example.launch and estimates"
