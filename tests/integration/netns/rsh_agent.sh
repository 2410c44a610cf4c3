#!/bin/sh
# Open MPI's "rsh agent" for hosts that are network namespaces of this machine
# (--mca plm_rsh_agent this-script): called as `rsh_agent.sh [options] HOST COMMAND...`, like
# ssh, it runs COMMAND through sh inside namespace $NETNS_PREFIX$HOST, in a UTS namespace of
# its own whose hostname is HOST (nsenter, not `ip netns exec`, which also remounts /sys).
while [ $# -gt 0 ] && [ "${1#-}" != "$1" ]; do shift; done
host=$1
shift
exec nsenter --net="/run/netns/${NETNS_PREFIX:?}$host" unshare --uts sh -c 'hostname "$0" && exec sh -c "$1"' "$host" "$*"
