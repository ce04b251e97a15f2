#!/bin/sh
# Runs a command on an LCM bus of its own: a new network namespace with the loopback up and a
# multicast route on it (../shared/docs/STACK.md). As root `unshare -n` makes it; otherwise a
# new user namespace too (`unshare -r -n`, no root needed; the kernel refuses that one inside a
# chroot, where root still has the first). Exits 77 (ctest: skipped) with a message where
# neither works or the route cannot be made.
if [ "$(id -u)" = 0 ] && unshare -n true 2>/dev/null; then
  flags="-n"
elif unshare -r -n true 2>/dev/null; then
  flags="-r -n"
else
  echo "SKIP: neither 'unshare -n' (as root) nor 'unshare -r -n' is permitted here (user namespaces disabled?): no isolated LCM bus"
  exit 77
fi
# $flags unquoted: one or two options.
exec unshare $flags sh -c '
  if ! ip link set lo up 2>/dev/null || ! ip route add 224.0.0.0/4 dev lo 2>/dev/null; then
    echo "SKIP: cannot set up loopback multicast in the namespace (ip link/route failed)"
    exit 77
  fi
  exec "$@"' sh "$@"
