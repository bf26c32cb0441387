#!/usr/bin/env python3
"""The paper's staged simulations over several seeds, with the issue's acceptance figures.

Runs `gaitstudio-cli evolve --stages ... --seeds N` once per seed and coach setting (the coach
hands each stage's best gaits to the next stage of the same seed; `--coach off` runs the
stages from scratch), with the paper's fitness (eq. 5) and stop criterion (no better best for
--patience iterations) and --max-evaluations as a safety cap. It prints (and writes as JSON):
  - per stage: the best speed of the seeds and their mean +- sd, next to the paper's
    (Belter & Skrzypczynski 2010), the fastest feasible gait, the new evaluations used, the
    share of the final population that is feasible, and the gait family found
    (chaotic / periodic / tripod / strict tripod),
  - stage 5: how often the evolved left legs are in anti-phase with the right ones,
  - evaluations to reach 90 % of the run's final best (paper, Fig. 14),
  - stage 6: new evaluations until the hand tripod's speed (same model), coach on vs off,
  - for stage 6: strict tripod, feasible, >= 5 % faster than the hand tripod, and the speed
    change when re-simulated at half the integration step; with --model (the paper's
    section 7) the seeds at >= 0.13 m/s and at >= 1.4 x the hand tripod on the same model,
  - the paper's Fig. 14 over the seeds (`gaitstudio-cli fig14`, coach-X/fig14.csv), drawn
    with the studio's chart when --studio names the studio binary (fig14-coach-X.png),
  - with --engine mujoco, every best gait walked on ODE as well (ode_speed_mps, ode_feasible).

  packaging/bench/paper_stages.py --cli build/release/app/cli/gaitstudio-cli \\
      --stages 1-6,6c --seeds 1-10 --max-population 500 --coach both --out runs/
Exit code 1 when --check is given and a criterion fails. The 10-seed campaign is hours of
CPU on ODE and about an hour on 2 cores with --engine mujoco (ctest -L long does not run it;
run it by hand). A campaign resumes: a seed whose JSON is in --out is not run again.
"""
import argparse
import concurrent.futures
import csv
import json
import os
import statistics
import subprocess
import sys

PAPER_SPEED = {"1": 0.125, "2": 0.073, "3": 0.080, "4": 0.093, "5": 0.086, "6": 0.098,
               "6c": 0.099}
STAGE_ORDER = ["1", "2", "3", "4", "5", "6", "6c"]
HAND_TRIPOD = "resources/gaits/hand-tripod.json"
SUPPORT = {0, 1, 5}


def parse_seeds(text):
    out = []
    for part in text.split(","):
        if "-" in part:
            lo, hi = part.split("-")
            out.extend(str(i) for i in range(int(lo), int(hi) + 1))
        elif part:
            out.append(part)
    return out


def parse_stages(text):
    out = []
    for part in text.split(","):
        if "-" in part:
            lo, hi = part.split("-")
            out.extend(STAGE_ORDER[STAGE_ORDER.index(lo):STAGE_ORDER.index(hi) + 1])
        elif part:
            out.append(part)
    return [s for s in STAGE_ORDER if s in out]


def run_json(cmd):
    done = subprocess.run(cmd, stdout=subprocess.PIPE, stderr=subprocess.DEVNULL, text=True)
    if done.returncode != 0:
        sys.exit(f"failed ({done.returncode}): {' '.join(cmd)}")
    return json.loads(done.stdout)


def history_rows(path):
    return list(csv.DictReader(open(path))) if os.path.exists(path) else []


def evaluations_to(rows, speed):
    """New evaluations until the best reached `speed` (None: never)."""
    for row in rows:
        if float(row["best_speed_mps"]) >= speed:
            return int(row["evaluations"])
    return None


def phase_shift(s):
    return s + 3 if s <= 2 else s - 3


def played(gait):
    """The discrete states each leg plays over the grid's steps (None for continuous)."""
    legs = gait.get("legs")
    if not legs:
        return None
    rules = gait.get("rules", {})
    steps = gait["steps"]
    period = rules.get("cycle_length", steps) if rules.get("periodic") else steps
    return [[row[t % period] for t in range(steps)] for row in legs]


def minimal_period(seq):
    n = len(seq[0])
    for p in range(1, n + 1):
        if n % p == 0 and all(row[t] == row[t % p] for row in seq for t in range(n)):
            return p
    return n


def gait_family(gait):
    rules = gait.get("rules", {})
    seq = played(gait)
    if seq is None:  # continuous: the rules decide the coordination
        if rules.get("contralateral") and rules.get("ipsilateral"):
            return "strict tripod"
        return "periodic" if rules.get("periodic") else "chaotic"
    a, b = seq[0], seq[1]
    if (seq[2] == a and seq[4] == a and seq[3] == b and seq[5] == b and a != b
            and all(y == phase_shift(x) for x, y in zip(a, b))):
        return "strict tripod"
    up = [[s in SUPPORT for s in row] for row in seq]
    steps = len(a)
    groups_move_together = all(up[0][t] == up[2][t] == up[4][t] and
                               up[1][t] == up[3][t] == up[5][t] for t in range(steps))
    alternate = any(up[0][t] != up[1][t] for t in range(steps))
    if groups_move_together and alternate:
        return "tripod"
    cycle = rules.get("cycle_length", steps) if rules.get("periodic") else steps
    return "periodic" if cycle < steps or minimal_period(seq) < steps else "chaotic"


def left_right(gait):
    """Stage 5: (strict, share) -- strict: every left leg plays its right neighbour's 180 deg
    shift; share: the mean share of steps in which exactly one leg of a left/right pair
    supports (1 = perfect opposition, 0.5 = unrelated)."""
    seq = played(gait)
    if seq is None:
        return None, None
    strict = all(seq[k + 3][t] == phase_shift(seq[k][t]) for k in range(3)
                 for t in range(len(seq[0])))
    shares = []
    for k in range(3):
        opposite = sum((seq[k][t] in SUPPORT) != (seq[k + 3][t] in SUPPORT)
                       for t in range(len(seq[0])))
        shares.append(opposite / len(seq[0]))
    return strict, statistics.mean(shares)


def simulate_cmd(args, gait, engine):
    cmd = [args.cli, "simulate", gait, "--engine", engine, "--json"]
    return cmd + (["--model", args.model] if args.model else [])


def evolve_seed(args, stages, seed, coach):
    """One CLI call: the stages of one seed in order (the coach chains them when on)."""
    out = os.path.join(args.out, f"coach-{coach}")
    os.makedirs(out, exist_ok=True)
    done_path = os.path.join(out, f"seed{seed}.json")
    if os.path.exists(done_path):  # resume an interrupted campaign
        return json.load(open(done_path))
    cmd = [args.cli, "evolve", "--stages", ",".join(stages), "--seeds", seed,
           "--max-population", args.max_population, "--patience", args.patience,
           "--max-evaluations", args.max_evaluations, "--fitness", args.fitness,
           "--threads", args.threads, "--history", os.path.join(out, "history.csv"),
           "--out", os.path.join(out, "best.json"), "--json"]
    if args.model:
        cmd += ["--model", args.model]
    cmd += ["--engine", args.engine]
    if coach == "off":
        cmd.append("--no-coach")
    runs = run_json(cmd)["runs"]
    for r in runs:
        tag = f"stage{r['stage']}-seed{seed}"
        rows = history_rows(os.path.join(out, f"history-{tag}.csv"))
        final = float(rows[-1]["best_speed_mps"]) if rows else r["best_speed_mps"]
        r["evaluations_to_90"] = evaluations_to(rows, 0.9 * final) if final > 0 else None
        r["family"] = gait_family(r["gait"])
        if r["stage"] == "5":
            r["left_right_strict"], r["left_right_opposition"] = left_right(r["gait"])
        best = os.path.join(out, f"best-{tag}.json")
        if args.engine != "ode":  # the same gait walked by the paper's engine
            ode = run_json(simulate_cmd(args, best, "ode"))
            r["ode_speed_mps"], r["ode_feasible"] = ode["speed_mps"], ode["feasible"]
        if r["stage"] == "6":
            sim = simulate_cmd(args, best, args.engine) + ["--solver", "half-step"]
            r["half_step_speed_mps"] = run_json(sim)["speed_mps"]
            r["evaluations_to_hand"] = evaluations_to(rows, args.hand)
        on_ode = (f", on ODE {r['ode_speed_mps']:.4f} m/s feasible {r['ode_feasible']}"
                  if "ode_speed_mps" in r else "")
        print(f"coach {coach} {tag}: {r['best_speed_mps']:.4f} m/s ({r['family']}), feasible "
              f"{r['feasible']}{on_ode}, {r['evaluations_used']} new evaluations, "
              f"{r['feasible_share']:.0%} of the final population feasible, "
              f"{r['stop_reason']}, {r['wall_s']:.0f} s", flush=True)
    json.dump(runs, open(done_path, "w"), indent=1)
    return runs


def mean_sd(values):
    values = [v for v in values if v is not None]
    if not values:
        return None, None
    return statistics.mean(values), statistics.stdev(values) if len(values) > 1 else 0.0


def summarise(stages, runs, hand, identified):
    table = {}
    print("stage  best    mean +- sd        paper  fastest feasible  new evals  feasible "
          "share  family")
    for stage in stages:
        rs = [r for r in runs if r["stage"] == stage]
        if not rs:
            continue
        speeds = [r["best_speed_mps"] for r in rs]
        mean, sd = mean_sd(speeds)
        feas = [r["best_feasible_speed_mps"] for r in rs if r["best_feasible_speed_mps"]]
        families = sorted({r["family"] for r in rs})
        row = {"runs": len(rs), "best_mps": max(speeds), "mean_mps": mean, "sd_mps": sd,
               "paper_mps": PAPER_SPEED.get(stage), "speeds": speeds,
               "best_feasible_mps": max(feas) if feas else None,
               "evaluations_used": mean_sd([r["evaluations_used"] for r in rs])[0],
               "feasible_share": mean_sd([r["feasible_share"] for r in rs])[0],
               "evaluations_to_90": mean_sd([r["evaluations_to_90"] for r in rs])[0],
               "families": families}
        if stage == "5":
            row["left_right_strict"] = sum(bool(r.get("left_right_strict")) for r in rs)
            row["left_right_opposition"] = mean_sd(
                [r.get("left_right_opposition") for r in rs])[0]
        if stage == "6":
            row["evaluations_to_hand"] = [r.get("evaluations_to_hand") for r in rs]
            strict = [r for r in rs if r["family"] == "strict tripod"]
            row["strict_at_013"] = sum(r["best_speed_mps"] >= 0.13 for r in strict)
            row["strict_at_140pct_hand"] = sum(r["best_speed_mps"] >= 1.4 * hand for r in strict)
            row["feasible_strict_at_013"] = sum(
                r["best_speed_mps"] >= 0.13 and r["feasible"] for r in strict)
        table[stage] = row
        feas_text = f"{row['best_feasible_mps']:.4f}" if row["best_feasible_mps"] else "  none"
        print(f"{stage:>5}  {row['best_mps']:.4f}  {mean:.4f} +- {sd:.4f}  "
              f"{PAPER_SPEED.get(stage, float('nan')):.3f}  {feas_text:>16}  "
              f"{row['evaluations_used']:9.0f}  {row['feasible_share']:14.0%}  "
              f"{', '.join(families)}")
    if "5" in table:
        print(f"stage 5: left legs the strict anti-phase of the right in "
              f"{table['5']['left_right_strict']} of {table['5']['runs']} seeds; mean "
              f"left/right opposition {table['5']['left_right_opposition']:.2f} "
              f"(1 = opposite support in every step, 0.5 = unrelated)")
    if "6" in table and identified:
        t = table["6"]
        print(f"stage 6: strict tripods at >= 0.13 m/s in {t['strict_at_013']} of {t['runs']} "
              f"seeds ({t['feasible_strict_at_013']} of them feasible), at >= 1.4 x the hand "
              f"tripod ({1.4 * hand:.4f} m/s) in {t['strict_at_140pct_hand']}")
    return table


def check(table, hand, seeds, identified):
    """The issue's criteria; on an identified model (--model, the paper's section 7) stage 6 is
    judged by the section's figures instead of simulation 6's speed."""
    ok = True
    if identified and "6" in table:
        t = table["6"]
        met = t["strict_at_013"] >= 0.7 * t["runs"] and t["strict_at_140pct_hand"] >= 0.7 * t["runs"]
        print(f"section 7: >= 0.13 m/s and >= 1.4 x the hand tripod in 7 of 10 seeds -> "
              f"{'pass' if met else 'FAIL'}")
        return met
    for stage in ("3", "4", "5", "6"):
        if stage in table:
            best, paper = table[stage]["best_mps"], PAPER_SPEED[stage]
            within = abs(best / paper - 1) <= 0.25
            print(f"stage {stage}: best {best:.4f} vs paper {paper:.3f} "
                  f"({best / paper - 1:+.0%}) -> {'pass' if within else 'FAIL'}")
            ok = ok and within
    if all(st in table for st in ("3", "4", "5", "6")):
        best = {st: table[st]["best_mps"] for st in ("3", "5", "4", "6")}
        ordered = best["3"] < best["5"] < best["4"] < best["6"]
        print("order 3 < 5 < 4 < 6 (paper 0.080 < 0.086 < 0.093 < 0.098): "
              + " < ".join(f"{v:.4f}" for v in best.values())
              + f" -> {'pass' if ordered else 'differs'}")
    if "4" in table:
        ok = ok and table["4"]["best_mps"] >= 0.08
    if "5" in table:
        ok = ok and table["5"]["left_right_strict"] >= table["5"]["runs"] / 2
    return ok


def fig14(args, coach, stages, seeds):
    """The paper's Fig. 14 over the seeds (`gaitstudio-cli fig14`), drawn by the studio's chart
    when --studio is given; prints the evaluations each stage needed to reach 90 % of a run's
    final best (the paper: stages 4-6 faster than stage 2)."""
    out = os.path.join(args.out, f"coach-{coach}")
    files = [os.path.join(out, f"history-stage{st}-seed{sd}.csv") for st in stages for sd in seeds]
    files = [f for f in files if os.path.exists(f)]
    csv_path = os.path.join(out, "fig14.csv")
    reading = run_json([args.cli, "fig14", *files, "--out", csv_path, "--json"])
    to90 = {r["stage"]: r["evaluations_to_90pct_mean"] for r in reading["stages"]}
    print(f"\ncoach {coach}, Fig. 14 ({csv_path}): mean new evaluations to 90 % of the final best: "
          + ", ".join(f"stage {st} {to90[st]:.0f}" for st in stages if st in to90))
    if "2" in to90:
        faster = [st for st in ("4", "5", "6") if st in to90 and to90[st] < to90["2"]]
        print(f"  stages 4-6 faster than stage 2: {', '.join(faster) or 'none'}")
    if args.studio:
        png = os.path.join(args.out, f"fig14-coach-{coach}.png")
        subprocess.run([args.studio, "--chart", png, "--size", "1200x700", csv_path], check=True)
        print(f"  drawn: {png}")
    return reading


def main():
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawTextHelpFormatter)
    ap.add_argument("--cli", required=True)
    ap.add_argument("--stages", default="1-6,6c")
    ap.add_argument("--seeds", default="1-10")
    ap.add_argument("--coach", choices=["on", "off", "both"], default="both")
    ap.add_argument("--max-population", default="500")
    ap.add_argument("--patience", default="1000",
                    help="the paper's stop: iterations without a better best (default 1000)")
    ap.add_argument("--max-evaluations", default="10000", help="safety cap of new evaluations")
    ap.add_argument("--fitness", default="paper", choices=["paper", "feasible"])
    ap.add_argument("--model", default="", help="model file (section 7: the identified model)")
    ap.add_argument("--engine", default="ode", choices=["ode", "mujoco"],
                    help="physics engine; with mujoco every best gait is also walked on ODE")
    ap.add_argument("--studio", default="",
                    help="the studio binary: draw Fig. 14 with its chart (gaitstudio --chart)")
    ap.add_argument("--threads", default="1")
    ap.add_argument("--jobs", type=int, default=1, help="seeds run at once")
    ap.add_argument("--out", default="paper-stages")
    ap.add_argument("--check", action="store_true", help="exit 1 if a criterion fails")
    args = ap.parse_args()
    os.makedirs(args.out, exist_ok=True)
    stages, seeds = parse_stages(args.stages), parse_seeds(args.seeds)
    coaches = ["on", "off"] if args.coach == "both" else [args.coach]

    args.hand = run_json(simulate_cmd(args, HAND_TRIPOD, args.engine))["speed_mps"]
    jobs = [(seed, coach) for coach in coaches for seed in seeds]
    results = {}
    with concurrent.futures.ThreadPoolExecutor(max_workers=max(1, args.jobs)) as pool:
        for job, runs in zip(jobs, pool.map(lambda j: evolve_seed(args, stages, *j), jobs)):
            results[job] = runs

    print(f"\nhand tripod in the same model: {args.hand:.4f} m/s")
    summary = {"hand_tripod_mps": args.hand, "settings": vars(args), "coach": {}}
    ok = True
    for coach in coaches:
        print(f"\ncoach {coach}:")
        runs = [r for (seed, c), rs in results.items() if c == coach for r in rs]
        table = summarise(stages, runs, args.hand, bool(args.model))
        summary["coach"][coach] = table
        ok = check(table, args.hand, seeds, bool(args.model)) and ok
    if len(coaches) == 2 and all("6" in summary["coach"][c] for c in coaches):
        to_hand = {c: summary["coach"][c]["6"]["evaluations_to_hand"] for c in coaches}
        print(f"\nstage 6, new evaluations to the hand tripod's speed: coach on {to_hand['on']}, "
              f"off {to_hand['off']} (None: not reached)")
        for c in coaches:
            reached = [v for v in to_hand[c] if v is not None]
            mean = f"{statistics.mean(reached):.0f}" if reached else "-"
            print(f"  coach {c}: reached in {len(reached)} of {len(to_hand[c])} seeds, "
                  f"mean {mean} new evaluations over those")
    for coach in coaches:
        summary["coach"][coach]["fig14"] = fig14(args, coach, stages, seeds)
    json.dump(summary, open(os.path.join(args.out, "summary.json"), "w"), indent=1)
    return 0 if ok or not args.check else 1


if __name__ == "__main__":
    sys.exit(main())
