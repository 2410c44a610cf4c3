#!/usr/bin/env bash
# Installs a Slurm controller, node daemon, client commands and munge from Debian 12's archive,
# for tests/integration/slurm_cluster.sh, which starts them by hand with a configuration of its
# own. Idempotent: when every package is already there it changes nothing (and needs no
# network). The packages' own services are not started (no systemd here, and none is wanted).
# Run as root. Exit status 0: installed; 1: they could not be installed.
set -euo pipefail

packages=(slurmctld slurmd slurm-client munge)

missing=()
for package in "${packages[@]}"; do
    if ! dpkg-query -W -f='${Status}' "$package" 2>/dev/null | grep -q "install ok installed"; then
        missing+=("$package")
    fi
done
if [ ${#missing[@]} -eq 0 ]; then
    echo "install-slurm-for-tests: all ${#packages[@]} packages are installed"
    exit 0
fi
[ "$(id -u)" -eq 0 ] || { echo "install-slurm-for-tests: needs root" >&2; exit 1; }

# invoke-rc.d asks policy-rc.d whether a package may start its service: 101 says no. Only a
# policy made here is removed again.
policy=/usr/sbin/policy-rc.d
if [ ! -e "$policy" ]; then
    printf '#!/bin/sh\nexit 101\n' >"$policy"
    chmod 755 "$policy"
    trap 'rm -f "$policy"' EXIT
fi

echo "install-slurm-for-tests: installing ${missing[*]}"
export DEBIAN_FRONTEND=noninteractive
apt-get update -q
apt-get install -y -q --no-install-recommends "${missing[@]}"
