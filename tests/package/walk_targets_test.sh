#!/usr/bin/env bash
# scripts/walk builds only target walknet_walk: every program it starts must be one of that
# target's dependencies, or a fresh clone's first walk would not find it.
# Usage: walk_targets_test.sh SCRIPTS_WALK PROGRAM...
set -euo pipefail
walk="$1"
shift
started="$(grep -o '"$bin/[A-Za-z0-9_]*"' "$walk" | sed 's|"$bin/||; s|"||' | sort -u)"
[ -n "$started" ] || { echo "walk_targets_test: found no \"\$bin/PROGRAM\" in $walk" >&2; exit 1; }
missing=0
for program in $started; do
  if ! printf '%s\n' "$@" | grep -qx "$program"; then
    echo "walk_targets_test: $walk starts $program, which target walknet_walk does not build; add it to walknet_walk in CMakeLists.txt" >&2
    missing=1
  fi
done
[ "$missing" -eq 0 ] && echo "walk_targets_test: walknet_walk builds all $(wc -w <<<"$started") programs scripts/walk starts"
exit "$missing"
