#!/usr/bin/env bash
# Copy each finished probe of run.sh (curve, record, score, policy) from main's
# .checkpoints/obstacles_observed/ into this folder.
set -euo pipefail
here=$(cd "$(dirname "$0")" && pwd)
cd "$here/../../.."
for tag in k10_seed0 k10_seed1 k6_seed1; do
    src=.checkpoints/obstacles_observed/$tag
    cp "$src/curve.csv" "$here/curve_$tag.csv"
    cp "$src/record.json" "$here/record_$tag.json"
    cp "$src/eval.json" "$here/eval_$tag.json"
    rm -rf "$here/policies/$tag" && mkdir -p "$here/policies" && cp -r "$src/policy" "$here/policies/$tag"
done
