"""The noise study of the reset floor (doc/noise.md): the paper plant at 100 Hz, white noise
on both outputs, replayed through `ruio_design replay`, R-UIO against its C-UIO baseline.

  noise_study.py generate OBSERVER.yaml OUT.csv TRUTH.csv --sigma=S [--seed=N] [--rate=HZ]
      writes the samples t,u_1,y_1,y_2 (replay's input) and the true state t,x_1..x_n:
      x(0) = (-5, -5, 10), u = sin t, v = 0.5 sin 2t + 0.2, both held over each sample (ZOH),
      y_k = C x_k + w_k, w_k ~ N(0, S^2) per output, 60 s at HZ (default 100) Hz
  noise_study.py metrics TRUTH.csv REPLAY.csv REPLAY.json
      prints one JSON line: ||e||_2 over 0-10 s (trapezoid) and the RMS of ||e|| over t > 10 s,
      R-UIO and C-UIO, the reset count and the resets suppressed by the floor
  noise_study.py sigma REPLAY.csv --sigma=S
      the online estimate of a `replay --noise-sigma=auto --csv` run against the true S: one
      JSON line with t_valid (first t with an estimate), t_10 (from when on it stays within
      10 % of S; null if never), the estimate at the end, its mean and std over t > 30 s
"""
import argparse
import json
import math
import sys

import numpy as np
import scipy.linalg
import yaml

RATE = 100.0
T_END = 60.0
X0 = [-5.0, -5.0, 10.0]
T_SPLIT = 10.0


def generate(args):
    with open(args.observer) as handle:
        plant = yaml.safe_load(handle)["plant"]
    A, B, C, D = (np.array(plant[k], dtype=float) for k in ("A", "B", "C", "D"))
    n, q, m = A.shape[0], B.shape[1], D.shape[1]
    h = 1.0 / args.rate
    block = np.zeros((n + q + m, n + q + m))
    block[:n, :n], block[:n, n:n + q], block[:n, n + q:] = A, B, D
    step = scipy.linalg.expm(block * h)
    Phi, Gamma = step[:n, :n], step[:n, n:]
    rng = np.random.default_rng(args.seed)
    x = np.array(X0)
    with open(args.samples, "w") as samples, open(args.truth, "w") as truth:
        samples.write("t,u_1," + ",".join(f"y_{i + 1}" for i in range(C.shape[0])) + "\n")
        truth.write("t," + ",".join(f"x_{i + 1}" for i in range(n)) + "\n")
        for k in range(int(round(T_END * args.rate)) + 1):
            t = k * h
            u, v = math.sin(t), 0.5 * math.sin(2.0 * t) + 0.2
            y = C @ x + args.sigma * rng.standard_normal(C.shape[0])
            samples.write(f"{t!r},{u!r}," + ",".join(repr(float(value)) for value in y) + "\n")
            truth.write(f"{t!r}," + ",".join(repr(float(value)) for value in x) + "\n")
            x = Phi @ x + Gamma @ np.array([u, v])


def metrics(args):
    truth = np.loadtxt(args.truth, delimiter=",", skiprows=1)
    with open(args.replay) as handle:
        header = handle.readline().strip().split(",")
    n = sum(1 for name in header if name.startswith("x_hat_") and not name.startswith("x_hat_baseline"))
    replay = np.genfromtxt(args.replay, delimiter=",", skip_header=1, usecols=range(1 + 2 * n))
    if not np.allclose(replay[:, 0], truth[:, 0]):
        sys.exit("noise_study: replay and truth rows differ")
    t, x = truth[:, 0], truth[:, 1:]
    result = {}
    for name, columns in (("ruio", slice(1, 1 + n)), ("cuio", slice(1 + n, 1 + 2 * n))):
        e2 = np.sum((replay[:, columns] - x) ** 2, axis=1)
        early, late = t <= T_SPLIT, t > T_SPLIT
        result[name + "_l2_0_10"] = math.sqrt(np.trapz(e2[early], t[early]))
        result[name + "_rms_steady"] = math.sqrt(np.mean(e2[late]))
    with open(args.json) as handle:
        run = json.load(handle)
    result.update(resets=run["reset_count"], suppressed=run["suppressed_by_floor"],
                  floor=run["reset_floor"])
    print(json.dumps(result))


def sigma(args):
    with open(args.replay) as handle:
        header = handle.readline().strip().split(",")
    if "noise_sigma_estimate" not in header:
        sys.exit("noise_study: " + args.replay + " has no noise_sigma_estimate column (--noise-sigma=auto)")
    column = header.index("noise_sigma_estimate")
    data = np.genfromtxt(args.replay, delimiter=",", skip_header=1, usecols=(0, column))
    t, est = data[:, 0], data[:, 1]
    valid = est > 0.0
    result = {"t_valid": float(t[np.argmax(valid)]) if valid.any() else None,
              "final": float(est[-1]), "mean_after_30": float(np.mean(est[t > 30.0])),
              "std_after_30": float(np.std(est[t > 30.0]))}
    if args.sigma > 0.0:
        outside = np.abs(est - args.sigma) > 0.1 * args.sigma
        last_out = np.nonzero(outside)[0]
        if not outside[-1]:
            result["t_10"] = float(t[last_out[-1] + 1]) if last_out.size else float(t[0])
        else:
            result["t_10"] = None
    print(json.dumps(result))


def main():
    parser = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    sub = parser.add_subparsers(dest="command", required=True)
    gen = sub.add_parser("generate")
    gen.add_argument("observer")
    gen.add_argument("samples")
    gen.add_argument("truth")
    gen.add_argument("--sigma", type=float, required=True)
    gen.add_argument("--seed", type=int, default=1)
    gen.add_argument("--rate", type=float, default=RATE)
    met = sub.add_parser("metrics")
    met.add_argument("truth")
    met.add_argument("replay")
    met.add_argument("json")
    sig = sub.add_parser("sigma")
    sig.add_argument("replay")
    sig.add_argument("--sigma", type=float, required=True)
    args = parser.parse_args()
    {"generate": generate, "metrics": metrics, "sigma": sigma}[args.command](args)


if __name__ == "__main__":
    main()
