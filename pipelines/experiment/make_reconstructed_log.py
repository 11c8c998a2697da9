#!/usr/bin/env python3
"""Writes boek2008_10ulmin_reconstructed.csv: a pressure log RECONSTRUCTED from
the rates quoted in docs/MODEL.md section 2 for the 10 uL/min experiment of Boek et al.
(2008). It is not a measurement. Usage:

    python3 pipelines/experiment/make_reconstructed_log.py [OUT.csv] [--dp0 PSI]

Model (psi against hours, constant flow rate 10 uL/min):
  * dP0 = 0.5 psi at t = 0 (assumed; see README.md);
  * 0 - 6 h: rises at 1.15 psi/h (quoted);
  * 6 - 8.5 h: the rate grows smoothly (smoothstep) from 1.15 to 12.25 psi/h (assumed shape);
  * 8.5 - 9.5 h: rises at 12.25 psi/h (quoted);
  * 9.5 - 10 h: falls smoothly to 12 psi (quoted "falls sharply"; the depth is assumed);
  * 10 - 10.5 h: rises again at 1.15 psi/h (assumed).
Samples every 0.1 h.
"""
import sys

RATE_EARLY = 1.15   # psi/h, quoted, first 6 h
RATE_LATE = 12.25   # psi/h, quoted, after 8.5 h
AFTER_FALL = 12.0   # psi at 10 h, assumed
Q_UL_MIN = 10.0


def antiderivative_smoothstep(u):
    return u ** 3 - u ** 4 / 2.0  # integral of 3u^2 - 2u^3 from 0 to u


def pressure(t, dp0):
    p6 = dp0 + RATE_EARLY * 6.0
    if t <= 6.0:
        return dp0 + RATE_EARLY * t
    ramp = 2.5
    if t <= 8.5:
        u = (t - 6.0) / ramp
        return p6 + RATE_EARLY * (t - 6.0) + (RATE_LATE - RATE_EARLY) * ramp * antiderivative_smoothstep(u)
    p85 = p6 + RATE_EARLY * ramp + (RATE_LATE - RATE_EARLY) * ramp * 0.5
    if t <= 9.5:
        return p85 + RATE_LATE * (t - 8.5)
    peak = p85 + RATE_LATE
    if t <= 10.0:
        u = (t - 9.5) / 0.5
        return peak - (peak - AFTER_FALL) * (3 * u * u - 2 * u ** 3)
    return AFTER_FALL + RATE_EARLY * (t - 10.0)


def main():
    args = sys.argv[1:]
    dp0 = 0.5
    if "--dp0" in args:
        i = args.index("--dp0")
        dp0 = float(args[i + 1])
        del args[i:i + 2]
    out = args[0] if args else "pipelines/experiment/boek2008_10ulmin_reconstructed.csv"
    lines = [
        "# RECONSTRUCTED, NOT MEASURED: a pressure log rebuilt from the rates quoted for the 10 uL/min",
        "# experiment of Boek, Ladva, Crawshaw & Padding, Energy & Fuels 2008 (docs/MODEL.md section 2):",
        "# +1.15 psi/h for the first 6 h, +12.25 psi/h after 8.5 h, a sharp fall near 9.5-10 h.",
        "# Assumed, not quoted: dP0 = %g psi at t = 0 (clean 50 x 500 um slot, 100 mm, eta = 1e-3 Pa s:" % dp0,
        "# 12 eta L Q / (w h^3) / (1 - 0.63 h/w) = 0.50 psi), the smooth rate change over 6-8.5 h, the fall",
        "# to %g psi by 10 h, the slow rise after it, the sampling every 0.1 h." % AFTER_FALL,
        "# written by pipelines/experiment/make_reconstructed_log.py",
        "# time_h: hours; dp_psi: pressure drop, psi; q_ul_min: flow rate, uL/min",
        "time_h,dp_psi,q_ul_min",
    ]
    for i in range(0, 106):
        t = i / 10.0
        lines.append("%.1f,%.4f,%g" % (t, pressure(t, dp0), Q_UL_MIN))
    with open(out, "w") as f:
        f.write("\n".join(lines) + "\n")


if __name__ == "__main__":
    main()
