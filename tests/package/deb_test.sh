#!/usr/bin/env bash
# The package test: CPack makes the .deb from the build tree and its control fields are
# checked. As root it is installed with dpkg -i — dpkg itself checks the dependencies and
# runs its triggers — into a copy-on-write view of this very system (an overlay over /, in
# a private mount namespace: the system is not touched), and removed again with dpkg -r;
# not as root it is unpacked (dpkg -x: the same files) after a check that every dependency
# is installed. Then its programs, started by its walknet_launch, walk 10 simulated seconds
# in lockstep without a fall (the analyser's summary.json), and the deployment file it
# ships runs with its programs.
# Usage: deb_test.sh BUILD_DIR WORK_DIR VERSION
#        deb_test.sh --walk BIN_DIR SHARE_DIR WORK_DIR   (the walk alone, in the installed view)
set -euo pipefail
fail() { echo "deb_test: $*" >&2; exit 1; }

# The installed programs in $1 (with their data in $2) walk, recorded by the installed
# recorder, every message signed with a key from the installed walknet_keygen.
walk_installed() {
local bin="$1" share="$2"
"$bin/walknet_keygen" "$work/key" 2>/dev/null || fail "the installed walknet_keygen failed"
port=$((7950 + $$ % 40))
cat >"$work/walk.yaml" <<YAML
lcm_url: "udpm://239.255.76.67:${port}?ttl=0&recv_buf_size=4194304"
prefix: DEB_
key: $work/key
hosts:
  here: {local: true}
processes:
  - {name: recorder, host: here, program: walknet_record, args: [$work/run.lcmlog], bus: url}
  - {name: body_supervisor, host: here, program: body_supervisor, args: [--v-ref, "0.2", --min-legs, "0"]}
$(for leg in L1 L2 L3 R1 R2 R3; do echo "  - {name: leg_agent_$leg, host: here, program: leg_agent, args: [--leg, $leg]}"; done)
  - {name: sim_kinematic, host: here, program: sim_kinematic, args: [--mode, lockstep, --duration, "10", --wait-for-agents, "6"], start_delay: 1.0, ends_run: true}
YAML
"$bin/walknet_launch" "$work/walk.yaml" --log-dir "$work/walk-logs" --quiet --duration 120 >"$work/walk.txt" 2>&1 ||
  { cat "$work/walk.txt" >&2; tail -n 5 "$work"/walk-logs/*.log >&2; fail "the lockstep walk of the installed programs failed"; }
grep -q "robot $share/config/robots/stick_insect.yaml" "$work/walk-logs/sim_kinematic.log" ||
  fail "the installed sim_kinematic did not take its robot from the package's $share/config"
"$bin/walknet_analyse" "$work/run.lcmlog" --out "$work/walk-out" --prefix DEB_ --key-file "$work/key" >"$work/analyse.txt" 2>&1 ||
  { cat "$work/analyse.txt" >&2; fail "the installed walknet_analyse failed"; }
summary="$work/walk-out/summary.json"
echo "deb_test: walked $(jq .distance_m "$summary") m in $(jq .duration_s "$summary") s, fell: $(jq .fell "$summary")"
[ "$(jq .fell "$summary")" = false ] || fail "the installed programs' walk fell ($summary)"
jq -e '.distance_m > 1.0' "$summary" >/dev/null || fail "the installed programs walked less than 1 m in 10 s ($summary)"

# The shipped one-machine deployment with the installed programs: after 5 s every process
# runs and none was restarted (a program that did not find its config would exit).
"$bin/walknet_launch" "$share/config/deployments/one_machine.yaml" --log-dir "$work/shipped-logs" \
  --status-file "$work/shipped-status.json" --status-period 0.5 --quiet --duration 6 >"$work/shipped.txt" 2>&1 &
launch_pid=$!
sleep 5
status="$(cat "$work/shipped-status.json")"
wait "$launch_pid" || { cat "$work/shipped.txt" >&2; fail "walknet_launch of the shipped one_machine.yaml failed"; }
jq -e '.processes | length == 8 and all(.state == "running" and .restarts == 0)' <<<"$status" >/dev/null ||
  { echo "$status" >&2; tail -n 5 "$work"/shipped-logs/*.log >&2; fail "not every process of the shipped one_machine.yaml ran"; }
echo "deb_test: the shipped one_machine.yaml ran its 8 processes from $bin"
}

if [ "${1:-}" = --walk ]; then
  work="$4"
  walk_installed "$2" "$3"
  exit 0
fi

build="$1"
work="$2"
version="$3"

rm -rf "$work"
mkdir -p "$work"
cpack --config "$build/CPackConfig.cmake" -B "$work/cpack" >"$work/cpack.log" 2>&1 || { cat "$work/cpack.log" >&2; fail "cpack failed"; }
deb="$(ls "$work"/cpack/walknet_*.deb)"
echo "deb_test: $deb ($(du -h "$deb" | cut -f1))"

field() { dpkg-deb -f "$deb" "$1"; }
[ "$(field Package)" = walknet ] || fail "Package is '$(field Package)', expected walknet"
[ "$(field Version)" = "$version" ] || fail "Version is '$(field Version)', expected the project's $version"
[ -n "$(field Maintainer)" ] || fail "no Maintainer"
depends="$(field Depends)"
echo "deb_test: Depends: $depends"
for lib in liblcm libsodium libyaml-cpp; do
  grep -q "$lib" <<<"$depends" || fail "Depends does not name $lib (dpkg-shlibdeps): $depends"
done
if [ "$(id -u)" -eq 0 ] && grep -qw overlay /proc/filesystems && command -v unshare >/dev/null; then
  echo "deb_test: dpkg -i into a copy-on-write view of this system (overlay over /, private mount namespace)"
  cp "$0" "$work/deb_test.sh"
  # The view's changes live in a tmpfs that goes with the namespace; the work folder is
  # bound into it, so that the logs of the walk stay where a failure can be looked into.
  unshare --mount --propagation private bash -euo pipefail -c '
    work="$1" deb="$2"
    fail() { echo "deb_test: $*" >&2; exit 1; }
    layers="$work/view"
    mkdir -p "$layers"
    mount -t tmpfs tmpfs "$layers"
    mkdir "$layers/upper" "$layers/scratch" "$layers/root"
    mount -t overlay overlay -o "lowerdir=/,upperdir=$layers/upper,workdir=$layers/scratch" "$layers/root"
    for d in /proc /dev /sys; do mount --rbind "$d" "$layers/root$d"; done
    mkdir -p "$layers/root$work"
    mount --bind "$work" "$layers/root$work"
    chroot "$layers/root" dpkg -i "$deb" >"$work/dpkg-i.txt" 2>&1 || { cat "$work/dpkg-i.txt" >&2; fail "dpkg -i failed"; }
    chroot "$layers/root" dpkg-query -W -f="\${Status}" walknet | grep -q "install ok installed" || fail "dpkg does not list walknet as installed"
    echo "deb_test: dpkg -i installed it: $(chroot "$layers/root" dpkg -L walknet | grep -c "^/usr/bin/") programs in /usr/bin"
    chroot "$layers/root" bash "$work/deb_test.sh" --walk /usr/bin /usr/share/walknet "$work"
    chroot "$layers/root" dpkg -r walknet >"$work/dpkg-r.txt" 2>&1 || { cat "$work/dpkg-r.txt" >&2; fail "dpkg -r failed"; }
    [ ! -e "$layers/root/usr/bin/sim_kinematic" ] || fail "dpkg -r left /usr/bin/sim_kinematic behind"
    echo "deb_test: dpkg -r removed it"
  ' deb_test "$work" "$deb"
else
  echo "deb_test: not root (or no overlay): the dependencies checked here, then dpkg -x instead of dpkg -i"
  # What dpkg -i would check: every dependency (the first of alternatives) is an installed
  # package or provided by one (libspdlog1.10 provides libspdlog1.10-fmt9).
  installed="$(dpkg-query -W -f='${db:Status-Abbrev}|${Package}, ${Provides}\n' | sed -n 's/^ii *|//p' |
               tr ',' '\n' | sed 's/(.*//; s/ //g')"
  while read -r dep; do
    name="${dep%% *}"
    grep -qxF "$name" <<<"$installed" || fail "dependency $name is neither installed nor provided by an installed package"
  done < <(tr ',' '\n' <<<"$depends" | sed 's/|.*//; s/^ *//')
  dpkg -x "$deb" "$work/root"
  walk_installed "$work/root/usr/bin" "$work/root/usr/share/walknet"
fi
# Passed: the folder (the package, its staging tree, the unpacked tree, the logs) is kept
# only when a check fails, to look into.
rm -rf "$work"
