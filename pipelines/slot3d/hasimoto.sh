#!/usr/bin/env bash
# The finite-size correction of a sphere's self-diffusion in 3-D SRD: one
# sphere in periodic cubic boxes of side L (default 10, 14 and 20 a0) has
#   D(L) = D_inf - xi kT / (6 pi eta L),  xi = 2.837 (Hasimoto 1959, the
# simple cubic array), eta = rho nu with the analytic nu of 3-D SRD. This
# measures D(L) from the VACF (clogsim measure vacf, d = 3), fits
# D = D_inf - b / L, and compares b with xi kT / (6 pi eta): the check passes
# when they agree within 10 %.
#
# It is a long measurement: a single sphere's D from a trajectory of T t0 has
# a relative error near sqrt(2 t_int / T) (measured: +-8 % at 20,000 steps of
# 0.1 t0 in L = 10), and the slope needs each D to ~1 %, i.e. ~1e6 steps per
# box: hours on this kind of machine (L = 20 holds 40,000 particles). Each
# box runs on one thread, two boxes at a time.
#
# Caveat (not yet run to a result): the VACF is integrated to --lags steps
# (default 50 t0) in every box, but the hydrodynamic tail of a periodic box
# lasts up to ~L^2/nu (200 t0 at L = 10, 800 t0 at L = 20), and the part of
# it beyond 50 t0 (~0.002 a0^2/t0 here) is as large as the correction
# between L = 10 and 20 (~0.003). Truncated alike in every box, it flattens
# the fitted slope. Longer lags cost noise (the error of D grows with the
# window), so a trustworthy check wants the long-time MSD slope or far
# longer runs than the default.
set -euo pipefail
shopt -s inherit_errexit

usage() {
  cat <<'USAGE'
Usage: pipelines/slot3d/hasimoto.sh [--steps N] [--sides "10 14 20"] [--out DIR]

  --steps N      sampled collision steps per box (default 1000000)
  --sides LIST   box sides L, a0 (default "10 14 20"; each above 9: the pair cut-off)
  --lags K       VACF lags integrated, collision steps (default 500: 50 t0)
  --out DIR      where the VACF tables go (default out/hasimoto)
  -h, --help     this text
Environment: CLOGSIM (default <repo>/build/clogsim).
USAGE
}

here=$(cd "$(dirname "$0")/../.." && pwd)
clogsim=${CLOGSIM:-$here/build/clogsim}
steps=1000000 sides="10 14 20" lags=500 out=out/hasimoto
while [ $# -gt 0 ]; do
  case $1 in
    --steps) steps=$2; shift 2 ;;
    --sides) sides=$2; shift 2 ;;
    --lags) lags=$2; shift 2 ;;
    --out) out=$2; shift 2 ;;
    -h|--help) usage; exit 0 ;;
    *) echo "hasimoto.sh: unknown argument '$1'" >&2; usage >&2; exit 2 ;;
  esac
done
[ -x "$clogsim" ] || { echo "hasimoto.sh: no clogsim binary at $clogsim (build it, or set CLOGSIM)" >&2; exit 2; }
mkdir -p "$out"

run_box() {  # one sphere, periodic cube of side $1, M = 5, alpha 90, sigma 3
  OMP_NUM_THREADS=1 "$clogsim" measure vacf --set box.lx="$1" --set box.ly="$1" --set box.lz="$1" \
    --set box.x_boundary='"periodic"' --set box.z_boundary='"periodic"' --set colloids.count=1 \
    --warmup 2000 --steps "$steps" --lags "$lags" > "$out/vacf_L$1.csv"
}
pids=()
for L in $sides; do
  run_box "$L" &
  pids+=($!)
  if [ ${#pids[@]} -ge 2 ]; then wait "${pids[0]}"; pids=("${pids[@]:1}"); fi
done
for p in "${pids[@]}"; do wait "$p"; done

python3 - "$out" $sides <<'PY'
import math, re, sys
out, sides = sys.argv[1], [int(s) for s in sys.argv[2:]]
D = []
for L in sides:
    text = open(f"{out}/vacf_L{L}.csv").read()
    D.append(float(re.search(r"# D = ([0-9.eE+-]+)", text).group(1)))
# 3-D SRD viscosity at M = 5, alpha = 90 deg, dt = 0.1 (kT = m = a0 = 1), random shift.
M, a, h = 5.0, math.pi / 2, 0.1
f = M - 1 + math.exp(-M)
nu = h / 2 * (5 * M / (f * (2 - math.cos(a) - math.cos(2 * a))) - 1) + (1 / (18 * h)) * f / M * (1 - math.cos(a))
eta = M * nu
b_theory = 2.837 / (6 * math.pi * eta)
n = len(sides)
x = [1.0 / L for L in sides]
mx, my = sum(x) / n, sum(D) / n
slope = sum((xi - mx) * (di - my) for xi, di in zip(x, D)) / sum((xi - mx) ** 2 for xi in x)
b_fit, d_inf = -slope, my - slope * mx
print("# one sphere (sigma 3, M = 5, alpha 90) in periodic cubes; D from the VACF, a0^2/t0")
print("L,D,D_fit")
for L, d in zip(sides, D):
    print(f"{L},{d:.6g},{d_inf - b_fit / L:.6g}")
print(f"# fit D = D_inf - b/L: D_inf = {d_inf:.5g}, b = {b_fit:.5g}; Hasimoto 2.837 kT/(6 pi eta) = {b_theory:.5g} "
      f"(eta = {eta:.5g}); ratio {b_fit / b_theory:.3f}")
ok = abs(b_fit / b_theory - 1) <= 0.10
print("hasimoto: PASS (b within 10 % of Hasimoto's)" if ok else "hasimoto: FAIL (b not within 10 % of Hasimoto's)")
sys.exit(0 if ok else 1)
PY
