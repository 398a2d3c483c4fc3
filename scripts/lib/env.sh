# Sourced by the project's scripts: the environment for building and running the package.
# Debian's python3 has the ROS modules; another python3 first on PATH does not.
export PATH="/usr/bin:/bin:/usr/sbin:/sbin:${PATH}"
RSN_ROOT="$(cd "$(dirname "${BASH_SOURCE[0]}")/../.." && pwd)"
RSN_BUILD="${RSN_BUILD:-${RSN_ROOT}/build}"
export RSN_ROOT RSN_BUILD
# Logs and ROS_HOME inside the build folder: a test run leaves nothing in $HOME.
export ROS_HOME="${RSN_BUILD}/ros_home"
export ROS_LOG_DIR="${ROS_HOME}/log"
rsn_source_devel() {
  if [ -f "${RSN_BUILD}/devel/setup.bash" ]; then
    # shellcheck disable=SC1091
    set +u
    source "${RSN_BUILD}/devel/setup.bash"
    set -u
  fi
  export ROS_PACKAGE_PATH="${RSN_ROOT}${ROS_PACKAGE_PATH:+:${ROS_PACKAGE_PATH}}"
}
