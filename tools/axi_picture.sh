#!/usr/bin/env bash
# Pictures of an axisymmetric run from a LAMMPS custom dump (x = r, y along the axis): the
# section mirrored about the axis, and with --revolve a cut-away view of the solid of revolution
# (three quarters of a turn, drawn far to near so that nearer rings hide farther ones).
# Usage: tools/axi_picture.sh DUMP [OUT.png] [--column NAME] [--revolve] [--range LO:HI]
#   DUMP     a text dump with columns x and y (the last frame is drawn), e.g. from
#            dump 1 all custom 1000 section.*.txt id type x y c_strain[4]
#   --column the dump column that colours the particles (default: the last one)
#   --range  the colour range (default: that of the column)
# Needs gnuplot (pngcairo) and awk.
set -euo pipefail
dump='' out='' column='' revolve=no range=''
while [ $# -gt 0 ]; do
  case $1 in
    --column) column=$2; shift 2 ;;
    --revolve) revolve=yes; shift ;;
    --range) range=$2; shift 2 ;;
    -h|--help) sed -n '2,/^set -euo/p' "$0" | sed '$d; s/^# \{0,1\}//'; exit 0 ;;
    -*) echo "axi_picture: unknown option $1" >&2; exit 2 ;;
    *) if [ -z "$dump" ]; then dump=$1; else out=$1; fi; shift ;;
  esac
done
[ -f "$dump" ] || { echo "axi_picture: no dump file '$dump'" >&2; exit 2; }
command -v gnuplot > /dev/null || { echo "axi_picture: needs gnuplot" >&2; exit 2; }
out=${out:-${dump%.*}.png}
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT

# the last frame's atoms as "r z value", and the name of the value
awk -v want="$column" -v data="$tmp/section.dat" -v label="$tmp/label" '
  /^ITEM: TIMESTEP/ { frame++; n = 0; next }
  /^ITEM: ATOMS/ {
    for (k = 3; k <= NF; k++) col[$k] = k - 2
    if (!("x" in col) || !("y" in col)) { print "axi_picture: the dump has no x and y columns" > "/dev/stderr"; exit 2 }
    c = (want == "") ? NF - 2 : col[want]
    if (!c) { print "axi_picture: the dump has no column " want > "/dev/stderr"; exit 2 }
    name = $(c + 2); atoms = 1; next
  }
  /^ITEM:/ { atoms = 0; next }
  atoms { n++; r[n] = $col["x"]; z[n] = $col["y"]; v[n] = $c }
  END {
    if (n == 0) { print "axi_picture: no atoms in the last frame" > "/dev/stderr"; exit 2 }
    for (i = 1; i <= n; i++) print r[i], z[i], v[i] > data
    print name > label
  }' "$dump"
name=$(cat "$tmp/label")
cb=${range:+set cbrange [$range]}

# the spacing, from the innermost particle (the first ring of a lattice started at l0/2)
spacing=$(awk 'NR == 1 || $1 < m { m = $1 } END { print 2 * m }' "$tmp/section.dat")
rmax=$(awk 'NR == 1 || $1 > m { m = $1 } END { print m }' "$tmp/section.dat")
if [ $revolve = no ]; then
  # a point of size 1 is about 8 pixels across: the points touch at their spacing
  ps=$(awk -v s="$spacing" -v r="$rmax" 'BEGIN { print 0.9 * 1000 * s / (2.2 * r) / 8 }')
  gnuplot <<EOF
set terminal pngcairo size 1200,800 font "Sans,11"
set output '$out'
set size ratio -1
set palette defined (0 "blue", 0.5 "yellow", 1 "red")
$cb
set cblabel "$name" noenhanced
set xlabel "r (mirrored about the axis)"
set ylabel "z"
set title "section mirrored about the axis: $(basename "$dump")" noenhanced
unset key
plot '$tmp/section.dat' using 1:2:3 with points pt 7 ps $ps lc palette z, \
     '' using (-\$1):2:3 with points pt 7 ps $ps lc palette z
EOF
else
  # three quarters of the revolution (the quarter towards the viewer cut away), each ring as
  # points a spacing apart, drawn far to near: ordered by their distance along the direction
  # towards the eye of set view 60, 30, (sin 60 sin 30, -sin 60 cos 30, cos 60)
  awk -v s="$spacing" 'BEGIN { pi = atan2(0, -1); cz = cos(pi / 6); sz = sin(pi / 6)
                               cx = cos(pi / 3); sx = sin(pi / 3) }
    { r = $1; z = $2; v = $3; steps = int(1.5 * pi * r / s) + 1
      for (k = 0; k <= steps; k++) {
        t = 1.5 * pi * k / steps; X = r * cos(t); Y = r * sin(t)
        print (X * sz - Y * cz) * sx + z * cx, X, Y, z, v } }' "$tmp/section.dat" |
    sort -g -k1,1 > "$tmp/revolved.dat"
  gnuplot <<EOF
set terminal pngcairo size 1200,900 font "Sans,11"
set output '$out'
set view 60, 30, 1, 1
set view equal xyz
set palette defined (0 "blue", 0.5 "yellow", 1 "red")
$cb
set cblabel "$name" noenhanced
unset border; unset tics; unset key; set cbtics
set title "revolved (three quarters of a turn): $(basename "$dump")" noenhanced
splot '$tmp/revolved.dat' using 2:3:4:5 with points pt 7 ps 0.6 lc palette z
EOF
fi
echo "axi_picture: wrote $out"
