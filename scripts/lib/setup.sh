# Shared by ./scripts/walk and ./scripts/test: install what is missing, then configure and
# build. Sourced, not run. Quiet when everything is present.

WALKNET_ROOT="$(cd "$(dirname "${BASH_SOURCE[0]}")/../.." && pwd)"
WALKNET_BUILD="${WALKNET_BUILD:-$WALKNET_ROOT/build}"
# The libFuzzer build (clang, sanitizers; fuzz/, docs/fuzzing.md), used by ./scripts/test.
WALKNET_FUZZ_BUILD="${WALKNET_FUZZ_BUILD:-$WALKNET_ROOT/build-fuzz}"

# Debian packages that configure and build every program (GoogleTest and Google Benchmark
# too: the configure step finds them). ./scripts/walk installs only these.
WALKNET_BUILD_PACKAGES=(
  build-essential cmake pkg-config git
  liblcm-dev liblcm-bin libglib2.0-dev
  libsodium-dev libeigen3-dev libyaml-cpp-dev libcli11-dev libspdlog-dev libfmt-dev nlohmann-json3-dev
  libgtest-dev libgmock-dev libbenchmark-dev
  libwebsocketpp-dev libasio-dev nodejs
  libmujoco-dev
)
# npm installs three.js for walknet_view's page and the tests' browser driver and protocol
# clients (from the committed package-lock.json files). Asked for only without an npm: a
# Node.js from another source that ships its own npm conflicts with Debian's package.
command -v npm >/dev/null 2>&1 || WALKNET_BUILD_PACKAGES+=(npm)
# And what the tests, the fuzz stage and lcm-spy need besides: the Java types jar and its
# decoding test, the CAN VM, network namespaces, ssh, clang with libFuzzer.
WALKNET_PACKAGES=(
  "${WALKNET_BUILD_PACKAGES[@]}"
  liblcm-java default-jdk-headless default-jre libjchart2d-java
  can-utils user-mode-linux busybox-static iproute2 nftables jq openssh-client openssh-server
  clang libclang-rt-14-dev
  chromium
)
# Set once walknet_install_packages has installed something: the next build configures again,
# so that what the configure step found missing before (the JDK) is found now.
WALKNET_PACKAGES_ADDED=0

walknet_log() { printf '[walknet] %s\n' "$*" >&2; }

# walknet_install_packages [PACKAGE...]: the missing ones of these (default: WALKNET_PACKAGES).
walknet_install_packages() {
  [ $# -gt 0 ] || set -- "${WALKNET_PACKAGES[@]}"
  local missing=()
  local pkg
  for pkg in "$@"; do
    dpkg-query -W -f='${Status}' "$pkg" 2>/dev/null | grep -q "install ok installed" || missing+=("$pkg")
  done
  [ ${#missing[@]} -eq 0 ] && return 0
  walknet_log "installing missing Debian packages: ${missing[*]}"
  local sudo=""
  if [ "$(id -u)" -ne 0 ]; then
    if command -v sudo >/dev/null 2>&1; then sudo="sudo"; else
      walknet_log "not root and no sudo: install these packages, then run again: ${missing[*]}"
      return 1
    fi
  fi
  if ! $sudo env DEBIAN_FRONTEND=noninteractive apt-get install -y -qq "${missing[@]}" >/tmp/walknet-apt.log 2>&1; then
    # A fresh machine often has no package lists yet.
    $sudo apt-get update -qq >>/tmp/walknet-apt.log 2>&1 || true
    if ! $sudo env DEBIAN_FRONTEND=noninteractive apt-get install -y -qq "${missing[@]}" >>/tmp/walknet-apt.log 2>&1; then
      walknet_log "apt-get could not install: ${missing[*]} (log: /tmp/walknet-apt.log)"
      return 1
    fi
  fi
  WALKNET_PACKAGES_ADDED=1
}

# walknet_build [TARGET...]: configures if needed and builds these targets (default: all).
walknet_build() {
  local jobs
  jobs="$(nproc 2>/dev/null || echo 2)"
  # A new build directory: -g1, line tables and functions (a backtrace names file and line)
  # without the local variables' debug information, which costs a third of the compile
  # time; the code is the same as with -g. Configure a build directory of your own for a
  # debugger's -g. An existing one is configured again as it is.
  local configure="$WALKNET_PACKAGES_ADDED" new_build_options=()
  if [ ! -f "$WALKNET_BUILD/CMakeCache.txt" ]; then
    configure=1
    new_build_options=(-DCMAKE_BUILD_TYPE=RelWithDebInfo "-DCMAKE_CXX_FLAGS_RELWITHDEBINFO=-O2 -g1 -DNDEBUG")
  fi
  if [ "$configure" -eq 1 ]; then
    walknet_log "configuring in $WALKNET_BUILD"
    cmake -S "$WALKNET_ROOT" -B "$WALKNET_BUILD" "${new_build_options[@]}" >"$WALKNET_BUILD.configure.log" 2>&1 || {
      cat "$WALKNET_BUILD.configure.log" >&2
      walknet_log "cmake configure failed (log above)"
      return 1
    }
  fi
  local targets=()
  [ $# -eq 0 ] || targets=(--target "$@")
  walknet_log "building ${*:-everything} ($jobs jobs)"
  local rc=0
  cmake --build "$WALKNET_BUILD" -j "$jobs" "${targets[@]}" >"$WALKNET_BUILD.build.log" 2>&1 || rc=$?
  grep -E "error|warning" "$WALKNET_BUILD.build.log" >&2 || true
  if [ "$rc" -ne 0 ]; then
    tail -n 20 "$WALKNET_BUILD.build.log" >&2
    walknet_log "build failed (log: $WALKNET_BUILD.build.log)"
    return 1
  fi
}

# The fuzz harnesses only (target walknet_fuzzers): clang with libFuzzer, ASan and UBSan on
# the libraries they link; the rest of the tree is not built there.
walknet_build_fuzz() {
  local jobs
  jobs="$(nproc 2>/dev/null || echo 2)"
  if [ ! -f "$WALKNET_FUZZ_BUILD/CMakeCache.txt" ]; then
    walknet_log "configuring the fuzz harnesses (clang) in $WALKNET_FUZZ_BUILD"
    cmake -S "$WALKNET_ROOT" -B "$WALKNET_FUZZ_BUILD" -DCMAKE_BUILD_TYPE=RelWithDebInfo -DCMAKE_CXX_COMPILER=clang++ \
      -DWALKNET_FUZZ=ON -DWALKNET_BUILD_TESTS=OFF -DWALKNET_BUILD_BENCHMARKS=OFF \
      >"$WALKNET_FUZZ_BUILD.configure.log" 2>&1 || {
      cat "$WALKNET_FUZZ_BUILD.configure.log" >&2
      walknet_log "cmake configure of the fuzz build failed (log above)"
      return 1
    }
  fi
  walknet_log "building the fuzz harnesses ($jobs jobs)"
  local rc=0
  cmake --build "$WALKNET_FUZZ_BUILD" --target walknet_fuzzers -j "$jobs" >"$WALKNET_FUZZ_BUILD.build.log" 2>&1 || rc=$?
  grep -E "error|warning" "$WALKNET_FUZZ_BUILD.build.log" >&2 || true
  if [ "$rc" -ne 0 ]; then
    tail -n 20 "$WALKNET_FUZZ_BUILD.build.log" >&2
    walknet_log "fuzz build failed (log: $WALKNET_FUZZ_BUILD.build.log)"
    return 1
  fi
}
