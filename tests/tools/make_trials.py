#!/usr/bin/env python3
"""make_trials.py OUT_DIR [--participants N] [--seed S]: a synthetic 2AFC study in the
export's formats (trials.csv, participants.csv, metrics.csv), for tests of `facestudy
analyze` before the runner exists. Observers prefer A more for expressions with little
head motion, as in the paper; 12 expressions x 6 blocks, sides counterbalanced."""
import math
import random
import sys

out = sys.argv[1]
n = int(sys.argv[sys.argv.index("--participants") + 1]) if "--participants" in sys.argv else 19
seed = int(sys.argv[sys.argv.index("--seed") + 1]) if "--seed" in sys.argv else 1
rng = random.Random(seed)
expr = ["Agreement Continue", "Agreement Yes", "Confusion", "Disagreement", "Disgust", "Staged Fear",
        "Fear", "Happy", "Sad", "Surprise", "Thinking Problem", "Thinking Remember"]
speed = [40, 75, 30, 80, 25, 45, 20, 10, 15, 35, 22, 18]
duration = [3.4, 2.4, 5.0, 4.0, 3.6, 3.2, 4.2, 4.4, 5.4, 3.0, 6.2, 7.6]
mesh = [0.4, 0.5, 0.6, 0.5, 0.7, 0.9, 0.8, 0.5, 0.6, 0.7, 0.6, 0.5]
with open(out + "/metrics.csv", "w") as f:
    f.write("expression,duration_s,head_speed_mm_s,mesh_difference_mm\n")
    for e, d, s, m in zip(expr, duration, speed, mesh):
        f.write('"%s",%g,%g,%g\n' % (e, d, s, m) if "," in e else "%s,%g,%g,%g\n" % (e, d, s, m))
with open(out + "/trials.csv", "w") as t, open(out + "/participants.csv", "w") as p:
    t.write("participant,expression,block,trial,a_side,response,chose_a,rt_s\n")
    p.write("participant,gender,age,exp_games,exp_graphics,exp_facial_animation,exp_animated_movies\n")
    for i in range(n):
        pid = "P%02d" % (i + 1)
        male = i % 2 == 0
        games = min(5, max(1, round(rng.gauss(3.2 if male else 2.0, 1))))
        movies = rng.randint(1, 5)
        p.write("%s,%s,%d,%d,%d,%d,%d\n" % (pid, "male" if male else "female", rng.randint(24, 35), games,
                                            min(5, max(1, games + rng.randint(-1, 1))), rng.randint(1, 3), movies))
        bias = rng.gauss(0, 0.3) - 0.08 * (movies - 3)
        sides = {e: [True, True, True, False, False, False] for e in expr}
        for e in expr:
            rng.shuffle(sides[e])
        k = 0
        for b in range(6):
            order = list(range(12))
            rng.shuffle(order)
            for j in order:
                k += 1
                logit = 0.9 - 0.025 * speed[j] + bias
                chose_a = rng.random() < 1 / (1 + math.exp(-logit))
                a_left = sides[expr[j]][b]
                left = a_left == chose_a
                t.write("%s,%s,%d,%d,%s,%s,%d,%.3f\n" % (pid, expr[j], b + 1, k, "left" if a_left else "right",
                                                        "left" if left else "right", chose_a, 0.8 + rng.expovariate(1 / 1.5)))
