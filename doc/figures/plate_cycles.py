#!/usr/bin/env python3
"""Period, amplitude and energy of the oscillating plate from its tip.dat (columns t, tip_y,
etotal, written by examples/elastic/in.plate): each full period is the time between a zero
crossing of tip_y and the next-but-one (linear interpolation between samples), so the record
gives 2 periods per cycle. Also the half-cycle peaks and the largest relative deviation of the
total energy from its first value.   usage: plate_cycles.py tip.dat"""
import sys

t, y, E = [], [], []
for line in open(sys.argv[1]):
    if line.startswith('#') or not line.split():
        continue
    a = line.split()
    t.append(float(a[0])); y.append(float(a[1])); E.append(float(a[2]))

zc = []
for k in range(len(y) - 1):
    if (y[k] < 0 <= y[k + 1]) or (y[k] > 0 >= y[k + 1]):
        if y[k + 1] != y[k]:
            z = t[k] - y[k] * (t[k + 1] - t[k]) / (y[k + 1] - y[k])
            if z > 1e-9:            # the release at y = 0, t = 0 is not a crossing
                zc.append(z)
periods = [zc[k + 2] - zc[k] for k in range(len(zc) - 2)]
peaks = [max(abs(y[k]) for k in range(len(t)) if a < t[k] < b) for a, b in zip(zc[:-1], zc[1:])]
first = max(abs(y[k]) for k in range(len(t)) if t[k] < zc[0])
mean = sum(periods) / len(periods)
print("samples %d, t_end %.5f s, zero crossings %d" % (len(t), t[-1], len(zc)))
print("full periods: " + " ".join("%.5f" % p for p in periods))
print("mean period %.5f s (min %.5f, max %.5f, %d values)" % (mean, min(periods), max(periods), len(periods)))
print("peaks |tip_y|: first %.5f m, half cycles " % first + " ".join("%.5f" % p for p in peaks))
print("energy: E0 %.10g J, max |E-E0|/E0 %.3e, final (E-E0)/E0 %.3e"
      % (E[0], max(abs(e - E[0]) for e in E) / E[0], (E[-1] - E[0]) / E[0]))
