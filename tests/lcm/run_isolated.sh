#!/bin/sh
# Runs a command on an LCM bus of its own: a new user and network namespace (`unshare -r -n`,
# no root needed) with the loopback up and a multicast route on it (../shared/docs/STACK.md).
# Exits 77 (ctest: skipped) with a message where the namespace or the route cannot be made.
if ! unshare -r -n true 2>/dev/null; then
  echo "SKIP: 'unshare -r -n' is not permitted here (user namespaces disabled?): no isolated LCM bus"
  exit 77
fi
exec unshare -r -n sh -c '
  if ! ip link set lo up 2>/dev/null || ! ip route add 224.0.0.0/4 dev lo 2>/dev/null; then
    echo "SKIP: cannot set up loopback multicast in the namespace (ip link/route failed)"
    exit 77
  fi
  exec "$@"' sh "$@"
