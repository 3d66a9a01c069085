#!/usr/bin/env python3
"""Throughput of the Python module against the C++ library, per core.

1. The exact posterior mean at the paper's Fig. 3 setup (centroid encoder alpha 0.75,
   beta -1.18, Delta 3.2; SNR 6 dB; prior N(0, P), P = 1.3; P_Z = P 0.19/0.81 (rho_c = 0.9);
   P_enc = P), on 10^6 samples (b, y) drawn from the model: modjscc.posterior_mean and
   ModuloController.decode, against
   a. the C++ ModuloController::decode loop over exactly the same samples
      (build/python/modjscc_python_reference time-decode; the results agree bit for bit),
   b. `bench_simulate --benchmark_filter=BM_ModuloDecode` (its own setup, P = 1.0900532965,
      4096 samples cycled), with the Python side timed on that setup too.
2. The SDR engine over 200 points: one vectorized modjscc.sdr call against the same C++ loop
   in-process (modjscc_python_reference time-sdr) and against the CLI `modjscc sdr --input`
   (whole process, CSV in and out). The results agree bit for bit.

Python and C++ runs are interleaved, one of each per round, so that a burst of load on the
machine hits both; the acceptance criterion is a ratio Python/C++ >= 0.90 of the median rates
(the ratio of the best rates is shown too). Run on an otherwise idle machine (check `uptime`),
from the repository root:

    OMP_NUM_THREADS=1 PYTHONPATH=build/python /usr/bin/python3 python/bench_throughput.py
    OMP_NUM_THREADS=2 PYTHONPATH=build/python /usr/bin/python3 python/bench_throughput.py
"""

import argparse
import csv
import io
import json
import math
import os
import statistics
import subprocess
import sys
import tempfile
import time
from pathlib import Path

import numpy as np

import modjscc

ROOT = Path(__file__).resolve().parents[1]
ALPHA, BETA, DELTA, REP, SNR_DB = 0.75, -1.18, 3.2, "centroid", 6.0


def draw(n, P, seed=1):
    """(b, y) from the model: x ~ N(0, P), y = x + Z, b = f(x/sqrt(P)) + N."""
    rng = np.random.default_rng(seed)
    pz = P * 0.19 / 0.81
    x = math.sqrt(P) * rng.standard_normal(n)
    y = x + math.sqrt(pz) * rng.standard_normal(n)
    sensor = modjscc.ModuloSensor(ALPHA, BETA, DELTA, REP)
    b = sensor.encode(x, P) + rng.standard_normal(n) / math.sqrt(modjscc.from_db(SNR_DB))
    return b, y, pz


def timed(call, n):
    """(items per second, result) of one call."""
    start = time.perf_counter()
    out = call()
    return n / (time.perf_counter() - start), out


def sequential_sum(values):
    total = 0.0
    for v in values.tolist():
        total += v
    return total


class Rates:
    """Rates per method over the rounds."""

    def __init__(self):
        self.rates = {}

    def add(self, name, value):
        self.rates.setdefault(name, []).append(value)

    def median(self, name):
        return statistics.median(self.rates[name])

    def best(self, name):
        return max(self.rates[name])

    def line(self, label, name):
        return f"  {label:<44} {self.median(name):.4e} / {self.best(name):.4e}"

    def ratio(self, label, python, cpp, results, key):
        ratio = self.median(python) / self.median(cpp)
        verdict = "PASS" if ratio >= 0.90 else "FAIL"
        print(f"  ratio {label}: median {ratio:.3f} {verdict}, best "
              f"{self.best(python) / self.best(cpp):.3f}")
        results[key] = ratio


def write_doubles(array):
    with tempfile.NamedTemporaryFile(suffix=".bin", delete=False) as f:
        np.ascontiguousarray(array, dtype="=f8").tofile(f)
        return f.name


def decode_section(build, n, rounds, results):
    P = 1.3
    b, y, pz = draw(n, P)
    controller = modjscc.ModuloController(ALPHA, BETA, DELTA, SNR_DB, REP)
    reference = build / "python" / "modjscc_python_reference"
    path = write_doubles(np.concatenate([b, y])) if reference.exists() else None
    rates, identical = Rates(), None
    try:
        for _ in range(rounds):
            if path:
                out = subprocess.run(
                    [str(reference), "time-decode", path, REP, repr(ALPHA), repr(BETA),
                     repr(DELTA), repr(SNR_DB), "0", repr(P), repr(pz), repr(P), "1"],
                    check=True, capture_output=True, text=True).stdout.split()
                rates.add("cpp", float(out[0]))
                checksum = float.fromhex(out[2])
            r, mean = timed(lambda: modjscc.posterior_mean(b, y, ALPHA, BETA, DELTA, SNR_DB,
                                                           0.0, P, pz, P, REP), n)
            rates.add("posterior_mean", r)
            r, decoded = timed(lambda: controller.decode(b, y, 0.0, P, pz, P), n)
            rates.add("decode", r)
        assert np.array_equal(mean, decoded)
        if path:
            identical = checksum == sequential_sum(mean)
    finally:
        if path:
            os.unlink(path)
    print(f"Fig. 3 setup, P = {P}, {n} samples from the model, {rounds} rounds "
          f"(median / best, samples/s):")
    print(rates.line("Python modjscc.posterior_mean", "posterior_mean"))
    print(rates.line("Python ModuloController.decode", "decode"))
    if not path:
        print(f"  ({reference} not built: no same-data C++ loop)")
        return
    print(rates.line("C++ ModuloController::decode loop", "cpp") +
          f"  (same samples; results identical: {identical})")
    rates.ratio("posterior_mean / C++ loop", "posterior_mean", "cpp", results,
                "posterior_mean_vs_loop")
    rates.ratio("decode / C++ loop", "decode", "cpp", results, "decode_vs_loop")


def google_benchmark_section(build, n, rounds, results):
    bench = build / "bench" / "bench_simulate"
    if not bench.exists():
        print(f"({bench} not built: skipping the BM_ModuloDecode comparison)")
        return
    P = 1.0900532965  # the benchmark's own setup
    b, y, pz = draw(n, P, seed=2)
    controller = modjscc.ModuloController(ALPHA, BETA, DELTA, SNR_DB, REP)
    rates = Rates()
    for _ in range(rounds):
        out = subprocess.run([str(bench), "--benchmark_filter=BM_ModuloDecode",
                              "--benchmark_format=json"],
                             check=True, capture_output=True, text=True).stdout
        rates.add("cpp", json.loads(out)["benchmarks"][0]["items_per_second"])
        rates.add("posterior_mean", timed(lambda: modjscc.posterior_mean(
            b, y, ALPHA, BETA, DELTA, SNR_DB, 0.0, P, pz, P, REP), n)[0])
        rates.add("decode", timed(lambda: controller.decode(b, y, 0.0, P, pz, P), n)[0])
    print(f"bench_simulate BM_ModuloDecode, its setup P = {P}, {rounds} rounds (median / best, "
          f"samples/s):")
    print(rates.line("C++ BM_ModuloDecode", "cpp"))
    print(rates.line("Python modjscc.posterior_mean", "posterior_mean"))
    print(rates.line("Python ModuloController.decode", "decode"))
    rates.ratio("posterior_mean / BM_ModuloDecode", "posterior_mean", "cpp", results,
                "posterior_mean_vs_bench")
    rates.ratio("decode / BM_ModuloDecode", "decode", "cpp", results, "decode_vs_bench")


def sdr_section(build, points, rounds, results):
    snr_db = np.linspace(0.0, 30.0, points)
    px, pz, alpha, beta, delta, rep = 1.0, 0.111111, 0.0, 1.6, 2.2, "lattice"
    reference = build / "python" / "modjscc_python_reference"
    cli = build / "tools" / "modjscc"
    csv_path = binary_path = None
    if cli.exists():
        with tempfile.NamedTemporaryFile("w", suffix=".csv", delete=False) as f:
            f.write("snr_db,px,pz,alpha,beta,delta\n" + "".join(
                f"{s!r},{px!r},{pz!r},{alpha!r},{beta!r},{delta!r}\n" for s in snr_db))
            csv_path = f.name
    if reference.exists():
        binary_path = write_doubles(snr_db)
    rates, identical = Rates(), {}
    try:
        for _ in range(rounds):
            r, got = timed(lambda: modjscc.sdr(snr_db=snr_db, px=px, pz=pz, alpha=alpha,
                                               beta=beta, delta=delta, representative=rep),
                           points)
            rates.add("python", r)
            if binary_path:
                out = subprocess.run(
                    [str(reference), "time-sdr", binary_path, repr(px), repr(pz), repr(alpha),
                     repr(beta), repr(delta), rep, "1"],
                    check=True, capture_output=True, text=True).stdout.split()
                rates.add("cpp", float(out[0]))
                identical["loop"] = float.fromhex(out[2]) == sequential_sum(got)
            if csv_path:
                start = time.perf_counter()
                out = subprocess.run([str(cli), "sdr", "--input", csv_path], check=True,
                                     capture_output=True, text=True).stdout
                rates.add("cli", points / (time.perf_counter() - start))
                rows = list(csv.DictReader(io.StringIO(out)))
                identical["cli"] = len(rows) == points and all(
                    float(row["sdr"]) == g for row, g in zip(rows, got))
    finally:
        for path in (csv_path, binary_path):
            if path:
                os.unlink(path)
    print(f"SDR over {points} points (snr_db 0..30, lattice alpha 0, beta 1.6, Delta 2.2, "
          f"P_Z 0.111111), {rounds} rounds (median / best, points/s):")
    print(rates.line("Python modjscc.sdr, one vectorized call", "python"))
    if binary_path:
        print(rates.line("C++ loop in-process (time-sdr)", "cpp") +
              f"  (results identical: {identical['loop']})")
        rates.ratio("Python / C++ loop", "python", "cpp", results, "sdr_vs_loop")
    if csv_path:
        print(rates.line("C++ `modjscc sdr --input` (whole process)", "cli") +
              f"  (results identical: {identical['cli']})")
        rates.ratio("Python / CLI", "python", "cli", results, "sdr_vs_cli")


def main():
    parser = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    parser.add_argument("--build", type=Path, default=ROOT / "build", help="build folder")
    parser.add_argument("--samples", type=int, default=1_000_000)
    parser.add_argument("--rounds", type=int, default=7)
    parser.add_argument("--sdr-points", type=int, default=200)
    parser.add_argument("--skip-sdr", action="store_true")
    args = parser.parse_args()
    print(f"modjscc {modjscc.__version__}, Python {sys.version.split()[0]}, numpy "
          f"{np.__version__}, OMP_NUM_THREADS={os.environ.get('OMP_NUM_THREADS', 'unset')}, "
          f"{os.cpu_count()} CPUs, load average {os.getloadavg()[0]:.2f}")
    results = {}
    decode_section(args.build, args.samples, args.rounds, results)
    google_benchmark_section(args.build, args.samples, args.rounds, results)
    if not args.skip_sdr:
        sdr_section(args.build, args.sdr_points, args.rounds, results)
    print("summary (median ratios): " + ", ".join(f"{k} {v:.3f}" for k, v in results.items()))
    print(f"load average at the end {os.getloadavg()[0]:.2f}")
    return 0 if all(v >= 0.90 for v in results.values()) else 1


if __name__ == "__main__":
    sys.exit(main())
