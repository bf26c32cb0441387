#!/usr/bin/env python3
"""The paper's staged simulations over several seeds, with the issue's acceptance figures.

Runs `gaitstudio-cli evolve` for each stage and seed, then prints (and writes as JSON):
  - the mean best speed of each stage next to the paper's (Belter & Skrzypczynski 2010),
  - the final population as a share of Mp (paper: 75 %),
  - evaluations to reach 90 % of the run's final best (paper, Fig. 14),
  - simulations / evaluations (the cache),
  - for stage 6: strict tripod, feasible, >= 5 % faster than the hand tripod in the same
    model, and the speed change when re-simulated at half the integration step.

  packaging/bench/paper_stages.py --cli build/release/app/cli/gaitstudio-cli \
      --stages 2,3,4,5,6 --seeds 1-5 --max-population 500 --max-evaluations 3000 --out runs/
Exit code 1 when --check is given and a criterion fails.
"""
import argparse
import concurrent.futures
import csv
import json
import os
import statistics
import subprocess
import sys

PAPER_SPEED = {"2": 0.073, "3": 0.080, "4": 0.093, "5": 0.086, "6": 0.098}
HAND_TRIPOD = "resources/gaits/hand-tripod.json"


def parse_list(text):
    out = []
    for part in text.split(","):
        if "-" in part:
            lo, hi = part.split("-")
            out.extend(str(i) for i in range(int(lo), int(hi) + 1))
        elif part:
            out.append(part)
    return out


def run_json(cmd):
    done = subprocess.run(cmd, stdout=subprocess.PIPE, stderr=subprocess.DEVNULL, text=True)
    if done.returncode != 0:
        sys.exit(f"failed ({done.returncode}): {' '.join(cmd)}")
    return json.loads(done.stdout)


def evaluations_to_90(history_path):
    rows = list(csv.DictReader(open(history_path)))
    if not rows:
        return None
    final = float(rows[-1]["best_speed_mps"])
    for row in rows:
        if float(row["best_speed_mps"]) >= 0.9 * final:
            return int(row["evaluations"])
    return int(rows[-1]["evaluations"])


def is_strict_tripod(gait):
    """Legs 1, 3, 5 share one state sequence and 2, 4, 6 another, and they differ."""
    legs = gait.get("legs")
    if not legs or len(legs) != 6:
        return False
    a, b = legs[0], legs[1]
    return legs[2] == a and legs[4] == a and legs[3] == b and legs[5] == b and a != b


def evolve(args, stage, seed):
    tag = f"stage{stage}-seed{seed}"
    history = os.path.join(args.out, tag + "-history.csv")
    best = os.path.join(args.out, tag + "-best.json")
    r = run_json([args.cli, "evolve", "--stage", stage, "--seed", seed,
                  "--max-population", args.max_population,
                  "--max-evaluations", args.max_evaluations, "--threads", args.threads,
                  "--history", history, "--out", best, "--json"])
    r["evaluations_to_90"] = evaluations_to_90(history)
    if stage == "6":
        half = run_json([args.cli, "simulate", best, "--solver", "half-step", "--json"])
        r["half_step_speed_mps"] = half["speed_mps"]
        r["strict_tripod"] = is_strict_tripod(r["gait"])
    json.dump(r, open(os.path.join(args.out, tag + ".json"), "w"), indent=1)
    print(f"{tag}: {r['best_speed_mps']:.4f} m/s, feasible {r['feasible']}, "
          f"{r['evaluations']} evaluations ({r['simulations']} simulated), "
          f"{r['wall_s']:.0f} s", flush=True)
    return r


def main():
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawTextHelpFormatter)
    ap.add_argument("--cli", required=True)
    ap.add_argument("--stages", default="2,3,4,5,6")
    ap.add_argument("--seeds", default="1-5")
    ap.add_argument("--max-population", default="500")
    ap.add_argument("--max-evaluations", default="3000")
    ap.add_argument("--threads", default="0")
    ap.add_argument("--jobs", type=int, default=1,
                    help="evolutions run at once (use --threads 1 with --jobs = cores)")
    ap.add_argument("--out", default="paper-stages")
    ap.add_argument("--check", action="store_true", help="exit 1 if a criterion fails")
    ap.add_argument("--summary-only", action="store_true",
                    help="run nothing: summarise the runs already in --out (n per stage shown)")
    args = ap.parse_args()
    os.makedirs(args.out, exist_ok=True)
    stages, seeds = parse_list(args.stages), parse_list(args.seeds)

    hand = run_json([args.cli, "simulate", HAND_TRIPOD, "--json"])["speed_mps"]
    runs = {}
    todo = []
    for stage in stages:
        for seed in seeds:
            result_path = os.path.join(args.out, f"stage{stage}-seed{seed}.json")
            if os.path.exists(result_path):  # resume an interrupted campaign
                runs[(stage, seed)] = json.load(open(result_path))
            else:
                todo.append((stage, seed))
    if args.summary_only:
        todo = []
    with concurrent.futures.ThreadPoolExecutor(max_workers=max(1, args.jobs)) as pool:
        for (stage, seed), r in zip(todo, pool.map(lambda job: evolve(args, *job), todo)):
            runs[(stage, seed)] = r

    print(f"\nhand tripod in the same model: {hand:.4f} m/s")
    print("stage  mean speed  paper   feasible  population/Mp  evals to 90 %  simulated/evals")
    summary = {"hand_tripod_mps": hand, "stages": {}}
    stages = [st for st in stages if any((st, s) in runs for s in seeds)]
    for stage in stages:
        rs = [runs[(stage, s)] for s in seeds if (stage, s) in runs]
        mean = statistics.mean(r["best_speed_mps"] for r in rs)
        share = statistics.mean(r["population_share"] for r in rs)
        to90 = statistics.mean(r["evaluations_to_90"] for r in rs)
        cache = statistics.mean(r["simulations"] / r["evaluations"] for r in rs)
        feasible = sum(r["feasible"] for r in rs)
        summary["stages"][stage] = {"runs": len(rs), "mean_speed_mps": mean,
                                    "paper_mps": PAPER_SPEED.get(stage),
                                    "feasible": feasible, "population_share": share,
                                    "evaluations_to_90": to90, "simulated_share": cache,
                                    "speeds": [r["best_speed_mps"] for r in rs]}
        print(f"{stage:>5}  {mean:10.4f}  {PAPER_SPEED.get(stage, float('nan')):.3f}  "
              f"{feasible}/{len(rs)}       {share:6.0%}        {to90:8.0f}       {cache:6.0%}")

    ok = True
    if "6" in stages:
        passing = 0
        for s in [s for s in seeds if ("6", s) in runs]:
            r = runs[("6", s)]
            faster = r["best_speed_mps"] >= 1.05 * hand
            stable = abs(r["half_step_speed_mps"] / r["best_speed_mps"] - 1) < 0.15
            good = r["feasible"] and r["strict_tripod"] and faster and stable
            passing += good
            print(f"stage 6 seed {s}: {r['best_speed_mps']:.4f} m/s "
                  f"({r['best_speed_mps'] / hand - 1:+.0%} vs hand), half step "
                  f"{r['half_step_speed_mps']:.4f} m/s "
                  f"({r['half_step_speed_mps'] / r['best_speed_mps'] - 1:+.1%}), tripod "
                  f"{r['strict_tripod']}, feasible {r['feasible']} -> {'pass' if good else 'FAIL'}")
        summary["stage6_passing_seeds"] = passing
        print(f"stage 6: {passing} of {len(seeds)} seeds pass (need 4 of 5)")
        ok = ok and passing >= 4 * len(seeds) / 5
    if "2" in stages:
        later = [summary["stages"][s]["evaluations_to_90"] for s in ("4", "5", "6") if s in stages]
        fig14 = all(v < summary["stages"]["2"]["evaluations_to_90"] for v in later)
        summary["fig14_stages_4_6_faster_than_2"] = fig14
        print(f"Fig. 14: stages 4-6 reach 90 % sooner than stage 2: {fig14}")
        ok = ok and fig14
    json.dump(summary, open(os.path.join(args.out, "summary.json"), "w"), indent=1)
    return 0 if ok or not args.check else 1


if __name__ == "__main__":
    sys.exit(main())
