#!/usr/bin/env bash
# The developer entry point. Each command installs the Debian packages it needs first.
#   dev.sh study   build twip-sim and run the default study (writes out/)
#   dev.sh test    build everything and run the whole test suite through ctest: the host
#                  tree, then the cross trees (board image, QEMU images, target test
#                  images) and ctest --preset qemu (labels target and pil, under QEMU)
#                  and the fuzz tree (ctest --preset fuzz: every corpus and crash
#                  reproducer replayed, each fuzz target run 10 s, under ASan + UBSan)
#   dev.sh asan    the test suite under AddressSanitizer + UndefinedBehaviorSanitizer
#   dev.sh fuzz [SECONDS]  every libFuzzer target for SECONDS each (default 60): new
#                  coverage merged into tests/fuzz/corpus/, crashes into tests/fuzz/crashes/
#   dev.sh bench   build and run the benchmarks (figures quoted in README.md)
#   dev.sh board [ROBOT.toml]  the board image for a robot file (default robots/wip-bot.toml,
#                  the checked-in header): twip-robot-header writes its header, the image is
#                  built with it in build/stm32f4-<robot> (build/stm32f4 for the default)
set -euo pipefail
root="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
cd "$root"
jobs="$(nproc 2>/dev/null || echo 2)"

configure_build() {   # $1 = preset
  cmake --preset "$1" >/dev/null
  cmake --build --preset "$1" -j "$jobs"
}

case "${1:-}" in
  study)
    "$root/toolchain/install-deps.sh" host
    configure_build host
    shift
    "$root/build/host/sim_host/cli/twip-sim" "$@"
    ;;
  test)
    "$root/toolchain/install-deps.sh" host
    configure_build host
    ctest --preset host -j "$jobs"
    "$root/toolchain/install-deps.sh" fuzz
    fuzz_start=$(date +%s)
    configure_build fuzz
    ctest --preset fuzz -j "$jobs"
    echo "dev.sh: fuzz build + corpus replay + fuzz runs took $(( $(date +%s) - fuzz_start )) s"
    "$root/toolchain/install-deps.sh" cross
    cross_start=$(date +%s)
    configure_build stm32f4
    # Every target of the qemu tree (PIL image, target test images), not only the preset's.
    cmake --preset qemu >/dev/null
    cmake --build "$root/build/qemu" -j "$jobs"
    ctest --preset qemu -j "$jobs"
    echo "dev.sh: cross build + QEMU tests took $(( $(date +%s) - cross_start )) s"
    ;;
  asan)
    "$root/toolchain/install-deps.sh" host
    configure_build host-asan
    ctest --preset host-asan -j "$jobs"
    ;;
  fuzz)
    "$root/toolchain/install-deps.sh" host
    "$root/toolchain/install-deps.sh" fuzz
    configure_build fuzz
    "$root/tests/fuzz/fuzz_all.sh" "${2:-60}"
    ;;
  bench)
    "$root/toolchain/install-deps.sh" host
    configure_build host
    for b in "$root"/build/host/tests/bench/bench_*; do
      [ -x "$b" ] && "$b" --benchmark_min_time=0.5
    done
    ;;
  board)
    robot="${2:-robots/wip-bot.toml}"
    [ -f "$robot" ] || { echo "dev.sh board: $robot: no such robot file" >&2; exit 2; }
    "$root/toolchain/install-deps.sh" cross
    if [ "$(realpath "$robot")" = "$root/robots/wip-bot.toml" ]; then
      configure_build stm32f4   # the checked-in firmware/config/generated/wip_bot.hpp (a test keeps it current)
      echo "dev.sh: board image for $robot in build/stm32f4/platform/stm32f4/"
    else
      "$root/toolchain/install-deps.sh" host
      cmake --preset host >/dev/null
      cmake --build --preset host -j "$jobs" --target twip-robot-header
      name="$(basename "$robot" .toml)"
      mkdir -p "$root/build/robots"
      header="$root/build/robots/$name.hpp"
      "$root/build/host/sim_host/tools/robot_header/twip-robot-header" "$robot" --out "$header"
      cmake --preset stm32f4 -B "$root/build/stm32f4-$name" -DTWIP_ROBOT_HEADER="$header" >/dev/null
      cmake --build "$root/build/stm32f4-$name" -j "$jobs"
      echo "dev.sh: board image for $robot in build/stm32f4-$name/platform/stm32f4/"
    fi
    ;;
  *)
    echo "usage: toolchain/dev.sh study|test|asan|fuzz [SECONDS]|bench|board [ROBOT.toml]" >&2
    exit 2
    ;;
esac
