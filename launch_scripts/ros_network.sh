# Sourced by the launch scripts after catkin_ws/devel/setup.bash: where the ROS master and the nodes
# listen. ROS 1 has no authentication (anyone who reaches a node's port can publish to it, call its
# services or shut it down), so by default everything listens on loopback only:
#   ROS_HOSTNAME=localhost   the master, rospy nodes and roscpp's TCPROS servers bind 127.0.0.1;
#   LD_PRELOAD of libretrieval_loopback_bind.so   roscpp's XML-RPC server too (it binds every
#                            interface whatever ROS_HOSTNAME says).
# ros_network_setup SCRIPT [HOST]: HOST (the user's --host) is this machine's address on a network
# the nodes should be reachable on; then nothing is bound to loopback only (README: Network).

ros_network_setup() {
  local script="$1" host="${2:-}"
  local master_host="${ROS_MASTER_URI#*://}"
  master_host="${master_host%%[:/]*}"
  if [ -z "$host" ]; then
    if [ -n "${ROS_IP:-}${ROS_HOSTNAME:-}" ] && [ "${ROS_HOSTNAME:-}" != localhost ]; then
      echo "$script: ignoring ROS_IP/ROS_HOSTNAME from the environment; binding to loopback (use --host to expose)" >&2
    fi
    case "$master_host" in
      localhost|127.*|::1|"[::1]") ;;
      *) echo "$script: ROS_MASTER_URI ($ROS_MASTER_URI) is on another machine; pass --host ADDRESS (this machine's" \
              "address on that network) to join it (README: Network)" >&2
         return 1 ;;
    esac
    unset ROS_IP
    export ROS_HOSTNAME=localhost
    # A bare name: found on LD_LIBRARY_PATH (catkin_ws/devel/lib, set by devel/setup.bash).
    export LD_PRELOAD="libretrieval_loopback_bind.so${LD_PRELOAD:+:$LD_PRELOAD}"
  else
    unset ROS_IP
    export ROS_HOSTNAME="$host"
    echo "$script: nodes reachable from the network at $host: ROS 1 has no authentication (README: Network)" >&2
  fi
}
