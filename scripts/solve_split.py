#!/usr/bin/python3
"""The time split of one pneuma-solve run from its solver_log.json: unknowns, steps, Newton
iterations, per-iteration assembly / factorisation / solve, the assembly share; printed and
written as JSON. With --until T, also the wall time and counts of the run up to the step that
ends at time T (s): one CPR compression cycle of a longer run, say; with --goal G (s), that
wall time against the goal.
usage: solve_split.py solver_log.json out.json [--until T [--goal G]]"""
import json
import sys

args = sys.argv[1:]


def option(name):
    if name not in args:
        return None
    k = args.index(name)
    value = float(args[k + 1])
    del args[k:k + 2]
    return value


until, goal = option("--until"), option("--goal")
log = json.load(open(args[0]))
t = log["time_split_s"]
its = sum(len(s["iterations"]) for s in log["steps"])
per = {k: t[k] / its for k in ("assembly", "factorisation", "solve")}
share = t["assembly"] / (t["assembly"] + t["factorisation"] + t["solve"])
out = {"scenario": log.get("scenario", ""), "unknowns": log["unknowns"], "pressure_unknowns": log["pressure_unknowns"], "steps": len(log["steps"]),
       "iterations": its, "per_iteration_s": per, "assembly_share": share, "total_s": t["total"], "linear_solver": log["linear_solver"]}
print(f"{out['scenario'] or 'solve'}: {log['unknowns']} unknowns, {its} Newton iterations in {len(log['steps'])} steps, {t['total']:.1f} s")
print(f"  per iteration: assembly {per['assembly']:.2f} s, factorisation {per['factorisation']:.2f} s, solve {per['solve']:.2f} s; "
      f"assembly share {100 * share:.0f} % (goal <= 25 %)")
if until is not None:
    done = [s for s in log["steps"] if s["time_s"] <= until + 1e-9]
    if not done or abs(done[-1]["time_s"] - until) > 1e-9 or "wall_s" not in done[-1]:
        sys.exit(f"solve_split.py: {args[0]}: no step ends at t = {until} s with its wall time (wall_s)")
    part = {"until_time_s": until, "wall_s": done[-1]["wall_s"], "steps": len(done), "iterations": sum(len(s["iterations"]) for s in done),
            "gmres_iterations": sum(i["gmres_iterations"] for s in done for i in s["iterations"])}
    out["until"] = part
    print(f"  up to t = {until} s: {part['wall_s']:.1f} s, {part['iterations']} Newton iterations in {part['steps']} steps, "
          f"{part['gmres_iterations']} GMRES iterations")
    if goal:
        part["goal_s"], part["ratio_to_goal"] = goal, part["wall_s"] / goal
        print(f"  goal {goal:.0f} s up to t = {until} s, ratio {part['ratio_to_goal']:.2f}")
json.dump(out, open(args[1], "w"), indent=1)
