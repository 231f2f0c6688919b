#!/usr/bin/env bash
# Run the CalculiX Taylor-impact reference: both problems, three meshes each,
# plus a fourth finer mesh and checks (3D wall-frame strip with initial velocity,
# halved dtmax), then write bench/fe/results_table.md (results.md is the curated copy).
# One ccx job at a time, one thread.
#   usage: bench/fe/run_all.sh [WORKDIR]      (default build/fe of this clone)
#   FORCE=1 reruns runs whose .json already exists; CHECKS=0 skips the checks, FINE=0 the n=10 meshes.
set -u
here="$(cd "$(dirname "$0")" && pwd)"
wd="${1:-$(cd "$(dirname "$0")/../.." && pwd)/build/fe}"
mkdir -p "$wd"
export OMP_NUM_THREADS=1
py="python3 $here/taylor_fe.py"
common="--auto --dt 5e-8 --frames 16 --workdir $wd"
jsons=()

run() {  # run PROBLEM N ELEMENT DTMAX [WALL] [TIMEOUT]
    local prob=$1 n=$2 el=$3 dtmax=$4 wall=${5:-bc} tmo=${6:-${TIMEOUT:-1500}}
    local job="${prob}_${el}_n${n}_dtmax${dtmax}"
    [ "$wall" = contact ] && job="${job}_contact"
    jsons+=("$wd/$job.json")
    if [ -z "${FORCE:-}" ] && [ -f "$wd/$job.json" ] && grep -q '"status": "rc=0"' "$wd/$job.json"; then
        echo "skip $job (done)"; return
    fi
    echo "=== $job  $(date +%T)"
    $py run --problem "$prob" --n "$n" --element "$el" --dtmax "$dtmax" --wall "$wall" \
        --job "$job" --timeout "$tmo" $common | grep RESULT
}

# the reference: three meshes per problem (2D quadratic elements, BC wall)
run axi   4 CAX8  2e-7
run strip 4 CPE8  2e-7
run axi   6 CAX8  2e-7
run strip 6 CPE8  2e-7
run axi   8 CAX8  2e-7
run strip 8 CPE8  2e-7
if [ "${FINE:-1}" != 0 ]; then              # a fourth, finer mesh (about 20 min each)
    run strip 10 CPE8 2e-7
    run axi   10 CAX8 2e-7 bc 1800
fi
if [ "${CHECKS:-1}" != 0 ]; then
    run axi   4 CAX8  1e-7                  # time-increment check
    run strip 4 CPE8  1e-7
    run strip 4 C3D20 2e-7 bc 900           # 3D slab, wall frame, initial velocity (checks the moving-frame trick)
fi
# Not run: the penalty-contact wall (--wall contact) does not converge in ccx 2.20 (see README.md).

$py table "$here/results_table.md" "${jsons[@]}"
