#!/usr/bin/env bash
# Stability matrix of pair mps/elastoplastic on the impact deck in.impact: time step (a fraction
# of the "stable dt estimate" the style prints) x impact speed x Poisson ratio x formulation x
# plasticity x dimension. Each cell is classified as
#   clean    ran to the end: no NaN, no lost atom, ke + pe never above its start by more than
#            5 % of the initial kinetic energy, no pair of particles of different bodies
#            (interpenetration) or of the same body (collapse) closer than 0.3 l0. A cell whose
#            balance ke + pe + plastic work (fix mps/plastic's scalar) rose above the same bound
#            is marked "wp!" (an accounting check that does not change the outcome)
#   ERROR    lmp stopped with an ERROR line (its first words are shown; "[no step]" / "[no
#            atom]" mark a message that does not name the step / the atom ID)
#   GARBAGE  a check failed with no ERROR (the deck's fix halt stopped the run at the check):
#            the failed checks and the step are shown; the cell is then re-run as a plain run
#            (-var halt no: no checks), and what the style and LAMMPS do on their own (an
#            ERROR later, or the end of the run) is recorded
# The estimate is read from the log of a run-0 set-up of each (dimension, formulation, material,
# speed): the smallest printed, l0 / (c + v) with the fastest particle.
# Writes out/cells.tsv (one line per cell, with metrics), out/logs/ and results.md (the
# tables); with a subset (any of the variables below set) results.md goes to out/ instead.
#
# Usage: bench/stability/run.sh [--lmp PATH] [--plugin PATH]   (plugin default: build/mpsplugin.so)
# Environment (space-separated lists; defaults = the full matrix):
#   DIMS="2 3" FORMS="tensor pairwise" PLASTIC="off on" MATS="nu00 nu30 nu45"
#   SPEEDS="100 600 1500" DTFS="0.1 0.5 0.8 1.0 1.2" STEPS="fixed adaptive" (fixed: dt = dtf
#   times the setup estimate; adaptive: fix mps/dt keeps dt at dtf times the current estimate)
#   NICE=10 (niceness of the runs), RERUN=first (re-run as a plain run, no checks, the GARBAGE
#   cell of smallest dtf of each dim/form/plastic/nu/v; all: every GARBAGE cell; no),
#   PLAIN_TIMEOUT=20 (seconds: a plain run still going then is stopped and reported as running),
#   RESUME=no (yes: keep the rows already in out/cells.tsv, run the missing cells only)
set -uo pipefail

HERE=$(cd "$(dirname "${BASH_SOURCE[0]}")" && pwd)
ROOT=$(cd "$HERE/../.." && pwd)
# lmp: --lmp, else $LMP, else $LAMMPS_BINARY_DIR/lmp, else the build's LAMMPS_EXECUTABLE, else PATH
LMP_BIN=${LMP:-}
[ -z "$LMP_BIN" ] && [ -n "${LAMMPS_BINARY_DIR:-}" ] && LMP_BIN=$LAMMPS_BINARY_DIR/lmp
[ -z "$LMP_BIN" ] && [ -f "$ROOT/build/CMakeCache.txt" ] &&
  LMP_BIN=$(sed -n 's/^LAMMPS_EXECUTABLE:FILEPATH=//p' "$ROOT/build/CMakeCache.txt")
[ -z "$LMP_BIN" ] && LMP_BIN=$(command -v lmp || true)
PLUGIN=${MPS_PLUGIN:-$ROOT/build/mpsplugin.so}
while [ $# -gt 0 ]; do
  case $1 in
    --lmp) LMP_BIN=$2; shift 2 ;;
    --plugin) PLUGIN=$2; shift 2 ;;
    *) sed -n '2,/^set -uo/p' "$0" | sed '$d'; exit 2 ;;
  esac
done
[ -x "$LMP_BIN" ] || { echo "run.sh: no lmp at $LMP_BIN (--lmp PATH)" >&2; exit 2; }
[ -f "$PLUGIN" ] || { echo "run.sh: no plugin at $PLUGIN (--plugin PATH)" >&2; exit 2; }

subset=no
for v in DIMS FORMS PLASTIC MATS SPEEDS DTFS STEPS; do [ -n "${!v:-}" ] && subset=yes; done
DIMS=${DIMS:-2 3}
FORMS=${FORMS:-tensor pairwise}
PLASTIC=${PLASTIC:-off on}
MATS=${MATS:-nu00 nu30 nu45}
SPEEDS=${SPEEDS:-100 600 1500}
DTFS=${DTFS:-0.1 0.5 0.8 1.0 1.2}
STEPS=${STEPS:-fixed adaptive}
NICE=${NICE:-10}
RERUN=${RERUN:-first}
RESUME=${RESUME:-no}
PLAIN_TIMEOUT=${PLAIN_TIMEOUT:-20}
export OMP_NUM_THREADS=1

OUT=$HERE/out
mkdir -p "$OUT/logs"
TSV=$OUT/cells.tsv
[ "$RESUME" = yes ] && [ -f "$TSV" ] && mv "$TSV" "$TSV.keep"
printf 'step\tdim\tform\tplastic\tmat\tv\tdtf\tdt\toutcome\tdetail\tafter\n' > "$TSV"
cd "$OUT" || exit 2

lmp() { nice -n "$NICE" "$LMP_BIN" -in "$HERE/in.impact" -var src "$HERE" -var plugin "$PLUGIN" "$@" </dev/null; }

# classify LOG SCREEN: prints "outcome<TAB>detail"
classify() {
  local log=$1 screen=$2 err line
  err=$(grep -hE '^ERROR( on proc [0-9]+)?:' "$screen" "$log" 2>/dev/null | head -1)
  if [ -n "$err" ]; then
    line=${err#*: }
    line=${line% (src/*}
    if [[ $line == *"Non-numeric variable value in variable formula"* ]]; then
      # a check variable of the deck read a NaN (ke or pe): the run produced NaN silently
      printf 'GARBAGE\tnan (%s, at step %s)\n' "$line" \
        "$(awk '/^ +Step +Time/{t=1;next} t && $1 ~ /^[0-9]+$/ {s=$1} END{print "after " s}' "$log")"
      return
    fi
    local tags=''
    grep -qiE '(^|[^a-z])step [0-9]+' <<<"$line" || tags+=' [no step]'
    grep -qiE 'atoms? [0-9]+' <<<"$line" || tags+=' [no atom]'
    printf 'ERROR\t%s%s\n' "$(cut -c1-110 <<<"$line")" "$tags"
    return
  fi
  line=$(grep -h '^MPS STABILITY \(CLEAN\|GARBAGE\|PLAIN\)' "$log" | tail -1)
  # NaN or inf anywhere in the thermo output or the final positions is garbage too
  local nan=''
  if awk '/^ +Step +Time/{t=1;next} /^Loop time/{t=0} t' "$log" | grep -qiE '(^|[ -])(nan|inf)([ ]|$)'; then
    nan=' nan-in-thermo'
  fi
  if [ -f final.dump ] && grep -qiE '(^|[ -])(nan|inf)([ ]|$)' final.dump; then nan+=' nan-in-dump'; fi
  if [[ $line == "MPS STABILITY PLAIN"* ]]; then
    printf 'ran\tto the end%s %s\n' "${nan:+ with}$nan" "${line#MPS STABILITY PLAIN }"
  elif [[ $line == "MPS STABILITY CLEAN"* ]] && [ -z "$nan" ]; then
    printf 'clean\t%s\n' "${line#MPS STABILITY CLEAN }"
  elif [ -n "$line" ]; then
    local what=${line#MPS STABILITY }
    what=${what#CLEAN}
    what=${what#GARBAGE}
    printf 'GARBAGE\t%s%s\n' "${nan# }" "$what"
  else
    printf 'GARBAGE\tno result line%s (lmp exit without ERROR)\n' "$nan"
  fi
}

# the printed estimate (the smallest in the log: the one with the fastest particle) from the log
# of a run-0 set-up of the cell's scene at its impact speed
dt_estimate() {
  local tag=$1.$2.$3.v$4
  if ! grep -q 'stable dt estimate' "logs/setup.$tag.log" 2>/dev/null; then
    lmp -var dim "$1" -var form "$2" -var mat "$3" -var v "$4" -var dt_est 0 \
      -log "logs/setup.$tag.log" > "logs/setup.$tag.screen" 2>&1
  fi
  grep -o 'stable dt estimate [0-9.eE+-]*' "logs/setup.$tag.log" | awk '{print $4}' | sort -g | head -1
}

start=$(date +%s)
ncell=0
# phase 1: the cells (RESUME=yes keeps the rows already in out/cells.tsv and runs the others)
if [ "$RESUME" = yes ] && [ -f "$TSV.keep" ]; then cp "$TSV.keep" "$TSV"; fi
for step in $STEPS; do
for dim in $DIMS; do
  for form in $FORMS; do
    for mat in $MATS; do
      for plastic in $PLASTIC; do
        for v in $SPEEDS; do
          dt_est=$(dt_estimate "$dim" "$form" "$mat" "$v")
          if [ -z "$dt_est" ]; then
            echo "run.sh: no 'stable dt estimate' in logs/setup.$dim.$form.$mat.v$v.log" >&2
            exit 1
          fi
          for dtf in $DTFS; do
            cell=$step.$dim.$form.$plastic.$mat.v$v.dt$dtf
            ncell=$((ncell + 1))
            if [ "$RESUME" = yes ] && awk -F'\t' -v k="$step $dim $form $plastic $mat $v $dtf" \
                 '$1" "$2" "$3" "$4" "$5" "$6" "$7 == k {f=1} END{exit !f}' "$TSV"; then
              continue
            fi
            rm -f final.dump
            lmp -var dim "$dim" -var form "$form" -var mat "$mat" -var plastic "$plastic" \
              -var v "$v" -var dtf "$dtf" -var dt_est "$dt_est" -var step "$step" -var dump yes \
              -log "logs/$cell.log" > "logs/$cell.screen" 2>&1
            IFS=$'\t' read -r outcome detail < <(classify "logs/$cell.log" "logs/$cell.screen")
            dt=$(awk -v a="$dtf" -v b="$dt_est" 'BEGIN{printf "%.4g", a*b}')
            printf '%s\t%s\t%s\t%s\t%s\t%s\t%s\t%s\t%s\t%s\t\n' "$step" "$dim" "$form" \
              "$plastic" "$mat" "$v" "$dtf" "$dt" "$outcome" "$detail" >> "$TSV"
            printf '%-40s %-8s %s\n' "$cell" "$outcome" "$(cut -c1-100 <<<"$detail")"
          done
        done
      done
    done
  done
done
done
rm -f final.dump "$TSV.keep"

# phase 2: every GARBAGE cell again as a plain run (no checks): does the style or LAMMPS stop
# it on its own, and how?
# RERUN=first: the GARBAGE cell of smallest dtf of each (dim, form, plastic, mat, v) only
if [ "$RERUN" != no ]; then
  head -1 "$TSV" > "$TSV.new"
  declare -A seen=()
  while IFS=$'\t' read -r step dim form plastic mat v dtf dt outcome detail after; do
    group="$step $dim $form $plastic $mat $v"
    first=no
    if [ "$outcome" = GARBAGE ] && [ -z "${seen[$group]:-}" ]; then first=yes; seen[$group]=1; fi
    if [ "$outcome" = GARBAGE ] && [ -z "$after" ] && { [ "$RERUN" = all ] || [ $first = yes ]; }; then
      cell=$step.$dim.$form.$plastic.$mat.v$v.dt$dtf
      dt_est=$(dt_estimate "$dim" "$form" "$mat" "$v")
      rm -f final.dump
      timeout "$PLAIN_TIMEOUT" nice -n "$NICE" "$LMP_BIN" -in "$HERE/in.impact" -var src "$HERE" \
        -var plugin "$PLUGIN" -var dim "$dim" -var form "$form" -var mat "$mat" \
        -var plastic "$plastic" -var v "$v" -var dtf "$dtf" -var dt_est "$dt_est" -var step "$step" \
        -var halt no \
        -log "logs/$cell.plain.log" > "logs/$cell.plain.screen" 2>&1 </dev/null
      rc=$?
      IFS=$'\t' read -r o2 d2 < <(classify "logs/$cell.plain.log" "logs/$cell.plain.screen")
      if [ "$rc" -eq 124 ]; then
        # NaN positions make every step slow: LAMMPS goes on; stopped here after the timeout
        last=$(awk '/^ +Step +Time/{t=1;next} t && $1 ~ /^[0-9]+$/ {s=$1} END{print s}' \
          "logs/$cell.plain.log")
        nan=''
        awk '/^ +Step +Time/{t=1;next} t' "logs/$cell.plain.log" |
          grep -qiE '(^|[ -])(nan|inf)([ ]|$)' && nan=' with nan in thermo'
        o2=running d2="still running after ${PLAIN_TIMEOUT} s, last thermo step $last$nan, no ERROR"
      fi
      after="$o2: $d2"
      printf '%-40s plain run: %s\n' "$cell" "$(cut -c1-100 <<<"$after")" >&2
    fi
    printf '%s\t%s\t%s\t%s\t%s\t%s\t%s\t%s\t%s\t%s\t%s\n' "$step" "$dim" "$form" "$plastic" \
      "$mat" "$v" "$dtf" "$dt" "$outcome" "$detail" "$after" >> "$TSV.new"
  done < <(tail -n +2 "$TSV")
  mv "$TSV.new" "$TSV"
fi
elapsed=$(( $(date +%s) - start ))

# the tables: one per (dimension, formulation, plasticity), rows nu x v, columns dtf
md=$HERE/results.md
[ "$subset" = yes ] && md=$OUT/results.md
python3 - "$TSV" "$md" "$DTFS" <<'EOF'
import sys, csv, collections, re, os
tsv, md, dtfs = sys.argv[1], sys.argv[2], sys.argv[3].split()
rows = list(csv.DictReader(open(tsv), delimiter='\t'))
NU = {'nu00': '0', 'nu30': '0.3', 'nu45': '0.45'}

def wall(cell):
    # the cell's wall time from its log (the matrix's cost)
    try:
        m = re.search(r'Total wall time: (\d+):(\d+):(\d+)', open(f'logs/{cell}.log').read())
        return int(m[1]) * 3600 + int(m[2]) * 60 + int(m[3]) if m else 0
    except OSError:
        return 0

def num(d, key):
    m = re.search(key + r' (-?[0-9.]+)', d)
    return float(m[1]) if m else None

def what(outcome, d):
    """short text of an outcome and its detail"""
    if outcome == 'ERROR':
        m = re.match(r'Step (\d+): atom (\d+) is inverted', d)
        if m:
            return f'ERROR inverted@{m[1]}'
        if 'degenerate family' in d or 'has no family' in d:
            return 'ERROR family (no step)'
        return 'ERROR ' + ' '.join(d.split()[:3])
    if outcome == 'GARBAGE':
        checks = d.split(' (')[0].strip()
        step = num(d, 'first failed check at step')
        return f'GARBAGE {checks}' + (f'@{step:.0f}' if step is not None else '')
    if outcome == 'ran':
        return 'ran to the end' + (' (NaN)' if 'nan' in d else '')
    if outcome == 'running':
        return 'no ERROR in 20 s' + (' (NaN)' if 'nan' in d else '')
    return outcome

def cell_text(r):
    o, d = r['outcome'], r['detail']
    if o == 'clean':
        b = num(d, 'max balance')
        return 'clean' + (' wp!' if r['plastic'] == 'on' and b is not None and b > 0.05 else '')
    t = what(o, d)
    if o == 'GARBAGE':
        t = '**' + t + '**'
        if r['after']:
            o2, _, d2 = r['after'].partition(': ')
            t += ' &rarr; ' + what(o2, d2)
    return t

def name(r):
    return f"{r['step']}.{r['dim']}.{r['form']}.{r['plastic']}.{r['mat']}.v{r['v']}.dt{r['dtf']}"

def command(r):
    return (f"lmp -in in.impact -var plugin PLUGIN -var dim {r['dim']} -var form {r['form']} "
            f"-var mat {r['mat']} -var plastic {r['plastic']} -var v {r['v']} -var dtf {r['dtf']} "
            f"-var dt_est DT_EST -var step {r['step']}")

low = [r for r in rows if float(r['dtf']) <= 0.8]
lowbad = [r for r in low if r['outcome'] != 'clean']
cost = sum(wall(name(r)) for r in rows)
STEP = {'fixed': 'fixed time step (dtf times the setup estimate)',
        'adaptive': 'adaptive time step (fix mps/dt: dtf times the estimate recomputed every step)'}
out = ['# Stability matrix: measured outcomes\n']
out.append('Written by `bench/stability/run.sh` (deck `bench/stability/in.impact`, materials '
           '`materials.mps`; method and discussion in `doc/stability.md`; every cell with its '
           'metrics in `out/cells.tsv`).\n')
out.append(f'{len(rows)} cells, {cost} s of runs on 1 rank (sum of the cells\' wall times, '
           f'without the set-ups and the plain re-runs).\n')
for st in STEP:
    rs = [r for r in rows if r['step'] == st]
    if not rs:
        continue
    count = collections.Counter(r['outcome'] for r in rs)
    lo = [r for r in rs if float(r['dtf']) <= 0.8]
    lb = [r for r in lo if r['outcome'] != 'clean']
    out.append(f'- {STEP[st]}: {len(rs)} cells, '
               f'**{count["clean"]} clean, {count["ERROR"]} ERROR, {count["GARBAGE"]} GARBAGE**; '
               f'at or below 0.8: **{len(lo) - len(lb)} of {len(lo)} clean** '
               f'({sum(r["outcome"] == "ERROR" for r in lb)} ERROR, '
               f'{sum(r["outcome"] == "GARBAGE" for r in lb)} GARBAGE)')
out.append('')
out.append('Columns: the time step as a fraction of the smallest "stable dt estimate" the style '
           'prints at setup (kappa l0 / (c + v) with the fastest particle; c = c_P, or for '
           'pairwise the larger of c_P and sqrt(mu (d+2) / rho); kappa <= 1 the measured linear '
           'limit of the particles as set up over l0 / c); adaptive: the fraction of fix mps/dt, '
           'of the smallest kappa l0 / (c + |v|) over particles times (tensor) the particle\'s '
           'smallest principal stretch. `clean`: ran to the end, all checks passed. `ERROR inverted@N`: the style '
           'stopped at step N naming the atom and its det F; `ERROR family (no step)`: the style '
           'stopped because an atom lost its whole family, with a message that names the atom but '
           'not the step. `GARBAGE checks@N`: a check of the deck failed at step N with no ERROR '
           '(energy: ke + pe grew by more than 5 % of the initial kinetic energy; interpen, '
           'collapse: particles of different / the same body closer than 0.3 l0; nan); after '
           '&rarr;: what a plain run of the same cell (no checks) did on its own, for the GARBAGE '
           'cell of smallest dtf of each row: stopped with an ERROR later, ran to the end, or ran '
           'on for 20 s with no ERROR (then stopped by run.sh), (NaN) if its thermo output had '
           'NaN. `wp!`: ke + pe + the plastic work of fix mps/plastic exceeded the initial energy '
           'by more than 5 % of the kinetic energy (an accounting check, not part of the outcome).\n')
groups = collections.OrderedDict()
for r in rows:
    groups.setdefault((r['step'], r['dim'], r['form'], r['plastic']), []).append(r)
for (st, dim, form, plastic), rs in groups.items():
    out.append(f'## {st} step: {dim}D, {form}, plasticity {plastic}\n')
    out.append('| nu | v (m/s) | ' + ' | '.join(dtfs) + ' |')
    out.append('|---|---|' + '---|' * len(dtfs))
    cells = collections.OrderedDict()
    for r in rs:
        cells.setdefault((r['mat'], r['v']), {})[r['dtf']] = cell_text(r)
    for (mat, v), c in cells.items():
        out.append(f'| {NU.get(mat, mat)} | {v} | ' + ' | '.join(c.get(d, '-') for d in dtfs) + ' |')
    out.append('')
out.append('## Every cell at or below 0.8 that is not clean\n')
out.append('Reproduce in `bench/stability/` with the command shown, `DT_EST` = the smallest '
           '"stable dt estimate" of the run-0 log (`-var dt_est 0`), PLUGIN = the path of '
           'mpsplugin.so; add `-var halt no` for the plain run.\n')
out.append('| cell | outcome | plain run | command |')
out.append('|---|---|---|---|')
for r in lowbad:
    out.append(f"| {r['step']} {r['dim']}D {r['form']} plastic {r['plastic']} nu {NU.get(r['mat'])} v {r['v']} "
               f"dtf {r['dtf']} (dt {r['dt']} s) | {r['outcome']}: {r['detail'].strip()} | "
               f"{r['after'] or '-'} | `{command(r)}` |")
out.append('')
open(md, 'w').write('\n'.join(out))
print('\n'.join(out[:4]))
EOF
echo "run.sh: $ncell cells ($elapsed s in this invocation); $TSV, $md"
