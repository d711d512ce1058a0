#!/usr/bin/env bash
# Runs a command as it would run on a CPU without the optional instruction paths that
# the libraries mixsim uses pick at run time (docs/reliability.md, "Reproducibility"):
#   - glibc (libm's exp, log, pow, sin, cos, atan2, ...): its FMA/AVX2 variants are
#     chosen through cpu features that GLIBC_TUNABLES can mask;
#   - Mesa's llvmpipe: it JIT-compiles the shaders for the CPU's vector extensions;
#     GALLIUM_OVERRIDE_CPU_CAPS=sse4.1 makes it generate SSE4.1 code.
# Measured: with both, the same build writes the same bytes as under qemu-x86_64 -cpu
# Nehalem-v2 (a CPU without AVX), for trajectories and frames alike.
# Usage: scripts/generic-cpu.sh COMMAND [ARGS...]
set -euo pipefail
export GLIBC_TUNABLES=glibc.cpu.hwcaps=-AVX512F,-AVX2,-AVX,-FMA,-FMA4
export GALLIUM_OVERRIDE_CPU_CAPS=sse4.1
exec "$@"
