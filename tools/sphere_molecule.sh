#!/usr/bin/env bash
# A LAMMPS molecule template of a solid sphere on a simple-cubic lattice, for fix deposit ... mol,
# fix pour ... mol or create_atoms ... mol with pair_style mps/elastoplastic bodies molecule.
#   tools/sphere_molecule.sh DIAMETER SPACING [TYPE] > sphere.mol
# The sites lie at the lattice points within DIAMETER/2 of the centre (the origin), the lattice
# placed so that the sphere is symmetric: with an even number of spacings across, on half-integer
# multiples of SPACING, else on integer ones (as create_atoms fills a sphere region centred on a
# cell centre, or on a lattice point). All sites get TYPE (default 1; fix deposit adds its type
# argument as an offset). Masses are left to the per-type 'mass' of the deck (m = rho l0^3).
set -euo pipefail
if [[ $# -lt 2 || $# -gt 3 ]]; then
  echo "usage: $0 DIAMETER SPACING [TYPE]" >&2
  exit 2
fi
awk -v D="$1" -v l0="$2" -v type="${3:-1}" 'BEGIN {
  if (!(D > 0) || !(l0 > 0) || D < l0) {
    print "sphere_molecule.sh: ERROR: need DIAMETER >= SPACING > 0, got " D " and " l0 > "/dev/stderr"
    exit 2
  }
  across = D / l0
  n = int(across + 0.5)
  shift = (n % 2 == 0) ? 0.5 : 0.0
  R2 = (0.5 * across) ^ 2 * (1 + 1e-9)
  m = int(0.5 * across) + 1
  count = 0
  for (i = -m; i <= m; i++)
    for (j = -m; j <= m; j++)
      for (k = -m; k <= m; k++) {
        x = i + shift; y = j + shift; z = k + shift
        if (x * x + y * y + z * z <= R2) {
          count++
          X[count] = x * l0; Y[count] = y * l0; Z[count] = z * l0
        }
      }
  printf "# sphere of diameter %.6g on a simple-cubic lattice of spacing %.6g (%d sites; tools/sphere_molecule.sh)\n\n", D, l0, count
  printf "%d atoms\n\nCoords\n\n", count
  for (c = 1; c <= count; c++) printf "%d %.10g %.10g %.10g\n", c, X[c], Y[c], Z[c]
  printf "\nTypes\n\n"
  for (c = 1; c <= count; c++) printf "%d %d\n", c, type
}'
