#!/usr/bin/env bash
# Post-processing of a ch4-bubble-dem run (called by Allrun; also by hand, on the output of a run that
# is still going or was stopped: ./Allrun --full --analyse-only).
#   analyse.sh <mode> <run dir> <results dir> <velocities> "<key=value ...>"
# Per branch: denseBed analyse bubbles (contour 0.8, orifice = the central bottom cell) on every frame
# from the restart point on -> bubbles_U<v>.csv (all bubbles of all frames), attached_U<v>.csv (the bubble
# on the orifice: t - t_inj, D_eq, centroid), and t_det, D_det (thesis §5.5 / models.md §5.4: first frame
# whose bubble no longer holds the orifice cell; D_det its equivalent diameter). The approximate models
# (Cases 1-3) from denseBed bubble-model. Writes summary.csv and calls plot_bubbles.py.
set -euo pipefail
mode=$1; run=$2; out=$3; velocities=$4; params=$5
tut=$(cd "$(dirname "$0")" && pwd)
for kv in $params; do declare "${kv%%=*}=${kv#*=}"; done
contour=0.8

# bed before the injection: particle count and twice the mean particle height (the height of a uniform bed)
tpre=$(cd "$run/pre" 2> /dev/null && ls -d [0-9]* | while read -r d; do if [ -f "$d/liggghts.restart" ]; then echo "$d"; fi; done | sort -g | tail -1)
if [ -z "$tpre" ]; then echo "analyse.sh: $run/pre has no restart point (liggghts.restart) yet: nothing to analyse" >&2; exit 0; fi
mkdir -p "$out"
summary=$out/summary.csv
row() { echo "$1,$2,$3" >> "$summary"; }
echo "quantity,value,unit" > "$summary"
read -r ncount hbed < <(awk 'NF == 9 && $1 ~ /^[0-9]+$/ { n++; s += $4 } END { printf "%d %.4f\n", n, 2 * s / n }' "$run/pre/$tpre/particles.dump")

reachedList=
for v in ${velocities//,/ }; do
    b=$run/U$v
    # a branch still running (no "End" in its log): leave out its newest frame, which may be half written
    keep=cat; grep -qs "^End" "$b/log.denseDemFoam" || keep="head -n -1"
    frames=$( (cd "$b" 2> /dev/null && ls -d [0-9]* 2> /dev/null | sort -g | $keep |
               while read -r d; do if [ -f "$d/alpha" ]; then echo "$d/alpha"; fi; done) || true)
    if [ -z "$frames" ]; then row "t_det_$v" nan s; row "D_det_$v" nan m; row "t_branch_reached_$v" 0 s; continue; fi
    (cd "$b" && denseBed analyse bubbles $frames --mesh constant/polyMesh --orifice 0.098,0.112 --contour $contour --p p --csv) \
        > "$out/bubbles_U$v.csv"
    # the bubble on the orifice, time counted from the start of the injection (the restart point)
    awk -F, -v t0="$tpre" 'BEGIN { print "t_since_injection[s],D_eq[m],x_c[m],y_c[m],area[m2]" }
        !/^#/ && $9 == "yes" { key = $1; if (!(key in d) || $5 > d[key]) { d[key] = $5; x[key] = $6; y[key] = $7; a[key] = $4 }
                                if (!(key in seen)) { seen[key] = 1; order[++n] = key } }
        END { for (i = 1; i <= n; i++) { k = order[i]; printf "%.6g,%s,%s,%s,%s\n", k - t0, d[k], x[k], y[k], a[k] } }' \
        "$out/bubbles_U$v.csv" > "$out/attached_U$v.csv"
    det=$(awk -v t0="$tpre" '/^# detachment at/ && !done { printf "%.6g %s %.6g", $6 - t0, $14, $10 - t0; done = 1 }' \
        "$out/bubbles_U$v.csv" | tr -d '(')
    if [ -n "$det" ]; then
        read -r td dd tprev <<< "$det"
        row "t_det_$v" "$td" s; row "D_det_$v" "$dd" m; row "t_attached_last_$v" "$tprev" s
        # share of the injected gas (U_o w t_det per unit depth) in the bubble's area at detachment
        row "bubble_gas_share_$v" "$(awk -v d="$dd" -v u="$v" -v t="$td" 'BEGIN { printf "%.4g", 3.14159265358979 * d * d / 4 / (u * 0.014 * t) }')" -
    else
        row "t_det_$v" nan s; row "D_det_$v" nan m; row "t_attached_last_$v" nan s; row "bubble_gas_share_$v" nan -
    fi
    last=$(echo "$frames" | tail -1); reached=$(awk -v a="${last%/alpha}" -v b="$tpre" 'BEGIN { printf "%.6g", a - b }')
    row "t_branch_reached_$v" "$reached" s
    reachedList="$reachedList U$v=$reached"
done
row contour "$contour" -
row frame_interval "$(awk -v d="$dtflow" -v m="$(sed -n 's/^ *writeInterval *\([0-9]*\);.*/\1/p' "$run/pre/system/controlDict" | tail -1)" 'BEGIN { printf "%.6g", d * m }')" s
row N_particles "$ncount" -
row d_p 0.003 m
row depth "$depth" m
row k_n "$kn" N/m
row dt_DEM "$dtdem" s
row dt_flow "$dtflow" s
row U_mf "$umf" m/s
row t_prefluidization "$tpre" s
row t_branch "$branch" s
row t_injection "$tinj" s
row h_bed_prefluidized "$hbed" m

# wall time and throughput (particle-steps per second of wall time, the sub-cycle set-up included; bed
# time of each phase: the pre-fluidization, and each branch up to its last frame)
if [ -f "$run/timing.csv" ] && [ "$mode" != smoke ]; then
    awk -F, -v n="$ncount" -v dt="$dtdem" -v pre="$tpre" -v reached="$reachedList" '
        BEGIN { k = split(reached, r, " "); for (i = 1; i <= k; i++) { split(r[i], kv, "="); T[kv[1]] = kv[2] }; T["pre"] = pre }
        NR > 1 && ($1 in T) { printf "wall_%s,%s,s\n", $1, $2; w += $2; ps += n * T[$1] / dt }
        END { if (w > 0) { printf "wall_total,%.1f,s\n", w; rate = ps / w; printf "particle_steps_per_s,%.4g,1/s\n", rate
              # the full variant: 45,000 particles, DEM step 5e-6 s, 1.0 s pre-fluidization + 3 x 0.4 s
              printf "projected_full_wall,%.3g,h\n", 45000 * (1.0 + 3 * 0.4) / 5e-6 / rate / 3600 } }' "$run/timing.csv" >> "$summary"
    # the same from the CPU time of the solver (ExecutionTime): what the run costs on an unshared core
    cpu=0; ps=0
    for ph in pre ${velocities//,/ }; do
        c=$run/$([ "$ph" = pre ] && echo pre || echo "U$ph")
        [ -f "$c/log.denseDemFoam" ] || continue
        x=$(awk '/^ExecutionTime/ { e = $3 } END { print e + 0 }' "$c/log.denseDemFoam")
        T=$([ "$ph" = pre ] && echo "$tpre" || echo "$reachedList" | tr ' ' '\n' | sed -n "s/^U$ph=//p")
        [ -n "$T" ] || continue
        row "cpu_$([ "$ph" = pre ] && echo pre || echo "U$ph")" "$x" s
        cpu=$(awk -v a="$cpu" -v b="$x" 'BEGIN { print a + b }')
        ps=$(awk -v a="$ps" -v n="$ncount" -v t="$T" -v d="$dtdem" 'BEGIN { printf "%.6g", a + n * t / d }')
    done
    awk -v c="$cpu" -v p="$ps" 'BEGIN { if (c > 0) { r = p / c; printf "cpu_total,%.1f,s\nparticle_steps_per_cpu_s,%.4g,1/s\nprojected_full_cpu,%.3g,h\n", c, r, 45000 * 2.2 / 5e-6 / r / 3600 } }' >> "$summary"
fi

# approximate models (thesis §4.2, Cases 1-3), 3 mm small bed: delta = the bed depth, U_mf 1.40 m/s, w 14 mm, C_o 1
denseBed bubble-model --Uo "$velocities" --width 0.014 --depth "$depth" --umf "$umf" --csv > "$out/models.csv"
awk -F, 'NR > 1 { printf "t_det_case%s_%s,%s,s\nD_det_case%s_%s,%s,m\n", $2, $3, $5, $2, $3, $6 }' "$out/models.csv" >> "$summary"

/usr/bin/python3 "$tut/plot_bubbles.py" "$out" "$velocities" "$run" || echo "analyse.sh: plotting failed (the CSV files are written)" >&2
column -s, -t < "$summary" | sed 's/^/  /'
