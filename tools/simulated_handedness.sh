#!/usr/bin/env bash
# The simulated test bed's per-subject table (issue 19: the left-handed subject and high-level
# activity), with honest bins per fold: each fold's features are fitted without its test subject.
#
#   tools/simulated_handedness.sh WORKDIR [options]
#     --methods "m1 uniform gt"      segmentations (m1: graph-based, k = 500; uniform: 20 frames;
#                                    m1-pace, uniform-pace: afford segment --follow-pace, the
#                                    reference pace fitted per fold without its test subject;
#                                    m1-person, uniform-person: the same with --pace-of person;
#                                    m1-earlier, uniform-earlier: with --pace-of earlier, causal)
#     --features "default body"      default = afford featurize's defaults, body = --body-units
#     --subjects "1 3 4 5"           test subjects (fold 1..4 = subject 1, 3, 4, 5)
#     --activity-training truth+cvfold  afford evaluate's rows of the activity SVM (the issue's
#                                    commands name cvfold: 30 rows here, too few; see the README)
#     --jobs 2                       afford evaluate --jobs
#     --table                        print the table of what WORKDIR holds, run nothing
#
# The commands are the issue's: afford simulate WORKDIR/sim --videos-per-pair 3 (once), afford
# segment, afford featurize --test-subject K, afford evaluate --fold F --rows max_class,full. Each
# step is skipped when its output is already in WORKDIR (delete a folder to redo it), so the matrix
# can be run a piece at a time and the table printed at the end. Every step runs at nice 10; its
# wall time goes to WORKDIR/times.txt. The table: affordance / sub-activity / high-level of the full
# model per subject (and the true-label reference of high-level), then subject 4 (the left-handed
# style) against the mean of the other three, and the lowest fold's high-level; the issue's bars
# are a gap under 5 points and high-level >= 80 % on every fold.
set -euo pipefail

usage() { sed -n '2,20p' "$0" | sed 's/^# \{0,1\}//'; exit 2; }
[ $# -ge 1 ] || usage
work=$1; shift
methods="m1 uniform gt"; feature_modes="default body"; subjects="1 3 4 5"
activity=truth+cvfold; jobs=2; table_only=0
while [ $# -gt 0 ]; do
  case $1 in
    --methods) methods=$2; shift 2 ;;
    --features) feature_modes=$2; shift 2 ;;
    --subjects) subjects=$2; shift 2 ;;
    --activity-training) activity=$2; shift 2 ;;
    --jobs) jobs=$2; shift 2 ;;
    --table) table_only=1; shift ;;
    *) usage ;;
  esac
done
mkdir -p "$work"
cd "$work"

fold_of() { case $1 in 1) echo 1 ;; 3) echo 2 ;; 4) echo 3 ;; 5) echo 4 ;; *) echo "unknown subject $1" >&2; exit 2 ;; esac; }
feature_flags() { case $1 in default) ;; body) echo --body-units ;; *) echo "unknown features '$1'" >&2; exit 2 ;; esac; }
segment_flags() {
  case $1 in
    m1) echo --method m1 --k 500 ;;
    uniform | gt) echo --method "$1" ;;
    m1-pace) echo --method m1 --k 500 --follow-pace --test-subject "$2" ;;
    uniform-pace) echo --method uniform --follow-pace --test-subject "$2" ;;
    m1-person) echo --method m1 --k 500 --follow-pace --pace-of person --test-subject "$2" ;;
    uniform-person) echo --method uniform --follow-pace --pace-of person --test-subject "$2" ;;
    m1-earlier) echo --method m1 --k 500 --follow-pace --pace-of earlier --test-subject "$2" ;;
    uniform-earlier) echo --method uniform --follow-pace --pace-of earlier --test-subject "$2" ;;
    *) echo "unknown method '$1'" >&2; exit 2 ;;
  esac
}
# The segmentation folder of method $1 for test subject $2: pace-following ones are fitted per fold.
seg_dir() { case $1 in *-pace | *-person | *-earlier) echo "seg_$1_$2" ;; *) echo "seg_$1" ;; esac; }

# Runs a step unless its output folder exists; records its wall time.
step() {
  local out=$1 name=$2; shift 2
  [ -e "$out" ] && return 0
  local t0=$SECONDS
  echo "$(date -u +%H:%M:%S) $name: $*" >&2
  if ! nice -n 10 "$@" > "$out.log" 2>&1; then
    echo "$name failed, see $work/$out.log" >&2
    rm -rf "$out"
    exit 1
  fi
  echo "$name $((SECONDS - t0)) s" >> times.txt
}

if [ "$table_only" = 0 ]; then
  step sim simulate afford simulate sim --videos-per-pair 3 -q
  for m in $methods; do
    for f in $feature_modes; do
      for s in $subjects; do
        tag=${m}_${f}_$s
        seg=$(seg_dir "$m" "$s")
        # shellcheck disable=SC2046
        step "$seg" "segment $m" afford segment sim -o "$seg" $(segment_flags "$m" "$s") -q
        # shellcheck disable=SC2046
        step "feat_$tag" "featurize $tag" afford featurize sim "$seg" -o "feat_$tag" --test-subject "$s" $(feature_flags "$f") -q
        step "eval_${tag}_$activity" "evaluate $tag $activity" afford evaluate "feat_$tag" --folds sim/folds --fold "$(fold_of "$s")" \
          --rows max_class,full --activity-training "$activity" --jobs "$jobs" --out "eval_${tag}_$activity"
      done
    done
  done
fi

# The table, from the evaluate logs: "full model, fold F (subject S): affordance A  sub-activity B
# high-level C  [...] [high-level from the true labels (reference): R]".
printf '\nfull model, %%, --activity-training %s: affordance / sub-activity / high-level (true-label reference)\n' "$activity"
for m in $methods; do
  for f in $feature_modes; do
    line=""
    for s in $subjects; do
      log=eval_${m}_${f}_${s}_$activity.log
      line+="$s "
      if [ -f "$log" ] && grep -q "full model, fold" "$log"; then
        fold_line=$(grep "full model, fold" "$log" | head -1)
        line+=$(sed -E 's/.*affordance ([0-9.]+) +sub-activity ([0-9.]+) +high-level ([0-9.]+).*/\1 \2 \3/' <<< "$fold_line")
        line+=" "$(grep -q "reference): " <<< "$fold_line" && sed -E 's/.*reference\): ([0-9.]+)\].*/\1/' <<< "$fold_line" || echo -)
      else
        line+="- - - -"
      fi
      line+=" "
    done
    echo "$m $f $line"
  done
done | awk '
  function fmt(x) { return x == "-" ? "-" : sprintf("%.1f", x) }
  {
    m = $1; f = $2; n = 0; row = ""; others_a = 0; others_s = 0; k = 0; have4 = 0; low = 101; complete = 1
    for (i = 3; i + 4 <= NF; i += 5) {
      s = $i; a = $(i + 1); b = $(i + 2); h = $(i + 3); r = $(i + 4)
      row = row sprintf("  subject %s %s / %s / %s (%s)", s, fmt(a), fmt(b), fmt(h), fmt(r))
      if (a == "-") { complete = 0; continue }
      if (h + 0 < low) low = h + 0
      if (s == 4) { a4 = a; b4 = b; have4 = 1 } else { others_a += a; others_s += b; k++ }
    }
    printf "%-8s %-8s%s\n", m, f, row
    if (have4 && k > 0)
      printf "%17s left-handed gap (others - subject 4): affordance %.1f, sub-activity %.1f%s\n", "",
             others_a / k - a4, others_s / k - b4, k < 3 ? " (not all other subjects run)" : ""
    if (low <= 100) printf "%17s lowest high-level %.1f%s\n", "", low, complete ? "" : " (not all subjects run)"
  }'
