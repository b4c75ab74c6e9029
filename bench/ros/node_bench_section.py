#!/usr/bin/env python3
"""The "Node end to end" section of bench/RESULTS.md from bench/node_bench.sh's rows.
   node_bench_section.py ROWS MACHINE [BEFORE_ROWS BEFORE_LABEL]
ROWS: one line per phase, "run who rate sent received dropped p50 p99 max cpu late_p99 ooo".
The latency goals, judged per rate over the runs: p50 added latency (node - relay,
same run) <= 50 us in every run; p99 <= 1.5x the relay's in at least two of three runs; node
CPU <= 1.5x the relay's at 1 kHz; 0 drops. BEFORE_ROWS: the same rows of an earlier build,
summarised beside (e.g. before a change)."""
import sys

P50_GOAL_US, P99_RATIO_GOAL, CPU_RATIO_GOAL = 50.0, 1.5, 1.5


def load(path):
    rows = [l.split() for l in open(path) if l.strip()]
    return {(int(r[0]), r[1], int(r[2])): r for r in rows}


def pairs(by, baseline="relay"):
    """-> {rate: [(run, node_row, baseline_row)]} for the phases with both pipelines."""
    out = {}
    for (run, who, rate), node in sorted(by.items()):
        relay = by.get((run, baseline, rate))
        if who == "node" and relay:
            out.setdefault(rate, []).append((run, node, relay))
    return out


def summary(by, title, baseline="relay"):
    print(f"{title}\n")
    print(f"| rate | run | p50 added (node − {baseline}) | p99 node / {baseline} | CPU node / {baseline} | dropped (node, {baseline}) |")
    print("|---|---|---|---|---|---|")
    for rate, runs in pairs(by, baseline).items():
        for run, n, r in runs:
            added = float(n[6]) - float(r[6])
            print(f"| {rate} Hz | {run} | {added:+.0f} µs ({float(n[6]):.0f} − {float(r[6]):.0f}) | "
                  f"{float(n[7]) / float(r[7]):.2f}× ({float(n[7]):.0f} / {float(r[7]):.0f} µs) | "
                  f"{float(n[9]) / max(float(r[9]), 0.1):.2f}× ({n[9]} / {r[9]} %) | {n[5]}, {r[5]} |")
    print()


def goals(by):
    lines = []
    for rate, runs in pairs(by).items():
        added = [float(n[6]) - float(r[6]) for _, n, r in runs]
        p99_ok = sum(float(n[7]) <= P99_RATIO_GOAL * float(r[7]) for _, n, r in runs)
        drops = sum(int(n[5]) for _, n, _ in runs)
        need = min(2, len(runs))
        text = (f"- {rate} Hz: p50 added ≤ {P50_GOAL_US:.0f} µs in every run → "
                f"{'met' if max(added) <= P50_GOAL_US else 'NOT met'} "
                f"({', '.join(f'{a:+.0f}' for a in added)} µs); p99 ≤ {P99_RATIO_GOAL}× relay in ≥ {need} "
                f"of {len(runs)} runs → {'met' if p99_ok >= need else 'NOT met'} ({p99_ok} of {len(runs)}); "
                f"node drops {drops} → {'met' if drops == 0 else 'NOT met'}")
        if rate == 1000:
            cpu = [float(n[9]) / max(float(r[9]), 0.1) for _, n, r in runs]
            text += (f"; node CPU ≤ {CPU_RATIO_GOAL}× relay → "
                     f"{'met' if max(cpu) <= CPU_RATIO_GOAL else 'NOT met'} "
                     f"({', '.join(f'{c:.2f}×' for c in cpu)})")
        lines.append(text)
    return lines


def main():
    by = load(sys.argv[1])
    print("Written by `bench/node_bench.sh` (measured; node and relay in the same run, one after the other per rate).\n")
    print(f"- machine: {sys.argv[2]}")
    print("- stream: signal_publisher sends u, y of the paper example (true x on /bench/true_state) at the nominal")
    print("  stamps t0 + k/rate on the wall clock; latency = wall-clock arrival at latency_probe − y stamp")
    print("  (includes the publisher's wake-up lateness, the same for both pipelines)")
    print("- node: reset_uio_node with config/paper_example_observer.yaml + config/paper_example_node.yaml")
    print("  (baseline, lyapunov, markers as configured); relay: relay_node (subscribe y, publish it);")
    print("  relay_uy: the same relay also subscribing u (dropped), fed u and y as the node is")
    print("- CPU = Δ(utime+stime) of /proc/PID/stat over the stream's wall time (100 % = one core)")
    print("- where the node's time goes (in-callback profile), and how far the noise goes: doc/latency.md\n")
    print("| run | rate | pipeline | sent | received | dropped | p50 | p99 | max | CPU | publisher late p99 |")
    print("|---|---|---|---|---|---|---|---|---|---|---|")
    for (run, who, rate), r in sorted(by.items()):
        print(f"| {run} | {rate} Hz | {who} | {r[3]} | {r[4]} | {r[5]} | {float(r[6]):.0f} µs | {float(r[7]):.0f} µs | "
              f"{float(r[8]):.0f} µs | {r[9]} % | {float(r[10]):.0f} µs |")
    print()
    summary(by, "Node against the relay, per run:")
    print("Goals (latency):\n")
    print("\n".join(goals(by)))
    if any(who == "relay_uy" for (_, who, _) in by):
        print()
        summary(by, "For information, the node against relay_uy (two inputs, as the node; the goals above "
                "are against the bare relay), per run:", "relay_uy")
    if len(sys.argv) > 4:
        before = load(sys.argv[3])
        print()
        summary(before, f"{sys.argv[4]}, the same way:")
        print("\n".join(goals(before)))


if __name__ == "__main__":
    main()
