#!/usr/bin/env python3
"""Write a simulated ACR study's ratings table (the format `facestudy analyze --ratings`
reads): 40 participants rate 10 items in 4 conditions on 5 points, with participant and
item intercepts (sd 0.7 and 0.4 on the logit scale) and condition effects ref 0, ours
+0.8, base -0.3, anchor -2 (thresholds -1.5, -0.5, 0.5, 1.5). SIMULATED, not real data.
  scripts/ratings_sample.py OUT.csv [SEED=4]"""
import math
import random
import sys


def main():
    out = sys.argv[1]
    random.seed(int(sys.argv[2]) if len(sys.argv) > 2 else 4)
    items = [random.gauss(0, 0.4) for _ in range(10)]
    with open(out, "w") as f:
        f.write("participant,item,condition,rating\n")
        for p in range(40):
            u = random.gauss(0, 0.7)
            for i in range(10):
                for c, b in (("ref", 0), ("ours", 0.8), ("base", -0.3), ("anchor", -2)):
                    eta, r, y = u + items[i] + b, random.random(), 1
                    for t in (-1.5, -0.5, 0.5, 1.5):
                        y += r > 1 / (1 + math.exp(-(t - eta)))
                    f.write("P%02d,sentence%02d,%s,%d\n" % (p + 1, i + 1, c, y))


if __name__ == "__main__":
    main()
