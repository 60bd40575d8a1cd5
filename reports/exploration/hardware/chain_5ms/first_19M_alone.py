"""Compare the chain's teacher@5 curve with a rerun of its first 19 M decisions alone.

The chain's first 19 M decisions shared the CPU with three CI runs; the rerun (the same clone's
files, the same venv, 2 threads, nothing else running) is the same computation, so its wall time is
what those decisions cost alone. Prints whether every curve row but the wall time is identical, and
the wall time of both at a few marks.
Usage: python first_19M_alone.py CHAIN_CURVE_CSV RERUN_STATE_JSON
"""
import csv
import json
import sys

chain = list(csv.DictReader(open(sys.argv[1])))
rerun = json.load(open(sys.argv[2]))["curve"]
columns = [c for c in chain[0] if c != "wall_time_s"]
same = all(float(chain[i][c]) == float(rerun[i][c]) for i in range(len(rerun)) for c in columns)
print(f"rerun rows: {len(rerun)} (to {int(rerun[-1]['interactions']):,} decisions); "
      f"every column but wall_time_s identical to the chain's: {same}")
print("decisions, chain wall time [s], rerun alone [s]")
for i, row in enumerate(rerun):
    if int(row["interactions"]) % 1_000_000 == 0 or i == len(rerun) - 1:
        print(f"{int(row['interactions']):,}, {float(chain[i]['wall_time_s']):.1f}, "
              f"{float(row['wall_time_s']):.1f}")
