# Steps shared by the exploration scripts that continue teacher probes to the teacher stage's
# budget, and train their students, in a clone of main with a patch applied. Source it with `main`
# holding main's checkout; HERE below is the calling experiment's folder, which gets scores/,
# teachers/ and (by save_checkpoints) checkpoints/. SPEEDS (default "3 5 7") picks the speeds the
# steps below train, THREADS (default 1) the torch threads of a new clone, SEED (default: main's)
# its top-level seed.
#
#     make_clone CLONE PATCH [THREADS [SEED]]
#                                       clone main into CLONE unless it exists, apply PATCH (none if
#                                       empty), set params.yaml's threads (default 1) and, if given,
#                                       its top-level seed (main's 0): another draw of the same run
#     committed_checkpoint COMMIT DIR DEST
#                                       the resumable teacher checkpoint committed in main's DIR at
#                                       COMMIT, written into the folder DEST
#     use_clone CLONE                   cd into CLONE with its src and main's venv first on the paths
#     at_once "V..." COMMAND...         `COMMAND... V` for every V at once
#     side_by_side STAGE V...           `replicate STAGE --speed V` for every V at once (STAGE_V.log)
#     probes OUT NAME FIELD=VALUE...    teacher_probe.py's first 20 M decisions at 3, 5 and 7 m/s side
#                                       by side on 1 thread, the final decay off, into OUT/NAME_<v>ms
#     score POLICY OUT V                POLICY (teacher or student) at speed V, with its stage's
#                                       record and curve, into the folder OUT
#     teachers_from_probes HERE PROBES  the teachers not yet in HERE/teachers/, side by side, from the
#                                       clone's checkpoints, else HERE/checkpoints/, else the probes'
#                                       PROBES_<v>ms/ (PROBES `scratch`: from the first decision);
#                                       each scored, then copied into HERE/teachers/
#     students HERE                     DAgger from HERE/teachers/ side by side for each speed not
#                                       scored yet, then scored
#     edited_clone CLONE PATCH EDIT CHECK
#                                       make_clone CLONE PATCH 1 $SEED, `sed -i EDIT` on its params.yaml
#                                       (which must then match CHECK), then use_clone CLONE
#     student_from_teacher CLONE PATCH TEACHER HERE EDIT CHECK
#                                       the 5 m/s student of the teacher folder TEACHER: edited_clone
#                                       CLONE PATCH EDIT CHECK, then students HERE
#     save_checkpoints CLONE HERE       the clone's resumable teacher checkpoints into HERE/checkpoints/
#     hand_over_73M HERE HAND_OVER      for each speed not started yet, the held-noise run's checkpoint at
#                                       73 M decisions (commit 91da18a) through `python HAND_OVER V DIR`
#                                       into the clone's .checkpoints/
#     continue_probes HERE PATCH PROBES CLONE [save]
#                                       all of it: make_clone CLONE PATCH THREADS SEED,
#                                       teachers_from_probes, then students; with `save`,
#                                       save_checkpoints only
#     adopt HERE CLONE KEEP "STAGE..." APPLY...
#                                       into main, once a rule is met: keep the shipped scores and
#                                       curves in HERE/KEEP/, `git apply APPLY...` (a patch and its
#                                       options), HERE/teachers/ and CLONE's students as the stage
#                                       outputs with the records and curves in HERE/scores/, its
#                                       fresh-forest scores as reports/generalization/, `dvc commit` of the
#                                       teacher and dagger stages and of STAGE..., then `dvc repro`

make_clone() {
  local clone=$1 patch=$2 threads=${3:-1} seed=${4:-}
  if [ ! -d "$clone" ]; then
    git clone -q "$main" "$clone"
    [ -z "$patch" ] || git -C "$clone" apply "$patch"
    sed -i "s/^threads: 2 /threads: $threads /" "$clone/params.yaml"
    [ -z "$seed" ] || sed -i "s/^seed: 0$/seed: $seed/" "$clone/params.yaml"
  fi
}

committed_checkpoint() {
  local commit=$1 dir=$2 dest=$3 f
  mkdir -p "$dest"
  for f in model.zip state.json vecnormalize.pkl; do
    git -C "$main" show "$commit:$dir/$f" > "$dest/$f"
  done
}

use_clone() {
  cd "$1"
  export PYTHONPATH="$1/src" PATH="$main/.venv/bin:$PATH"
}

# `COMMAND... V` for every V of the list given first, all at once; a failed one stops the caller (a plain
# `wait` would not).
at_once() {
  local speeds=$1 pids=() v pid
  shift
  for v in $speeds; do
    "$@" "$v" &
    pids+=($!)
  done
  for pid in "${pids[@]}"; do wait "$pid"; done
}

run_stage() {
  replicate "$1" --speed "$2" >> "${1}_$2.log" 2>&1
}

side_by_side() {
  at_once "${*:2}" run_stage "$1"
}

# One 20 M probe: `probe OUT NAME FIELD=VALUE... V`, V last so that at_once can add it.
probe() {
  local out=$1 name=$2 v=${!#}
  "$main/.venv/bin/python" "$main/reports/exploration/teacher_probe.py" "$v" 20000000 1 \
    "$out/${name}_${v}ms" learning_rate_decay_timesteps=0 "${@:3:$#-3}" > "$out/${name}_${v}ms.log" 2>&1
}

probes() {
  mkdir -p "$1"
  at_once "3 5 7" probe "$@"
}

score() {
  local policy=$1 out=$2 v=$3 stage=$1
  [ "$policy" = student ] && stage=dagger
  mkdir -p "$out"
  bash "$main/reports/exploration/evaluate_fresh.sh" "data/models/${policy}_${v}ms" "$v" "$out/${policy}_${v}ms"
  cp "reports/training/${stage}_${v}ms.json" "$out/record_${stage}_${v}ms.json"
  cp "reports/curves/${stage}_${v}ms.csv" "$out/curve_${stage}_${v}ms.csv"
}

teachers_from_probes() {
  local here=$1 probes=$2 to_train=() v
  mkdir -p "$here/teachers"
  for v in ${SPEEDS:-3 5 7}; do
    if [ -d "$here/teachers/teacher_${v}ms" ]; then
      rm -rf "data/models/teacher_${v}ms" && cp -r "$here/teachers/teacher_${v}ms" data/models/
      continue
    fi
    to_train+=("$v")
    if [ -f ".checkpoints/teacher_${v}ms/state.json" ]; then continue; fi
    if [ -d "$here/checkpoints/teacher_${v}ms" ]; then
      mkdir -p ".checkpoints/teacher_${v}ms"
      cp "$here/checkpoints/teacher_${v}ms"/* ".checkpoints/teacher_${v}ms/"
    elif [ "$probes" != scratch ]; then
      python "$main/reports/exploration/ppo_epochs/adopt_probe_checkpoint.py" "$v" "${probes}_${v}ms"
    fi
  done
  if [ ${#to_train[@]} -gt 0 ]; then
    side_by_side teacher "${to_train[@]}"
    at_once "${to_train[*]}" score teacher "$here/scores"
  fi
  for v in "${to_train[@]}"; do
    cp -r "data/models/teacher_${v}ms" "$here/teachers/"  # last, once scored: a rerun skips it
  done
}

students() {
  local here=$1 to_train=() v
  for v in ${SPEEDS:-3 5 7}; do
    [ -f "$here/scores/student_${v}ms_seed1002.json" ] || to_train+=("$v")
  done
  if [ ${#to_train[@]} -gt 0 ]; then
    side_by_side dagger "${to_train[@]}"
    at_once "${to_train[*]}" score student "$here/scores"
  fi
}

edited_clone() {
  local clone=$1 patch=$2 edit=$3 check=$4
  make_clone "$clone" "$patch" 1 "${SEED:-}"
  sed -i "$edit" "$clone/params.yaml"
  grep -q "$check" "$clone/params.yaml"
  use_clone "$clone"
}

student_from_teacher() {
  local teacher=$3 here=$4
  edited_clone "$1" "$2" "$5" "$6"
  rm -rf data/models/teacher_5ms && cp -r "$teacher" data/models/
  SPEEDS=5 students "$here"
}

save_checkpoints() {
  local clone=$1 here=$2 v
  for v in 3 5 7; do
    [ -f "$clone/.checkpoints/teacher_${v}ms/state.json" ] || continue
    mkdir -p "$here/checkpoints/teacher_${v}ms"
    cp "$clone/.checkpoints/teacher_${v}ms"/{model.zip,state.json,vecnormalize.pkl} "$here/checkpoints/teacher_${v}ms/"
  done
}

hand_over_73M() {
  local here=$1 hand_over=$2 v at73
  for v in ${SPEEDS:-3 5 7}; do
    if [ -f ".checkpoints/teacher_${v}ms/state.json" ] || [ -d "$here/checkpoints/teacher_${v}ms" ] \
        || [ -d "$here/teachers/teacher_${v}ms" ]; then continue; fi
    at73=$(mktemp -d)
    committed_checkpoint 91da18a "reports/exploration/fixed_std/retraining/checkpoints/teacher_${v}ms" "$at73"
    python "$hand_over" "$v" "$at73"
    rm -rf "$at73"
  done
}

continue_probes() {
  local here=$1 patch=$2 probes=$3 clone=$4
  if [ "${5:-}" = save ]; then
    save_checkpoints "$clone" "$here"
    return
  fi
  make_clone "$clone" "$patch" "${THREADS:-1}" "${SEED:-}"
  use_clone "$clone"
  teachers_from_probes "$here" "$probes"
  students "$here"
}

adopt() {
  local here=$1 clone=$2 keep=$3 stages=$4 v policy stage
  shift 4
  cd "$main"
  export PATH="$main/.venv/bin:$PATH"
  mkdir -p "$here/$keep"
  cp reports/eval/*.json reports/generalization/*.json reports/table2.md "$here/$keep/"
  for v in 3 5 7; do
    for stage in teacher dagger; do cp "reports/curves/${stage}_${v}ms.csv" "$here/$keep/curve_${stage}_${v}ms.csv"; done
  done
  git apply "$@"
  for v in 3 5 7; do
    rm -rf "data/models/teacher_${v}ms" "data/models/student_${v}ms"
    cp -r "$here/teachers/teacher_${v}ms" "$clone/data/models/student_${v}ms" data/models/
    for policy in teacher student; do
      # flown with reports/generalization/run.sh's commands (evaluate_fresh.sh)
      cp "$here/scores/${policy}_${v}ms_seed1001.json" "$here/scores/${policy}_${v}ms_seed1002.json" \
        reports/generalization/
    done
    # from scores/, where score() copied them beside the policy: a clone that took its teachers
    # from HERE/teachers/ holds main's teacher records, not theirs
    for stage in teacher dagger; do
      cp "$here/scores/record_${stage}_${v}ms.json" "reports/training/${stage}_${v}ms.json"
      cp "$here/scores/curve_${stage}_${v}ms.csv" "reports/curves/${stage}_${v}ms.csv"
    done
  done
  # shellcheck disable=SC2086  # STAGE... is a list
  dvc commit -f teacher@3 teacher@5 teacher@7 dagger@3 dagger@5 dagger@7 $stages
  dvc repro
  dvc status
}
