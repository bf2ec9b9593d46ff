#!/usr/bin/env bash
# The analysis of ratings against R's, in one run: 100 participants x 12 items x 6
# conditions on 5 points (7,200 ratings, simulated with participant and item intercepts),
# analysed ROUNDS times by `facestudy analyze --ratings` (mean opinion scores and the
# cumulative link mixed model) and once by R's ordinal::clmm on the same table
# (tests/tools/clmm_reference.R's model, its default tolerances). Prints each round, the
# median and R's time (the issue's target for facestudy: at most 500 ms with screening).
#   bench/ratings_bench.sh [ROUNDS=5] [BUILD=build/release]
set -euo pipefail
cd "$(dirname "$0")/.."
rounds=${1:-5}
fs=${2:-build/release}/facestudy
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT
python3 - "$tmp/ratings.csv" <<'PY'
import math, random, sys
random.seed(5)
with open(sys.argv[1], "w") as f:
    f.write("participant,item,condition,rating\n")
    effects = [0, 0.8, -0.3, -2, 0.2, 0.5]
    items = [random.gauss(0, 0.4) for _ in range(12)]
    for p in range(100):
        u = random.gauss(0, 0.7)
        for i in range(12):
            for c, b in enumerate(effects):
                eta, r, y = u + items[i] + b, random.random(), 1
                for t in (-1.5, -0.5, 0.5, 1.5):
                    y += r > 1 / (1 + math.exp(-(t - eta)))
                f.write("p%d,s%d,c%d,%d\n" % (p, i, c, y))
PY
times=""
for r in $(seq "$rounds"); do
  ms=$("$fs" analyze --ratings "$tmp/ratings.csv" --out "$tmp/out" | grep -o 'in [0-9]* ms' | awk '{print $2}')
  times="$times $ms"
  echo "round $r: $ms ms"
done
median=$(echo "$times" | tr ' ' '\n' | grep . | sort -n | awk '{a[NR]=$1} END {print (NR%2 ? a[(NR+1)/2] : (a[NR/2]+a[NR/2+1])/2)}')
echo "facestudy analyze --ratings: median $median ms"
if Rscript -e 'suppressMessages(library(ordinal))' >/dev/null 2>&1; then
  Rscript - "$tmp/ratings.csv" <<'R'
suppressMessages(library(ordinal))
d <- read.csv(commandArgs(TRUE)[1])
d$y <- factor(d$rating, levels = 1:5, ordered = TRUE)
t <- system.time(fit <- clmm(y ~ factor(condition) + (1 | participant) + (1 | item), data = d,
                             link = "logit", Hess = TRUE, nAGQ = 1))
cat(sprintf("R ordinal::clmm, the model alone: %.0f ms\n", 1000 * t[["elapsed"]]))
R
fi
