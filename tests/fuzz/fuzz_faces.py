#!/usr/bin/env python3
"""A deterministic fuzz campaign of modjscc's two faces: the command-line tool and the Python module.

    fuzz_faces.py --cli build/tools/modjscc --python-path build/python [--seed 1] [--cases 2000]

Each case is drawn from its own random stream, seeded from (--seed, its index), so that a seed and
a case count give the same cases on every machine; `--case K` reruns case K alone and prints its
reproducer. A case is a call of a CLI subcommand or of a function or class of the module, valid or
not, and its outcome is judged by the rules of the faces (README "Command line" and "Python"):

* CLI: exit 0 with finite numbers inside the documented bounds, or exit 2 with one line on stderr,
  "modjscc: error: ...", naming a flag of that subcommand (or the --input file); exit 1 only for a
  provoked I/O failure (output to /dev/full); no signal, no hang (20 s for a case that optimizes an
  encoder, 5 s otherwise); outputs exactly at the paths given and nothing else in the case's
  private folder (so an injected `system('touch X')` shows).
* Python: a result of finite numbers inside the same bounds, or one of the module's exceptions
  (ParameterError kinds, OutsideSupportedRange, NoSteadyState), or a TypeError/ValueError naming
  the offending keyword; never a crash (the module runs in a child interpreter that is restarted),
  SystemError or pybind11's generic "incompatible function arguments".

Case classes and shares: see CLI_CLASSES and PYTHON_CLASSES. Cheap cases (invalid input, fast
valid jobs, in-process Python calls) make most of a run; the cases that optimize an encoder or draw
a figure have budgets that grow slower than --cases (tier_fractions). Failures already diagnosed and
left unfixed are listed in KNOWN_FAILURES: they are reported but do not fail the run (--strict makes
them count). The standard library only, and numpy in the Python worker.
"""

import argparse
import json
import math
import os
import queue
import random
import re
import resource
import shlex
import shutil
import signal
import stat
import subprocess
import sys
import tempfile
import threading
import time
from collections import Counter, defaultdict
from concurrent.futures import ThreadPoolExecutor
from dataclasses import dataclass, field, replace
from pathlib import Path

REPO = Path(__file__).resolve().parents[2]
# Builds under the sanitizers run 3 to 5 times slower: MODJSCC_FUZZ_TIME_FACTOR scales the limits
# (scripts/test-sanitized.sh sets it).
TIME_FACTOR = float(os.environ.get("MODJSCC_FUZZ_TIME_FACTOR", "1"))
QUICK_LIMIT = 5.0 * TIME_FACTOR  # CPU seconds for a case that optimizes nothing
OPTIMIZING_LIMIT = 20.0 * TIME_FACTOR  # for one that optimizes an encoder or draws a figure
CEILING_LIMIT = 60.0 * TIME_FACTOR  # for a ceiling search (seconds to tens of seconds)
WALL_FACTOR = 3  # a case is killed after WALL_FACTOR x its limit + 10 s of wall time (a hang
# that burns no CPU); the limits are CPU time, which other work on a shared machine leaves alone
SLACK = 1e-9  # relative slack of the SDR and cost bounds
POWER_SLACK = 1e-12  # E[A^2] <= 1 + POWER_SLACK for an optimized or normalized encoder

# ------------------------------------------------------------------------------------------------
# Values


class Text(str):
    """A number given as text: a spelling for the CLI, a str (a wrong type) for Python."""


class PyCode(str):
    """A Python-only argument written as source, e.g. "np.array([1.0, float('nan')])"."""


def log_uniform(rng, low, high):
    """A number spread evenly in log scale over [low, high]."""
    return math.exp(rng.uniform(math.log(low), math.log(high)))


def signed(rng, magnitude):
    """`magnitude` with a random sign."""
    return magnitude if rng.random() < 0.5 else -magnitude


def rounded(rng, value):
    """`value`, or (half of the time) the same rounded to 3 significant digits, as a user types."""
    return float(f"{value:.3g}") if rng.random() < 0.5 else value


def from_db(db):
    """10^(db/10)."""
    return 10.0 ** (db / 10.0)


def cli_text(value):
    """The command-line text of a field's value."""
    if isinstance(value, tuple):
        return ",".join(cli_text(v) for v in value)
    if isinstance(value, float):
        return repr(value)
    return str(value)


def py_literal(value):
    """Python source for a field's value."""
    if isinstance(value, PyCode):
        return str(value)
    if isinstance(value, float):
        if math.isnan(value):
            return "float('nan')"
        if math.isinf(value):
            return "float('inf')" if value > 0 else "-float('inf')"
        return repr(value)
    if isinstance(value, tuple):
        return "(" + ", ".join(map(py_literal, value)) + ("," if len(value) == 1 else "") + ")"
    if isinstance(value, list):
        return "[" + ", ".join(map(py_literal, value)) + "]"
    return repr(str(value) if isinstance(value, str) else value)


def keyword_of(field_name):
    """How Python spells a request field ("lambda" is the keyword lambda_)."""
    return "lambda_" if field_name == "lambda" else field_name


def flag_of(field_name):
    """How the CLI spells a request field ("snr_db" is --snr-db)."""
    return "--" + field_name.replace("_", "-")


# Texts that no number flag accepts, and numbers outside every flag's range.
BAD_NUMBER_TEXTS = ("abc", "", " ", "0x10", "1e", "1.2.3", "1,5", "--", "+-1", " 1", "1 ", "1_000",
                    "\t", "2\n", "½", "١٢", "∞", "ünï", "NaN(1)", "1e+", ".", "-", "e5", "1/3",
                    "0b1", "1d0", "0,5")
NON_FINITE_TEXTS = ("nan", "-nan", "NaN", "inf", "-inf", "Infinity", "-INFINITY", "1e400",
                    "-1e400", "1e5000")
# Integers outside each integer flag's range (runs in [2, 2^24], horizon in [1, 100000] or
# [1, 20000], seed in [0, 2^64 - 1]).
OUT_OF_RANGE_INTEGERS = {"runs": ("1", "0", "-2", "16777217", "9223372036854775808"),
                         "horizon": ("0", "-1", "100001", "9223372036854775808"),
                         "seed": ("-1", "18446744073709551616", "-0")}
BAD_INTEGER_TEXTS = ("1.0", "1e2", "0x10", "", "abc", " 5", "5 ", "99999999999999999999999",
                     "nan", "inf", "٣", "+-1", "1_0", "2.")
BAD_WORDS = ("", "Lattice", "LATTICE", " lattice", "lattice ", "lattic", "centroid,lattice", "ünï",
             "two sided", "1", "none", "\n", "modulo\t", "-", "авто", "sdr;rm", "*")
SUBNORMAL = 1e-320

# ------------------------------------------------------------------------------------------------
# Requests: the jobs both faces run, as fields (the request layer's names) with their values.

CHOICES = {
    "representative": ("lattice", "centroid"),
    "scheme": ("two-sided", "linear", "modulo", "uncertain", "tracking"),
    "encoder": ("modulo", "linear", "two-sided"),
    "scaling": ("worst", "random"),
    "mse_update": ("sdr", "authors"),
    "decoder_prior": ("prediction", "authors"),
    "schedule": ("fixed", "adaptive"),
    "format": ("csv", "jsonl"),
    "figure_format": ("png", "svg", "pdf"),  # --format of the commands that draw
    "family": ("modulo", "sloped"),
    "rows": ("optimum", "ceiling"),
}
SETTING_FIELDS = ("snr_db", "snr", "px", "pz", "si_correlation")
COEFFICIENT_FIELDS = ("alpha", "beta", "delta", "representative", "normalize")
CONTROL_FIELDS = ("lambda", "sigma_w2", "sigma_z2", "si_correlation", "snr_db", "q", "r")
SIMULATE_OPTIONS = ("encoder", "scaling", "l_range", "reference", "r_range", "mse_update",
                    "decoder_prior")
INTEGER_FIELDS = {"runs", "horizon", "seed"}
RANGE_FIELDS = {"l_range", "r_range"}
FLAG_FIELDS = {"normalize", "details"}
JOB_FIELDS = {
    "sdr": SETTING_FIELDS + COEFFICIENT_FIELDS + ("relative_tolerance",),
    "optimize": SETTING_FIELDS + ("representative",),
    "bounds": CONTROL_FIELDS + COEFFICIENT_FIELDS,
    "horizon": CONTROL_FIELDS + ("representative", "horizon", "schedule"),
    "simulate": CONTROL_FIELDS + COEFFICIENT_FIELDS + SIMULATE_OPTIONS
    + ("scheme", "runs", "horizon", "seed", "target_stderr"),
}
# The jobs whose control flags sweep (a number, a list A,B,C or a range START:STOP:STEP).
SWEEP_JOBS = ("bounds", "horizon")
# Texts no sweep flag accepts (each names the flag): bad ranges, empty list fields, too many points.
BAD_SWEEP_TEXTS = ("0:10:0", "10:0:1", "1,,2", "1:2", "a:b:c", "0:1e9:1", "0:20000:1", ",", "1,",
                   "0:nan:1", "0:inf:1", "1:2:3:4", ":", "1,a")


@dataclass
class Request:
    """A call of a job: its fields, what it must do, and what a refusal must name."""

    job: str
    fields: dict
    expect: str = "ok"  # "ok": must succeed (or meet the numerics' limits), "error", or "either"
    culprits: tuple = ()  # the fields a refusal must name
    note: str = "valid"  # the mutation that made it


def setting_fields(rng, optimized):
    """A valid SNR, P_X and SI quality (sdr, optimize)."""
    fields = {}
    if optimized:
        snr_db = rng.uniform(-10, 40) if rng.random() < 0.9 else rng.uniform(-300, -10)
    else:
        snr_db = rng.uniform(-10, 40) if rng.random() < 0.6 else rng.uniform(-300, 300)
    if rng.random() < 0.2:
        fields["snr"] = from_db(snr_db)
    else:
        fields["snr_db"] = rounded(rng, snr_db)
    px = 1.0
    if rng.random() < 0.5:
        px = log_uniform(rng, 1e-3, 1e3) if rng.random() < 0.8 else log_uniform(rng, 1e-250, 1e250)
        fields["px"] = rounded(rng, px)
        px = fields["px"]
    if optimized:  # P_X/P_Z: mostly -30..30 dB, rarely to 50 dB (the slow end; see KNOWN_SLOW)
        ratio = log_uniform(rng, 1e-3, 1e3) if rng.random() < 0.97 else log_uniform(rng, 1e-5, 1e-3)
    else:
        ratio = log_uniform(rng, 1e-3, 1e3) if rng.random() < 0.7 else log_uniform(rng, 1e-29, 1e29)
    rho = 1 / math.sqrt(1 + ratio)
    if rng.random() < 0.3 and 1e-14 < rho < 1 - 1e-12:
        fields["si_correlation"] = rho
    else:
        fields["pz"] = px * ratio
    return fields


def coefficient_value(rng):
    """A modulo coefficient alpha or beta, mostly of everyday size, up to the 1e6 limit."""
    u = rng.random()
    if u < 0.6:
        return round(rng.uniform(-2, 2), rng.choice((2, 17)))
    if u < 0.75:
        return rng.uniform(-10, 10)
    if u < 0.85:
        return signed(rng, log_uniform(rng, 1e-6, 1e6))
    return rng.choice((0.0, 1.0, -1.0, 0.75, -1.18, 1.6, 1e6, -1e6))


def coefficient_fields(rng, admissible):
    """Valid (alpha, beta, Delta), with E[A^2] <= 1 (or --normalize) when `admissible`."""
    fields = {}
    if admissible and rng.random() < 0.35:  # small enough to need no rescaling
        fields["alpha"], fields["beta"] = rng.uniform(-0.3, 0.3), rng.uniform(-0.3, 0.3)
        fields["delta"] = rng.uniform(0.3, 2)
    else:
        fields["alpha"], fields["beta"] = coefficient_value(rng), coefficient_value(rng)
        u = rng.random()
        fields["delta"] = (log_uniform(rng, 0.3, 20) if u < 0.75 else log_uniform(rng, 0.01, 0.3)
                           if u < 0.9 else log_uniform(rng, 20, 1e6))
        if fields["beta"] == 0 and (fields["alpha"] == 0 or fields["delta"] > 8):
            fields["beta"] = 1.0  # else it sends (almost) nothing: one cell, where f = beta x
        if admissible or rng.random() < 0.3:
            fields["normalize"] = True
    if rng.random() < 0.5:
        fields["representative"] = rng.choice(CHOICES["representative"])
    return fields


def control_fields(rng, optimized):
    """A control setup and SI model (bounds, horizon, simulate), mostly with a steady state."""
    fields = {}
    if rng.random() < 0.5:
        fields["lambda"] = rounded(rng, rng.uniform(-2.5, 2.5))
    if rng.random() < 0.5:
        fields["sigma_w2"] = rounded(rng, log_uniform(rng, 0.01, 100))
    if rng.random() < 0.6:
        fields["snr_db"] = rounded(rng, rng.uniform(-5, 40 if optimized else 60))
    if rng.random() < 0.5:
        fields["q"] = 0.0 if rng.random() < 0.1 else rounded(rng, rng.uniform(0, 20))
    if rng.random() < 0.5:
        fields["r"] = rounded(rng, log_uniform(rng, 0.01, 100))
    u = rng.random()
    if u < 0.3:
        fields["si_correlation"] = rounded(rng, rng.uniform(0.05, 0.995))
    elif u < 0.6:
        fields["sigma_z2"] = rounded(rng, log_uniform(rng, 1e-2, 1e2))
    return fields


def sdr_request(rng):
    """A valid `sdr` job."""
    fields = setting_fields(rng, optimized=False)
    fields.update(coefficient_fields(rng, admissible=False))
    if rng.random() < 0.2:
        fields["relative_tolerance"] = log_uniform(rng, 1e-12, 0.1)
    return Request("sdr", fields)


def optimize_request(rng):
    """A valid `optimize` job."""
    fields = setting_fields(rng, optimized=True)
    if rng.random() < 0.5:
        fields["representative"] = rng.choice(CHOICES["representative"])
    return Request("optimize", fields)


def bounds_request(rng, optimized):
    """A valid `bounds` job: coefficients optimized, or given."""
    fields = control_fields(rng, optimized)
    if optimized:
        if rng.random() < 0.3:
            fields["representative"] = rng.choice(CHOICES["representative"])
    else:
        fields.update(coefficient_fields(rng, admissible=True))
        slow_cells_guard(fields)
    return Request("bounds", fields)


def slow_cells_guard(fields):
    """Keeps Delta >= 0.3 for given coefficients with --sigma-z2: there every fixed-point step
    (bounds) or distinct step (simulate) integrates an SDR, and near the engine's 450 cells in
    play (Delta 0.05) the job takes 4-8 s, beyond the 5 s of a job that optimizes nothing (a
    known slowness, reported; not what this campaign looks for)."""
    if "sigma_z2" in fields and fields.get("delta", 1.0) < 0.3:
        fields["delta"] = 0.3 + fields["delta"]


def horizon_request(rng):
    """A valid `horizon` job (it optimizes the modulo coefficients)."""
    fields = control_fields(rng, optimized=True)
    adaptive = rng.random() < 0.3
    fields["horizon"] = rng.randint(1, 8 if adaptive else 50)
    if adaptive or rng.random() < 0.3:
        fields["schedule"] = "adaptive" if adaptive else "fixed"
    if rng.random() < 0.3:
        fields["representative"] = rng.choice(CHOICES["representative"])
    return Request("horizon", fields)


def factor_range(rng):
    """A valid LOW,HIGH range of factors, as numbers or as the CLI's text with fractions."""
    if rng.random() < 0.2:
        return Text(rng.choice(("1/3,3", "0.5,2", "1,1", "1/2,3/2", " 1/3 , 3 ")))
    low = rng.uniform(0.2, 1)
    return (low, low if rng.random() < 0.1 else rng.uniform(low, 5))


def simulate_request(rng, optimized):
    """A valid `simulate` job with small runs and horizon; the modulo code's coefficients are
    optimized (`optimized`) or given."""
    scheme = rng.choice(("modulo", "uncertain", "tracking")) if optimized else rng.choice(
        CHOICES["scheme"])
    fields = control_fields(rng, optimized)
    fields.update(scheme=scheme, runs=rng.randint(2, 200), horizon=rng.randint(1, 50))
    if rng.random() < 0.3:
        fields["seed"] = rng.choice((0, 1, 2**64 - 1, rng.randrange(2**64)))
    code = {"two-sided": "two-sided", "linear": "linear", "modulo": "modulo"}.get(scheme)
    if scheme in ("uncertain", "tracking"):
        words = ("modulo", "linear") + (("two-sided",) if scheme == "tracking" else ())
        code = rng.choice(words)
        if rng.random() < 0.6 or code != "modulo":
            fields["encoder"] = code
    if scheme == "modulo" and rng.random() < 0.3:
        fields["mse_update"] = rng.choice(CHOICES["mse_update"])
    if scheme == "tracking" and rng.random() < 0.5:
        fields["reference"] = rounded(rng, rng.uniform(-50, 50))
    if scheme in ("uncertain", "tracking") and code != "two-sided":
        for name, chance in (("scaling", 0.4), ("decoder_prior", 0.3)):
            if rng.random() < chance:
                fields[name] = rng.choice(CHOICES[name])
        if rng.random() < 0.4:
            fields["l_range"] = factor_range(rng)
        if scheme == "tracking" and rng.random() < 0.3:
            fields["r_range"] = factor_range(rng)
    if code == "modulo" and not optimized:
        fields.update(coefficient_fields(rng, admissible=True))
        slow_cells_guard(fields)
    elif code == "modulo" and rng.random() < 0.3:
        fields["representative"] = rng.choice(CHOICES["representative"])
    if rng.random() < 0.2:  # stop once the stderr of Jbar_T is this small (runs: the cap)
        fields["target_stderr"] = rounded(rng, log_uniform(rng, 1e-3, 10))
    return Request("simulate", fields)


def uses_modulo_code(fields):
    """True when a simulate job's scheme runs the modulo code."""
    scheme = fields.get("scheme")
    return scheme == "modulo" or (scheme in ("uncertain", "tracking")
                                  and fields.get("encoder", "modulo") == "modulo")


def optimizes(job, fields):
    """True when the job searches an optimum encoder (the 20 s limit applies)."""
    given = any(name in fields for name in ("alpha", "beta", "delta"))
    return (job in ("optimize", "horizon") or (job == "bounds" and not given)
            or (job == "simulate" and uses_modulo_code(fields) and not given))


def edges(low, high, open_low=False, open_high=False):
    """(value, expectation) just inside and just outside both ends of a range."""
    inside_low = math.nextafter(low, math.inf) if open_low else low
    inside_high = math.nextafter(high, -math.inf) if open_high else high
    outside_low = low if open_low else math.nextafter(low, -math.inf)
    outside_high = high if open_high else math.nextafter(high, math.inf)
    return ((inside_low, "ok"), (inside_high, "ok"), (outside_low, "error"),
            (outside_high, "error"))


# The edges of every number field's documented range (README, the request layer). Fields whose
# range depends on another are given with the other set (see boundary_mutation).
EDGES = {
    "snr_db": edges(-300.0, 300.0),
    "snr": edges(1e-30, 1e30),
    "px": edges(1e-300, 1e300),
    "pz": edges(1e-30, 1e30),  # with px = 1: P_Z/P_X within +-300 dB
    "si_correlation": ((1.01e-15, "ok"), (math.nextafter(1.0, 0.0), "ok"), (0.0, "error"),
                       (1.0, "error"), (0.99e-15, "error"), (-0.5, "error")),
    "alpha": edges(-1e6, 1e6),
    "beta": edges(-1e6, 1e6),
    # (an edge Delta can leave the encoder sending nothing: refused when it must be rescaled)
    "delta": ((5e-324, "either"), (1e300, "either"), (0.0, "error"), (-0.0, "error"),
              (-1e-300, "error")),
    "relative_tolerance": edges(1e-13, 0.1),
    "lambda": edges(-1e3, 1e3),
    "sigma_w2": edges(1e-100, 1e100),
    "q": edges(0.0, 1e100),
    "r": edges(1e-100, 1e100),
    "sigma_z2": edges(1e-100, 1e100),
    "reference": ((1e6, "ok"), (-1e6, "ok"), (1e308, "either"), (-1e200, "either")),
    "runs": ((2, "ok"), (1, "error"), (0, "error"), (2**24 + 1, "error"), (-2, "error")),
    "horizon": ((1, "ok"), (0, "error"), (-1, "error"), (100001, "error")),
    "seed": ((0, "ok"), (2**64 - 1, "ok"), (-1, "error"), (2**64, "error")),
    "target_stderr": ((5e-324, "ok"), (1e300, "ok"), (0.0, "error"), (-0.0, "error"),
                      (-1.0, "error"), (math.inf, "error")),
    "l_range": (((1.0, 1.0), "ok"), ((1e-300, 1.0), "ok"), ((0.0, 1.0), "error"),
                ((2.0, 1.0), "error"), ((-1.0, 1.0), "error"), ((1.0, math.inf), "error"),
                ((math.nan, 1.0), "error"), (Text("1/0,3"), "error"), (Text("1,2,3"), "error"),
                (Text("1"), "error"), (Text("a,b"), "error")),
}
EDGES["r_range"] = EDGES["l_range"]
# The optimizer's narrower range (require_optimizable).
OPTIMIZED_EDGES = {
    "snr_db": edges(-300.0, 40.0),
    "snr": edges(1e-30, 1e4),
    # The inside edge P_X/P_Z = 60 dB is left out: one search there takes 15-40 CPU seconds
    # (KNOWN_SLOW), beyond the 20 s limit.
    "pz": ((1e-5, "ok"), (1e30, "ok"), (math.nextafter(1e-6, 0), "error"),
           (math.nextafter(1e30, math.inf), "error")),
    "si_correlation": ((0.999995, "ok"), (0.9999996, "error"), (0.0, "error"), (1.0, "error")),
    # |lambda| = 1000 has a steady state only with P/sigma_Z^2 near 60 dB: the same slow corner.
    "lambda": edges(-1e3, 1e3)[2:],
    # sigma_Z^2 >= 1e-6 P, P the linear scheme's steady state
    "sigma_z2": ((1e100, "ok"), (1e-100, "either"), (math.nextafter(1e-100, 0), "error"),
                 (math.nextafter(1e100, math.inf), "error")),
}
HORIZON_JOB_EDGES = {"horizon": ((1, "ok"), (0, "error"), (20001, "error"), (-5, "error"))}


def field_edges(job, fields, name):
    """The edges of `name` in this job."""
    if job == "horizon" and name in HORIZON_JOB_EDGES:
        return HORIZON_JOB_EDGES[name]
    if optimizes(job, fields) and name in OPTIMIZED_EDGES:
        return OPTIMIZED_EDGES[name]
    return EDGES[name]


def numeric_fields(job, fields):
    """The number-valued fields a mutation may touch: those given, and the always-read ones."""
    readable = [n for n in JOB_FIELDS[job] if n in EDGES or n in INTEGER_FIELDS]
    if job == "simulate":  # options a scheme does not read are refused for that reason
        readable = [n for n in readable if n not in SIMULATE_OPTIONS or n in fields]
    if job in ("simulate", "bounds"):  # one coefficient alone is refused for that reason
        readable = [n for n in readable if n not in ("alpha", "beta", "delta") or n in fields]
    if job in ("sdr", "optimize"):  # one of each pair is given
        readable = [n for n in readable if n not in ("snr_db", "snr", "pz", "si_correlation")
                    or n in fields]
    if job in ("bounds", "simulate", "horizon") and "sigma_z2" in fields:
        readable = [n for n in readable if n != "si_correlation"]
    if "si_correlation" in fields:
        readable = [n for n in readable if n != "sigma_z2"]
    return readable


def bad_value_mutation(rng, request):
    """One number field set to a text no number flag accepts (or a non-finite number)."""
    name = rng.choice(numeric_fields(request.job, request.fields))
    if name in INTEGER_FIELDS:
        bad = Text(rng.choice(BAD_INTEGER_TEXTS + OUT_OF_RANGE_INTEGERS[name]))
    elif name in RANGE_FIELDS:
        bad = Text(rng.choice(("", "1", "1,2,3", "a,b", "1/0,2", "nan,1", "2,1", "0,1", ",",
                               "1;2", "inf,inf", "1,2,", "-1,2")))
    elif request.job in SWEEP_JOBS and name in CONTROL_FIELDS:  # "1,5" is a list there
        bad = Text(rng.choice([t for t in BAD_NUMBER_TEXTS if "," not in t] + list(
            NON_FINITE_TEXTS) + list(BAD_SWEEP_TEXTS)))
    else:
        bad = Text(rng.choice(BAD_NUMBER_TEXTS + NON_FINITE_TEXTS))
    fields = dict(request.fields, **{name: bad})
    return replace(request, fields=fields, expect="error", culprits=(name,),
                   note=f"bad value for {name}")


def boundary_mutation(rng, request):
    """One number field at an edge of its range: just inside (valid) or just outside."""
    name = rng.choice([n for n in numeric_fields(request.job, request.fields)
                       if n in EDGES or n in HORIZON_JOB_EDGES])
    value, expect = rng.choice(field_edges(request.job, request.fields, name))
    fields = dict(request.fields, **{name: value})
    if name == "pz":
        fields["px"] = 1.0
    if name == "px" and "pz" in fields:
        fields["pz"] = value if 1e-300 <= value <= 1e300 else 1.0
    if name in ("alpha", "beta") and request.job != "sdr":
        fields["normalize"] = True  # else E[A^2] > 1 is refused, for another reason
    culprits = (name,) + (("px",) if name == "px" else ())
    return replace(request, fields=fields, expect=expect, culprits=culprits,
                   note=f"{name} at an edge ({expect})")


def conflict_mutations(job, fields):
    """The ways to make a request's fields clash or lack one: (fields, culprits, note)."""
    out = []
    add = lambda changed, culprits, note: out.append((changed, culprits, note))  # noqa: E731
    if job in ("sdr", "optimize"):
        add(dict(fields, snr_db=6.0, snr=4.0), ("snr_db", "snr"), "both SNRs")
        add(dict(fields, pz=0.5, si_correlation=0.9), ("pz", "si_correlation"), "both SI forms")
        add({k: v for k, v in fields.items() if k not in ("snr_db", "snr")}, ("snr_db", "snr"),
            "no SNR")
        add({k: v for k, v in fields.items() if k not in ("pz", "si_correlation")},
            ("pz", "si_correlation"), "no SI")
    if job in ("bounds", "horizon", "simulate"):
        add(dict(fields, sigma_z2=0.125, si_correlation=0.9), ("sigma_z2", "si_correlation"),
            "both SI models")
    if job in ("sdr", "bounds") or (job == "simulate" and uses_modulo_code(fields)):
        for drop in (("alpha",), ("beta",), ("delta",), ("alpha", "beta"), ("beta", "delta")):
            if "alpha" in fields or job == "sdr":
                base = dict(fields, alpha=0.5, beta=0.5, delta=2.0)
                add({k: v for k, v in base.items() if k not in drop},
                    ("alpha", "beta", "delta"), f"coefficients without {'/'.join(drop)}")
        add(dict({k: v for k, v in fields.items() if k not in ("alpha", "beta", "delta")},
                 alpha=0.0, beta=0.0, delta=2.0, normalize=True),
            ("alpha", "beta", "normalize"), "normalize an encoder that sends nothing")
    if job in ("bounds", "simulate"):
        add(dict({k: v for k, v in fields.items() if k not in ("alpha", "beta", "delta")},
                 normalize=True), ("normalize", "alpha", "beta", "delta"),
            "normalize without coefficients")
        add(dict(fields, alpha=0.0, beta=1.6, delta=2.2, normalize=False,
                 representative="lattice"),
            ("alpha", "beta", "normalize"), "inadmissible coefficients (E[A^2] > 1)")
    if job == "horizon":
        add({k: v for k, v in fields.items() if k != "horizon"}, ("horizon",), "no horizon")
    if job == "simulate":
        add({k: v for k, v in fields.items() if k != "scheme"}, ("scheme",), "no scheme")
        fields = {k: v for k, v in fields.items()  # what every scheme reads
                  if k not in SIMULATE_OPTIONS + COEFFICIENT_FIELDS}
        add(dict(fields, scheme="linear", mse_update="sdr"), ("mse_update",),
            "mse_update for the linear scheme")
        add(dict(fields, scheme="modulo", encoder="linear"), ("encoder",),
            "encoder for the modulo scheme")
        add(dict(fields, scheme="two-sided", reference=5.0), ("reference",),
            "reference for Scheme 1")
        add(dict(fields, scheme="uncertain", encoder="two-sided"), ("encoder", "scheme"),
            "the two-sided encoder in Scheme 4")
        add(dict(fields, scheme="modulo", scaling="worst"), ("scaling",),
            "scaling for Scheme 3")
        add(dict(fields, scheme="tracking", encoder="two-sided", l_range=(0.5, 2.0)),
            ("l_range",), "l_range with the two-sided tracking sensor")
        add(dict(fields, scheme="linear", alpha=0.1, beta=0.1, delta=1.0),
            ("alpha", "beta", "delta"), "coefficients for the linear scheme")
        add(dict(fields, scheme="uncertain", r_range=(0.5, 2.0)), ("r_range",),
            "r_range for Scheme 4")
    return out


def conflict_mutation(rng, request):
    """Fields that exclude each other, a partial coefficient triple, a missing required field,
    or an option the job does not read."""
    fields, culprits, note = rng.choice(conflict_mutations(request.job, request.fields))
    return replace(request, fields=fields, expect="error", culprits=culprits, note=note)


def choice_mutation(rng, request):
    """A choice field given an unknown word (or a known one spelled with underscores)."""
    names = [n for n in JOB_FIELDS[request.job] if n in CHOICES]
    if request.job == "simulate":
        names = [n for n in names if n in request.fields or n in ("scheme", "representative")]
    name = rng.choice(names)
    word = rng.choice(BAD_WORDS)
    expect = "error"
    dashed = [w for w in CHOICES[name] if "-" in w]
    if dashed and rng.random() < 0.2:  # "two_sided" reads as "two-sided"
        word, expect = rng.choice(dashed).replace("-", "_"), "either"
    fields = dict(request.fields, **{name: word})
    return replace(request, fields=fields, expect=expect, culprits=(name,),
                   note=f"word {word!r} for {name}")


SPECIAL_NUMBERS = (0.0, -0.0, -1.0, SUBNORMAL, -SUBNORMAL, 1e300, -1e300, 2.0**53 + 1)


def special_value_mutation(rng, request):
    """One number field set to zero, a negative, a subnormal or a huge value: valid for some
    fields, not for others (either way judged by the rules)."""
    name = rng.choice([n for n in numeric_fields(request.job, request.fields)
                       if n not in INTEGER_FIELDS and n not in RANGE_FIELDS])
    value = rng.choice(SPECIAL_NUMBERS)
    fields = dict(request.fields, **{name: value})
    return replace(request, fields=fields, expect="either", culprits=(name,),
                   note=f"{name} = {value!r}")


SHARED_MUTATIONS = (bad_value_mutation, boundary_mutation, conflict_mutation, choice_mutation,
                    special_value_mutation)

# ------------------------------------------------------------------------------------------------
# Cases


@dataclass
class Case:
    """One generated call of a face, with what the judge needs to know about it."""

    index: int
    face: str  # "cli" or "python"
    target: str  # "sdr", "plot sdr", "ModuloSensor.encode", ...
    kind: str  # the case class
    expect: str  # "ok", "error", "either", "io_failure"
    limit: float
    note: str = ""
    argv: list = field(default_factory=list)  # CLI
    files: dict = field(default_factory=dict)  # CLI: name -> Python expression of its content
    folders: tuple = ()  # CLI: folders to make first
    outputs: tuple = ()  # CLI: the paths a success creates
    text_output: str = ""  # CLI: the file holding the main output (empty: stdout)
    stdout_to_full: bool = False
    check: str = ""  # which checks a success gets
    context: dict = field(default_factory=dict)
    culprits: tuple = ()  # flags (CLI) or keywords (Python) a refusal must name
    names_file: str = ""  # CLI: a refusal may name this file instead of a flag
    unknown: str = ""  # CLI: a refusal may name this unknown token instead
    expr: str = ""  # Python: the call
    must: str = ""  # a regression: what the error (or the result) must show, a regex


def render_cli(rng, fields):
    """The flags of `fields`, in a random order, as `--flag value` or `--flag=value`."""
    argv = []
    names = list(fields)
    rng.shuffle(names)
    for name in names:
        value = fields[name]
        if name in FLAG_FIELDS:
            if value:
                argv.append(flag_of(name))
            continue
        text = cli_text(value)
        if rng.random() < 0.3 or text.startswith("-") or text == "":
            argv.append(f"{flag_of(name)}={text}")
        else:
            argv += [flag_of(name), text]
    return argv


def swept(rng, request):
    """The request with its control flags in sweep form (bounds, horizon): a number field
    repeated as a list "v,v" (the same point twice, so the expectation holds), or a valid
    request's SNR as a small range (which may leave the optimizer's range of another field, so
    either outcome); with or without --format. Returns (fields, extra flags, check,
    expectation) or None to leave the request as it is."""
    if request.job not in SWEEP_JOBS or rng.random() > 0.2:
        return None
    fields, expect = dict(request.fields), request.expect
    numbers = [n for n in CONTROL_FIELDS if isinstance(fields.get(n), float)
               and not isinstance(fields.get(n), Text) and math.isfinite(fields[n])]
    if request.expect == "ok" and rng.random() < 0.4:
        start, step = rng.randint(0, 30), rng.choice((1, 5, 10))
        fields["snr_db"] = Text(f"{start}:{start + step}:{step}")  # two points: rows
        expect = "either"
    elif numbers:
        name = rng.choice(numbers)
        fields[name] = Text(f"{cli_text(fields[name])},{cli_text(fields[name])}")
    else:
        return None
    extra, form = [], "csv"
    if rng.random() < 0.5:
        form = rng.choice(CHOICES["format"])
        extra = [f"--format={form}"]
    return fields, extra, f"{request.job}_rows_{form}", expect


def cli_request_case(rng, index, request, kind):
    """A CLI case of a shared job (sdr, optimize, bounds, horizon, simulate)."""
    sweep = swept(rng, request)
    if sweep:
        request = replace(request, fields=sweep[0], expect=sweep[3], note=request.note + ", swept")
    argv = [request.job] + render_cli(rng, request.fields) + (sweep[1] if sweep else [])
    outputs, check = (), "text"
    job = request.job
    if sweep:
        check = sweep[2]
    elif job in ("sdr", "optimize", "bounds", "simulate") and rng.random() < 0.8:
        argv.append("--json")
        check = f"{job}_json"
    elif job == "simulate":
        check = "simulate_csv"
    elif job == "horizon":
        check = "horizon_csv"
    text_output = ""
    if job in ("sdr", "simulate", "horizon") + SWEEP_JOBS and rng.random() < 0.25:
        text_output = output_name(rng, ".csv" if check.endswith("csv") else ".txt")
        argv.append(f"--out={text_output}")
        outputs = (text_output,)
    if job == "horizon" and not sweep and rng.random() < 0.1:
        picture = output_name(rng, rng.choice(PICTURE_EXTENSIONS))
        argv.append(f"--plot={picture}")
        argv += figure_format_flag(rng, picture, "--plot-format")
        outputs += figure_files(picture)
    if job == "simulate" and rng.random() < 0.5:
        argv.append("--quiet")
    limit = OPTIMIZING_LIMIT if optimizes(job, request.fields) else QUICK_LIMIT
    return Case(index, "cli", job, kind, request.expect, limit, note=request.note, argv=argv,
                outputs=outputs, text_output=text_output, check=check, context=context_of(request),
                culprits=tuple(flag_of(c) for c in request.culprits))


def context_of(request):
    """The numbers a check needs from a request (the SDR tolerance, whether it optimized)."""
    fields = request.fields
    context = {"optimized": optimizes(request.job, fields)}
    tolerance = fields.get("relative_tolerance")
    if isinstance(tolerance, float) and math.isfinite(tolerance):
        context["tolerance"] = tolerance
    context["normalized"] = fields.get("normalize") is True
    for name in ("runs", "horizon", "q"):
        value = fields.get(name)
        if isinstance(value, (int, float)) and not isinstance(value, (bool, Text)):
            context[name] = value
    numbers = {k: v for k, v in fields.items() if isinstance(v, float) and math.isfinite(v)}
    px = numbers.get("px", 1.0) if "px" in numbers or "px" not in fields else None
    if px and numbers.get("pz"):
        context["ratio"] = numbers["pz"] / px  # P_Z/P_X
    elif px and 1e-150 < numbers.get("si_correlation", 0) < 1 and "pz" not in fields:
        rho = numbers["si_correlation"]
        context["ratio"] = (1 - rho * rho) / (rho * rho)
    return context


HOSTILE_NAMES = ("a b", "quote'd", 'dquote"d', "semi;colon", "dollar$HOME", "$(touch X)",
                 "`touch X`", "back\\slash", "new\nline", "tab\there", "ünïcödé", "日本語",
                 "-dash", "#hash", "star*", "ques?", "brace{a,b}", "'; system('touch X'); '",
                 '"; system("touch X"); "', "!touch X", "x|touch X", "..dots", "%s%n", "~tilde",
                 "a&b", "set output 'X'", "\\\"; !touch X", "sp  ace ")


PICTURE_EXTENSIONS = tuple("." + f for f in CHOICES["figure_format"])


def figure_files(picture, data_suffix=".csv"):
    """The files a figure whose picture is `picture` writes: picture, data, gnuplot script."""
    stem = re.sub(r"\.(png|svg|pdf)$", "", picture)
    return (picture, stem + data_suffix, stem + ".gp")


def figure_format_flag(rng, picture, flag="--format"):
    """Sometimes --format (--plot-format for a --plot picture) repeating the picture's extension,
    which it must agree with."""
    return [f"{flag}={picture.rsplit('.', 1)[1]}"] if rng.random() < 0.3 else []


def output_name(rng, extension):
    """A file name for an output: plain, or hostile to shells and gnuplot scripts."""
    if rng.random() < 0.5:
        return rng.choice(("out", "result", "x")) + extension
    return rng.choice(HOSTILE_NAMES) + extension


def cli_shared_case(rng, index, cheap):
    """A CLI case of a shared job: valid, or mutated (refused before any work when `cheap`)."""
    request = cheap_or_full_request(rng, cheap)
    request, kind = mutate(rng, request, cheap)
    case = cli_request_case(rng, index, request, kind)
    return case


CHEAP_MAKERS = ((sdr_request, 4), (lambda r: bounds_request(r, False), 2),
                (lambda r: simulate_request(r, False), 3), (optimize_request, 1),
                (horizon_request, 1), (lambda r: bounds_request(r, True), 1),
                (lambda r: simulate_request(r, True), 1))
OPTIMIZING_MAKERS = ((optimize_request, 3), (horizon_request, 2),
                     (lambda r: bounds_request(r, True), 3), (lambda r: simulate_request(r, True), 3))


def cheap_or_full_request(rng, cheap):
    """A valid request of a random shared job: when `cheap`, any job (the mutations keep the
    optimizing ones cheap); else one that optimizes an encoder."""
    makers = CHEAP_MAKERS if cheap else OPTIMIZING_MAKERS
    maker = rng.choices([m for m, _ in makers], [w for _, w in makers])[0]
    return maker(rng)


def mutate(rng, request, cheap):
    """`request` as it is (valid) or mutated; a cheap case of an optimizing job only gets the
    mutations that make it refused before any work, a full one is mostly left valid."""
    optimizing = optimizes(request.job, request.fields)
    if not (cheap and optimizing) and rng.random() < (0.3 if cheap else 0.6):
        return request, "valid"
    for _ in range(20):
        mutation = rng.choice(SHARED_MUTATIONS)
        mutated = mutation(rng, request)
        if not cheap or mutated.expect == "error" or not optimizes(mutated.job, mutated.fields):
            return mutated, mutation.__name__.replace("_mutation", "")
    return bad_value_mutation(rng, request), "bad_value"


def cli_text_form_case(rng, index):
    """A valid sdr job whose numbers are spelled in other decimal forms (+1.5E+01, .5, 5.)."""
    request = sdr_request(rng)
    fields = dict(request.fields)
    for name in ("alpha", "beta", "delta", "snr_db", "px", "pz"):
        value = fields.get(name)
        if isinstance(value, float) and rng.random() < 0.7:
            fields[name] = Text(respelled(rng, value))
    request = replace(request, fields=fields, note="numbers respelled")
    return cli_request_case(rng, index, request, "spelling")


def respelled(rng, value):
    """Another decimal spelling of (nearly) `value` that a strict parser accepts."""
    forms = (f"{value:+.17g}", f"{value:.17E}", f"{value:.17e}".replace("e+", "E+0"), repr(value))
    text = rng.choice(forms)
    if re.fullmatch(r"[+-]?0\.\d+", text) and rng.random() < 0.5:
        text = text.replace("0.", ".", 1)
    if re.fullmatch(r"[+-]?\d+", text):
        text += "."
    return text


def cli_token_case(rng, index, commands):
    """A command with a misspelled flag, a stray word, a flag missing its value, or a repeated
    flag."""
    path = rng.choice([p for p in commands if commands[p]["flags"] - {"--help"}])
    flags = sorted(commands[path]["flags"] - {"--help"})
    argv = list(path)
    u = rng.random()
    if u < 0.35:
        flag = rng.choice(flags)
        token = "--" + flag[2:].replace("-", "_") if "-" in flag[2:] else flag + rng.choice(
            ("x", "s", "-"))
        argv += [token, "1"]
        return Case(index, "cli", " ".join(path), "token", "error", QUICK_LIMIT,
                    note="unknown flag", argv=argv, unknown=token)
    if u < 0.6:
        word = rng.choice(("1", "extra", "-x", "-", "--=1", "fig9"))
        argv += [word]
        return Case(index, "cli", " ".join(path), "token", "error", QUICK_LIMIT,
                    note="stray word", argv=argv, unknown=word)
    valued = sorted(commands[path]["valued"])
    if not valued:
        return cli_token_case(rng, index, commands)
    flag = rng.choice(valued)
    if u < 0.8:
        argv += [flag]
        return Case(index, "cli", " ".join(path), "token", "error", QUICK_LIMIT,
                    note="value missing", argv=argv, culprits=(flag,))
    argv += [f"{flag}=1", f"{flag}=2"]
    return Case(index, "cli", " ".join(path), "token", "error", QUICK_LIMIT,
                note="flag repeated", argv=argv, culprits=(flag,))


def cli_help_case(rng, index, commands):
    """`--help` (or -h) of a command, and the top level's --version."""
    path = rng.choice(list(commands))
    argv = list(path) + [rng.choice(("--help", "-h"))]
    if not path and rng.random() < 0.3:
        argv = ["--version"]
    return Case(index, "cli", " ".join(path) or "(top)", "help", "ok", QUICK_LIMIT, argv=argv,
                check="help")


def csv_content(rows, rng):
    """The text of a batch file from its rows (lists of fields), with random line endings."""
    ending = "\r\n" if rng.random() < 0.2 else "\n"
    text = ending.join(",".join(row) for row in rows)
    return text + (ending if rng.random() < 0.8 else "")


BATCH_COLUMNS = ("snr_db", "pz", "alpha", "beta", "delta")


def batch_rows(rng, count):
    """A header and `count` valid rows of an sdr batch file."""
    header = list(BATCH_COLUMNS) + [c for c in ("px", "representative") if rng.random() < 0.4]
    rng.shuffle(header)
    rows = [header]
    for _ in range(count):
        request = sdr_request(rng)
        values = dict(request.fields)
        px = values.get("px", 1.0)
        values["pz"] = values.get("pz", px * 0.5)
        values["snr_db"] = values.get("snr_db", 10.0)
        values.setdefault("representative", "lattice")
        values["px"] = px
        if "px" not in header:
            values["pz"] = 0.5
        rows.append([cli_text(values[c]) for c in header])
    return rows


def batch_case(rng, index):
    """`sdr --input FILE`: valid files (BOM, quotes, CRLF, blank lines) and broken ones."""
    rows = batch_rows(rng, rng.randint(1, 4))
    name = rng.choice(("points.csv", "in put.csv", "ünï.csv", "p;q.csv"))
    expect, note, culprits = "ok", "valid rows", ()
    u = rng.random()
    flags = []
    if u < 0.1:
        rows[0] = ['"' + c + '"' for c in rows[0]]
        note = "quoted header"
    elif u < 0.15:
        rows.insert(2, [""])
        note = "blank line"
    elif u < 0.25:
        rows[0].append(rng.choice(rows[0]))
        for row in rows[1:]:
            row.append(row[0])
        expect, note = "error", "duplicated column"
    elif u < 0.32:
        rows = rows[:1]
        expect, note = "error", "header only"
    elif u < 0.4:
        missing = rng.choice(BATCH_COLUMNS)
        keep = [i for i, c in enumerate(rows[0]) if c != missing]
        rows = [[row[i] for i in keep] for row in rows]
        expect, note = "error", f"no {missing} column"
    elif u < 0.52:
        row, column = rng.randrange(1, len(rows)), rng.randrange(len(rows[0]))
        bad = rng.choice(BAD_NUMBER_TEXTS + NON_FINITE_TEXTS + ("400", "-1", "0"))
        rows[row][column] = bad if rows[0][column] != "representative" else rng.choice(BAD_WORDS)
        expect, note = "either", f"bad value {bad!r} in column {rows[0][column]}"
    elif u < 0.58:
        rows[-1] = rows[-1][:-1]
        expect, note = "error", "a short row"
    elif u < 0.64:
        rows[1][0] = '"' + rows[1][0]
        expect, note = "error", "unclosed quote"
    elif u < 0.7:
        flag = rng.choice(("--pz", "--snr-db", "--alpha", "--si-correlation", "--snr", "--delta"))
        flags, culprits = [f"{flag}=1"], (flag,)
        expect, note = "error", f"{flag} with --input"
    elif u < 0.74:
        flags = rng.choice((["--px=2"], ["--representative=centroid"], ["--normalize"],
                            ["--relative-tolerance=1e-7"]))
        note = f"{flags[0]} with --input"
    content = repr(csv_content(rows, rng))
    if u >= 0.74:
        content, expect, note = rng.choice((
            ("'\\ufeff' + " + content, "ok", "BOM"),
            ("''", "error", "empty file"),
            ("'\\n\\n  \\n'", "error", "blank lines only"),
            ("'snr_db,pz,alpha,beta,delta\\n' + '1,' * 40000 + '1\\n'", "error", "long line"),
            ("'x' * 70000", "error", "one huge line"),
            ("b'\\xff\\xfe\\x00s\\x00n\\x00r'", "error", "UTF-16 bytes"),
            ("b'snr_db,pz,alpha,beta,delta\\n1,\\x00,1,1,1\\n'", "error", "a NUL byte"),
            ("'snr_db;pz;alpha;beta;delta\\n10;1;0;1;2\\n'", "error", "semicolons"),
            (content.replace("\\n", "\\n\\n"), "ok", "blank lines between rows"),
        ))
    argv = ["sdr", f"--input={name}"] + flags
    json_lines = rng.random() < 0.3
    if json_lines:
        argv.append("--json")
    outputs = ()
    text_output = ""
    if rng.random() < 0.3:
        text_output = output_name(rng, ".csv")
        argv.append(f"--out={text_output}")
        outputs = (text_output,)
    if rng.random() < 0.2:
        argv.remove(f"--input={name}")
        argv += ["--input", name]
    if rng.random() < 0.05:
        argv = ["sdr", "--input=missing.csv"]
        expect, note, outputs, json_lines, name = "error", "no such file", (), False, "missing.csv"
        return Case(index, "cli", "sdr --input", "batch", expect, QUICK_LIMIT, note=note,
                    argv=argv, names_file=name)
    return Case(index, "cli", "sdr --input", "batch", expect, QUICK_LIMIT, note=note, argv=argv,
                files={name: content}, outputs=outputs, text_output=text_output,
                culprits=culprits, names_file=name,
                check="batch_jsonl" if json_lines else "batch_csv",
                context={"rows": sum(row != [""] for row in rows[1:]), **({"tolerance": 1e-7} if
                                                   "--relative-tolerance=1e-7" in flags else {})})


GOOD_GRIDS = ("0", "10", "-10", "40", "0,10", "5,5", "0:10:10", "-10:-5:5", "3:3:1", " 7 ", "12.5")
BAD_GRIDS = ("abc", "", " ", "1:2", "1:0:1", "0:10:0", "0:10:-1", "0:1e7:1", "nan", "inf", ",",
             "1,,2", "50", "-301", "0:40:1e-6", "1:2:3:4", "0x10", "1;2", "1:nan:1", "١", "10,")


def table_case(rng, index, cheap):
    """`table`: small valid grids (one or two optimizations), or refused grids and options."""
    flags = {"snr_db": rng.choice(GOOD_GRIDS), "px_over_pz_db": rng.choice(("0", "10", "-5", "20"))}
    if rng.random() < 0.4:
        flags["representative"] = rng.choice(CHOICES["representative"])
    fmt = rng.choice(CHOICES["format"]) if rng.random() < 0.5 else "csv"
    flags["format"] = fmt
    out = output_name(rng, "." + fmt)
    expect, culprits, note = "ok", (), "valid grid"
    if cheap:
        u = rng.random()
        expect = "error"
        if u < 0.5:
            name = rng.choice(("snr_db", "px_over_pz_db"))
            flags[name] = rng.choice(BAD_GRIDS)
            if name == "px_over_pz_db" and flags[name] == "50":
                flags[name] = "61"  # the SI grid goes to 60 dB
            culprits, note = (name,), f"bad grid {flags[name]!r}"
        elif u < 0.7:
            flags["format"] = rng.choice(BAD_WORDS)
            culprits, note = ("format",), "bad format"
        elif u < 0.8:
            flags["snr_db"], flags["px_over_pz_db"] = "-300:40:0.01", "-10:30:0.001"
            culprits, note = ("snr_db", "px_over_pz_db"), "too many points"
        else:
            out = rng.choice(("", ".", "missing/t.csv", "/", None))
            culprits, note = ("out",), f"bad --out {out!r}"
    argv = ["table"] + render_cli(rng, flags)
    if out is not None:
        argv.append(f"--out={out}")
    if rng.random() < 0.7:
        argv.append("--quiet")
    return Case(index, "cli", "table", "table", expect, OPTIMIZING_LIMIT if not cheap else
                QUICK_LIMIT, note=note, argv=argv, outputs=(out,) if expect == "ok" else (),
                text_output=out if expect == "ok" else "",
                check=f"table_{fmt}", culprits=tuple(flag_of(c) for c in culprits))


def merge_case(rng, index):
    """`merge`: parts that are not parts, damaged, truncated or missing: refused naming the file."""
    name = rng.choice(("part_1", "p 1.part", "ünï.part", "'; touch X"))
    forms = (
        "",
        "t,cost_mean\n1,2\n",
        "modjscc table part | modjscc 0.1.0 | modjscc table --snr-db 0 | format csv | shard 1/1 | "
        "points 1\n# header\n0\tffff\t1,2\n",
        "modjscc table part | " + "x" * rng.randint(0, 40) + "\nchecksum 0\n",
        "modjscc table part | a | b | format csv | shard 2/1 | points 3\nh\nchecksum "
        + "%016x" % rng.getrandbits(64) + "\n",
        "modjscc simulate part | modjscc 0.1.0 | shard 1/1 | runs 3 | horizon 2 | modulo\n"
        "arguments [\"simulate\",\"--out\",\"x\"]\nblock 0\nsummary 3 0x1p+0 0x1p+0\n"
        "checksum " + "%016x" % rng.getrandbits(64) + "\n",
    )
    content = repr(rng.choice(forms)) if rng.random() < 0.8 else repr(
        bytes(rng.getrandbits(8) for _ in range(rng.randint(1, 64))))
    argv = ["merge", name, "--out=merged.csv"]
    if rng.random() < 0.2:
        return Case(index, "cli", "merge", "merge", "error", QUICK_LIMIT, note="no such part",
                    argv=["merge", "missing.part", "--out=merged.csv"], names_file="missing.part")
    return Case(index, "cli", "merge", "merge", "error", QUICK_LIMIT, note="not a valid part",
                argv=argv, files={name: content}, names_file=name)


def plot_case(rng, index, cheap):
    """`plot sdr`: a small valid figure, or refused options."""
    fields = dict(rng.choice(({"si_correlation": rounded(rng, rng.uniform(0.3, 0.99))},
                              {"pz": rounded(rng, log_uniform(rng, 0.01, 10))})))
    if rng.random() < 0.3:
        fields["px"] = rounded(rng, log_uniform(rng, 0.1, 10))
    grid = rng.choice(("0", "10", "0,10", "5", "20"))
    picture = output_name(rng, rng.choice(PICTURE_EXTENSIONS))
    format_flag = figure_format_flag(rng, picture)
    expect, culprits, note = "ok", (), "valid figure"
    if cheap:
        expect = "error"
        u = rng.random()
        if u < 0.3:
            grid, culprits = rng.choice(BAD_GRIDS), ("snr_db",)
        elif u < 0.4:
            picture, culprits = rng.choice(("fig.jpg", "fig", "", "fig.png.txt", "missing/f.png",
                                            ".", "/")), ("out",)
        elif u < 0.5:  # --format disagreeing with the extension, or not a format
            picture = "fig." + rng.choice(CHOICES["figure_format"])
            other = [f for f in CHOICES["figure_format"] if not picture.endswith(f)]
            format_flag, culprits = [f"--format={rng.choice(other + ['jpg', ''])}"], ("format",)
        elif u < 0.65:
            fields.update(pz=0.5, si_correlation=0.9)
            culprits = ("pz", "si_correlation")
        elif u < 0.75:
            fields = {k: v for k, v in fields.items() if k not in ("pz", "si_correlation")}
            culprits = ("pz", "si_correlation")
        else:
            request = bad_value_mutation(rng, Request("optimize", dict(fields)))
            fields, culprits = request.fields, request.culprits
            fields.pop("snr_db", None)
            fields.pop("snr", None)
        note = f"refused: {', '.join(culprits)}"
    argv = ["plot", "sdr"] + render_cli(rng, fields) + [f"--snr-db={grid}", f"--out={picture}"]
    argv += format_flag
    if rng.random() < 0.6:
        argv.append("--quiet")
    return Case(index, "cli", "plot sdr", "plot", expect,
                OPTIMIZING_LIMIT if not cheap else QUICK_LIMIT, note=note, argv=argv,
                outputs=figure_files(picture) if expect == "ok" else (), check="plot",
                culprits=tuple(flag_of(c) for c in culprits))


# Figs. 4-5 (by default --as both): the published panel and the schemes as stated at two
# gain ranges and two SI models.
PANELS_AS_BOTH = ("published", "stated_authors_range", "stated_authors_range_sensor_noise",
                  "stated_caption_range", "stated_caption_range_sensor_noise")
FIGURE_STEMS = {"fig3": ("fig3", "fig3_sensor_noise"),
                "fig4": tuple("fig4_" + p for p in PANELS_AS_BOTH),
                "fig5": tuple("fig5_" + p for p in PANELS_AS_BOTH)}


def reproduce_case(rng, index, cheap):
    """`reproduce figN`: tiny valid runs (fig2 is a fixed grid), or refused options."""
    figure = rng.choice(("fig2", "fig3", "fig4", "fig5"))
    argv, outputs, folders = ["reproduce", figure], (), ()
    expect, culprits, note = "ok", (), "valid figure"
    if figure == "fig2":
        picture = output_name(rng, rng.choice(PICTURE_EXTENSIONS))
        if cheap:
            picture = rng.choice(("fig2.gif", "fig2", "", "missing/f.png"))
            expect, culprits, note = "error", ("out",), f"bad --out {picture!r}"
        argv.append(f"--out={picture}")
        argv += figure_format_flag(rng, picture) if not cheap else []
        outputs = figure_files(picture)
    else:
        folder = rng.choice(("figs", "new/deep/figs", ".", "a b", "$(touch X)", "ünï",
                             "'; !touch X"))
        if folder != "." and rng.random() < 0.3:
            folders = (folder,)
        fields = {"runs": rng.randint(2, 8), "horizon": rng.randint(1, 6)}
        extension = "png"
        if rng.random() < 0.5:
            extension = fields["figure_format"] = rng.choice(CHOICES["figure_format"])
        if cheap:
            u = rng.random()
            expect = "error"
            if u < 0.5:
                name = rng.choice(("runs", "horizon"))
                fields[name] = rng.choice(BAD_INTEGER_TEXTS + OUT_OF_RANGE_INTEGERS[name])
                culprits, note = (name,), f"bad {name}"
            elif u < 0.6:
                fields["figure_format"] = rng.choice(BAD_WORDS)
                culprits, note = ("format",), "bad --format"
            else:
                folder, culprits, note = "plain.txt", ("out",), "--out is a file"
        argv += [a.replace("--figure-format", "--format") for a in render_cli(rng, fields)]
        argv.append(f"--out={folder}")
        outputs = tuple(f"{folder}/{stem}.{ext}" for stem in FIGURE_STEMS[figure]
                        for ext in ("csv", "gp", extension))
    if rng.random() < 0.7:
        argv.append("--quiet")
    files = {"plain.txt": "'text'"} if "--out=plain.txt" in argv else {}
    return Case(index, "cli", f"reproduce {figure}", "reproduce", expect,
                OPTIMIZING_LIMIT if not cheap else QUICK_LIMIT, note=note, argv=argv,
                files=files, folders=folders, outputs=outputs if expect == "ok" else (),
                check="figure", culprits=tuple(flag_of(c) for c in culprits))


def example_case(rng, index):
    """`example`, and `modjscc` alone (the default bounds)."""
    argv = rng.choice((["example"], []))
    return Case(index, "cli", "example" if argv else "(top)", "example", "ok", OPTIMIZING_LIMIT,
                argv=argv, check="text")


def io_failure_case(rng, index):
    """Output to /dev/full, by --out or as stdout: exit 1 with the system's reason."""
    request = rng.choice((sdr_request, lambda r: simulate_request(r, False),
                          lambda r: bounds_request(r, False)))(rng)
    case = cli_request_case(rng, index, request, "io")
    case.argv = [a for a in case.argv if not a.startswith("--out=") and not a.startswith(
        "--plot=")]
    if request.job != "bounds" and rng.random() < 0.5:
        case.argv.append("--out=/dev/full")
    else:
        case.stdout_to_full = True
    return replace(case, expect="io_failure", outputs=(), text_output="",
                   note="output to /dev/full", culprits=())


def path_case(rng, index):
    """A cheap job writing to a hostile file name (or a refused one)."""
    request = rng.choice((sdr_request, lambda r: simulate_request(r, False)))(rng)
    case = cli_request_case(rng, index, request, "path")
    case.argv = [a for a in case.argv if not a.startswith("--out=")]
    name = output_name(rng, rng.choice((".csv", ".txt", "")))
    folders = ()
    if rng.random() < 0.3:
        folder = rng.choice(HOSTILE_NAMES)
        folders, name = (folder,), f"{folder}/{name}"
    case.argv.append(f"--out={name}")
    case = replace(case, outputs=(name,), text_output=name, folders=folders,
                   note=f"--out {name!r}")
    if rng.random() < 0.25:
        bad = rng.choice(("", ".", "missing/x.csv", "/", "a/../../../x"))
        case.argv[-1] = f"--out={bad}"
        case = replace(case, expect="either" if bad == "a/../../../x" else "error", outputs=(),
                       text_output="", culprits=("--out",), note=f"bad --out {bad!r}")
    return case


def ceiling_fields(rng):
    """A valid ceiling setting, in its cheaper part (SNR and P_X/P_Z within +-10 dB)."""
    fields = {"snr_db": rounded(rng, rng.uniform(-10, 10))}
    if rng.random() < 0.5:
        fields["si_correlation"] = rounded(rng, rng.uniform(0.3, 0.95))
    else:
        fields["pz"] = rounded(rng, from_db(rng.uniform(-10, 10)))
    if rng.random() < 0.3:
        fields["pieces"] = rng.choice((1, 3, 7, 129, 4095))
    return fields


def ceiling_case(rng, index, cheap):
    """`ceiling`: a valid search with --json, or refused input naming its flag."""
    fields = ceiling_fields(rng)
    expect, culprits, note, extra = "ok", (), "valid ceiling", ["--json"]
    if cheap:
        expect = "error"
        u = rng.random()
        if u < 0.25:
            fields["pieces"] = rng.choice((0, -1, 4096, "2.5", "x", "1e3"))
            culprits = ("pieces",)
        elif u < 0.45:
            fields["snr_db"] = rng.choice((40.5, 41, 100, -20.5, -300, "nan", "inf"))
            culprits = ("snr_db",)
        elif u < 0.65:
            fields.pop("si_correlation", None)
            fields["pz"] = rng.choice((1e-4, 1e-3 * 0.99, 1e3 * 1.01, 0, -1, "nan"))
            culprits = ("pz",)
        elif u < 0.8:
            fields.pop("pz", None)
            fields["si_correlation"] = rng.choice((0.9996, 0.03, 1, 0, "nan"))
            culprits = ("si_correlation",)
        else:
            extra = [f"--plot={rng.choice(('map.gif', 'map', '', 'missing/m.png'))}"]
            culprits = ("plot",)
        note = f"refused {culprits[0]}"
    argv = ["ceiling"] + [f"{flag_of(k)}={v}" for k, v in fields.items()] + extra
    return Case(index, "cli", "ceiling", "ceiling", expect, QUICK_LIMIT if cheap else
                CEILING_LIMIT, note=note, argv=argv, check="ceiling_json" if not cheap else "",
                culprits=tuple(flag_of(c) for c in culprits))


GAP_TABLE = ("# provenance\nsnr_db,px_over_pz_db,sdr_lattice,sdr_centroid,sdr_ceiling,"
             "gap_lattice_db,gap_centroid_db,power,pieces,best_start,sdr_two_sided,"
             "gap_to_bound_db\n0,0,3,3,3,0,0,1,3,modulo,4,1.2\n10,0,12,12,12,0.001,0.001,1,3,"
             "modulo,22,2.6\n")


def gap_case(rng, index):
    """`plot gap`: a small ceiling table drawn, or a file that is not one refused."""
    name = rng.choice(("gap.csv", "g ap.csv", "ünï.csv", "'; touch X.csv"))
    picture = output_name(rng, rng.choice(PICTURE_EXTENSIONS))
    u = rng.random()
    if u < 0.4:
        return Case(index, "cli", "plot gap", "plot", "ok", OPTIMIZING_LIMIT, note="valid gap",
                    argv=["plot", "gap", f"--table={name}", f"--out={picture}"]
                    + figure_format_flag(rng, picture),
                    files={name: repr(GAP_TABLE)},
                    outputs=figure_files(picture, "_curves.csv"), check="text")
    content = rng.choice(("", "snr_db,sdr\n0,1\n", GAP_TABLE.replace("0.001", "x"),
                          GAP_TABLE.split("\n0,0")[0] + "\n", GAP_TABLE[:-20]))
    return Case(index, "cli", "plot gap", "plot", "error", QUICK_LIMIT, note="not a gap table",
                argv=["plot", "gap", f"--table={name}", f"--out={picture}"],
                files={name: repr(content)}, culprits=("--table",), names_file=name)


# Each CLI class: (name, tier, weight, maker(rng, index, commands)). Tiers: "cheap" (refused, or
# a job of milliseconds), "medium" (one optimization or a small Monte Carlo), "heavy" (a figure).
CLI_CLASSES = (
    ("shared", "cheap", 40, lambda rng, i, c: cli_shared_case(rng, i, True)),
    ("spelling", "cheap", 4, lambda rng, i, c: cli_text_form_case(rng, i)),
    ("token", "cheap", 8, cli_token_case),
    ("help", "cheap", 3, cli_help_case),
    ("batch", "cheap", 12, lambda rng, i, c: batch_case(rng, i)),
    ("table", "cheap", 5, lambda rng, i, c: table_case(rng, i, True)),
    ("plot", "cheap", 3, lambda rng, i, c: plot_case(rng, i, True)),
    ("merge", "cheap", 2, lambda rng, i, c: merge_case(rng, i)),
    ("ceiling", "cheap", 2, lambda rng, i, c: ceiling_case(rng, i, True)),
    ("gap", "cheap", 1, lambda rng, i, c: gap_case(rng, i)),
    ("reproduce", "cheap", 3, lambda rng, i, c: reproduce_case(rng, i, True)),
    ("path", "cheap", 8, lambda rng, i, c: path_case(rng, i)),
    ("io", "cheap", 3, lambda rng, i, c: io_failure_case(rng, i)),
    ("shared", "medium", 30, lambda rng, i, c: cli_shared_case(rng, i, False)),
    ("table", "medium", 4, lambda rng, i, c: table_case(rng, i, False)),
    ("example", "medium", 2, lambda rng, i, c: example_case(rng, i)),
    ("plot", "heavy", 3, lambda rng, i, c: plot_case(rng, i, False)),
    ("reproduce", "heavy", 3, lambda rng, i, c: reproduce_case(rng, i, False)),
    ("ceiling", "heavy", 1, lambda rng, i, c: ceiling_case(rng, i, False)),
)

# ------------------------------------------------------------------------------------------------
# Python cases

# The module's functions and classes: (constructor keywords, call keywords, broadcasts).
PY_CALLS = {
    "power": ((), ("alpha", "beta", "delta", "representative"), True),
    "unit_power": ((), ("alpha", "beta", "delta", "representative"), True),
    "from_db": ((), ("db",), True),
    "to_db": ((), ("ratio",), True),
    "table": ((), ("snr_db", "px_over_pz_db", "si_correlation", "representative", "path"), True),
    "table_grid": ((), ("representative", "path"), False),
    "table_rows": ((), ("representative", "path"), False),
    "riccati": ((), ("lambda", "q", "r", "horizon", "terminal_q"), False),
    "posterior_mean": ((), ("b", "y", "alpha", "beta", "delta", "snr_db", "prior_mean",
                            "prior_variance", "pz", "p_enc", "representative"), True),
    "ModuloSensor.encode": (("alpha", "beta", "delta", "representative"), ("x", "p_enc"), True),
    "ModuloController.decode": (("alpha", "beta", "delta", "snr_db", "representative", "snr"),
                                ("b", "y", "prior_mean", "prior_variance", "pz", "p_enc"), True),
    "LinearSensor.encode": ((), ("x", "p_enc"), True),
    "LinearController.decode": (("snr_db", "snr"), ("b", "y", "prior_mean", "prior_variance",
                                                    "pz", "p_enc"), True),
    "LinearController.filtered_variance": (("snr_db", "snr"), ("prior_variance", "pz", "p_enc"),
                                           True),
    "TwoSidedSensor.encode": ((), ("x", "y", "prior_mean", "prior_variance", "pz"), True),
    "TwoSidedController.decode": (("snr_db", "snr"), ("b", "y", "prior_mean", "prior_variance",
                                                      "pz"), True),
    "TwoSidedController.filtered_variance": (("snr_db", "snr"), ("prior_variance", "pz"), True),
}
PY_CALLS["posterior_moments"] = PY_CALLS["posterior_mean"]
PY_CALLS["ModuloController.moments"] = PY_CALLS["ModuloController.decode"]
PY_JOBS = {"sdr": True, "optimize": True, "bounds": True, "horizon": False, "simulate": False}
# Fields of the per-sample calls: (valid value maker, edges).
SAMPLE_VALUES = {
    "x": lambda rng: rng.uniform(-5, 5) if rng.random() < 0.9 else signed(rng, log_uniform(
        rng, 1, 1e6)),
    "prior_variance": lambda rng: log_uniform(rng, 1e-3, 1e3),
    "p_enc": lambda rng: log_uniform(rng, 1e-3, 1e3),
    "db": lambda rng: rng.uniform(-300, 300),
    "ratio": lambda rng: log_uniform(rng, 1e-300, 1e300),
    "px_over_pz_db": lambda rng: rng.uniform(-10, 30),
}
for _name in ("b", "y", "prior_mean"):
    SAMPLE_VALUES[_name] = SAMPLE_VALUES["x"]
SAMPLE_EDGES = {
    "x": ((0.0, "ok"), (1e308, "either"), (-1e308, "either"), (SUBNORMAL, "ok"),
          (math.nan, "error"), (math.inf, "error"), (-math.inf, "error")),
    "prior_variance": ((SUBNORMAL, "either"), (1e308, "either"), (0.0, "error"), (-1.0, "error"),
                       (math.nan, "error"), (math.inf, "error")),
    "db": ((300.0, "ok"), (-300.0, "ok"), (1e5, "either"), (-1e5, "either"), (math.nan, "error"),
           (math.inf, "error")),
    "ratio": ((1e-300, "ok"), (1e300, "ok"), (SUBNORMAL, "either"), (0.0, "either"),
              (-1.0, "error"), (math.nan, "error"), (math.inf, "error")),
    "px_over_pz_db": ((-10.0, "ok"), (30.0, "ok"), (math.nextafter(30.0, 99), "error"),
                      (-11.0, "error"), (math.nan, "error")),
}
for _name in ("b", "y", "prior_mean"):
    SAMPLE_EDGES[_name] = SAMPLE_EDGES["x"]
SAMPLE_EDGES["p_enc"] = SAMPLE_EDGES["prior_variance"]


REQUIRED_SAMPLE_FIELDS = {"b", "y", "x", "db", "ratio", "px_over_pz_db"}
SHIPPED_TABLES = (str(REPO / "data" / "optimum_lattice.csv"),
                  str(REPO / "data" / "optimum_centroid.csv"))


def riccati_fields(rng):
    """The scalar riccati(): a plant and weights, and half of the time a horizon (and then maybe
    a terminal weight)."""
    magnitude = rng.uniform(0, 5) if rng.random() < 0.9 else log_uniform(rng, 1e-3, 1e3)
    fields = {"lambda": rounded(rng, signed(rng, magnitude))}
    for name in ("q", "r"):
        if rng.random() < 0.8:
            fields[name] = rounded(rng, log_uniform(rng, 1e-3, 1e3))
    if "q" in fields and rng.random() < 0.1:
        fields["q"] = 0.0
    if rng.random() < 0.5:
        fields["horizon"] = rng.randint(1, 300)
        if rng.random() < 0.5:
            fields["terminal_q"] = rounded(rng, log_uniform(rng, 1e-3, 1e3))
    return fields


def sample_fields(rng, names):
    """Valid values for the fields `names` of a per-sample call or a Python-only function."""
    fields = {}
    coefficients = coefficient_fields(rng, admissible=False)
    coefficients.pop("normalize", None)
    for name in names:
        if name in coefficients:
            fields[name] = coefficients[name]
        elif name == "pz":
            fields[name] = rounded(rng, log_uniform(rng, 1e-3, 1e3))
        elif name in SAMPLE_VALUES and (name in REQUIRED_SAMPLE_FIELDS or rng.random() < 0.85):
            fields[name] = rounded(rng, SAMPLE_VALUES[name](rng))
    if "snr" in names:  # a controller: snr_db, or snr linear
        snr_db = rng.uniform(-10, 40)
        fields.update({"snr": from_db(snr_db)} if rng.random() < 0.2 else
                      {"snr_db": rounded(rng, snr_db)})
    elif "snr_db" in names:  # posterior_*, table
        fields["snr_db"] = rounded(rng, rng.uniform(-10, 40))
    if "si_correlation" in names and rng.random() < 0.3:  # table: the SI as rho_c instead
        del fields["px_over_pz_db"]
        fields["si_correlation"] = rounded(rng, rng.uniform(0.31, 0.9995))
    if "terminal_q" in names:
        fields.update(riccati_fields(rng))
    if "path" in names and rng.random() < 0.2:
        fields["path"] = rng.choice(SHIPPED_TABLES)
    return fields


TABLE_SNR_EDGES = ((-10.0, "ok"), (40.0, "ok"), (math.nextafter(40.0, 99), "error"),
                   (-10.5, "error"), (math.nan, "error"), (math.inf, "error"))
SAMPLE_SNR_EDGES = ((-300.0, "ok"), (300.0, "ok"), (1e5, "either"), (-1e5, "either"),
                    (math.nan, "error"), (math.inf, "error"))
# table(si_correlation=...): rho_c inside (0, 1) whose P_X/P_Z = rho_c^2/(1 - rho_c^2) lies in
# the grid's [-10, 30] dB (rho_c in [0.3015, 0.99950]), or outside either.
TABLE_SI_CORRELATION_EDGES = ((0.302, "ok"), (0.9995, "ok"), (0.301, "error"),
                              (0.9996, "error"), (0.0, "error"), (1.0, "error"),
                              (math.nan, "error"))
# riccati(): its own horizon range (the other fields have the control setup's ranges, EDGES).
RICCATI_EDGES = {"horizon": ((1, "ok"), (100000, "ok"), (0, "error"), (1000001, "error"),
                             (-3, "error")),
                 "terminal_q": edges(0.0, 1e100)}


def python_sample_edges(target, name):
    """The edges of a field of a per-sample call or a Python-only function."""
    if name in SAMPLE_EDGES:
        return SAMPLE_EDGES[name]
    if target == "riccati" and name in RICCATI_EDGES:
        return RICCATI_EDGES[name]
    if target == "table" and name == "si_correlation":
        return TABLE_SI_CORRELATION_EDGES
    if name == "snr_db":
        return TABLE_SNR_EDGES if target == "table" else SAMPLE_SNR_EDGES
    if name == "pz":
        return SAMPLE_EDGES["prior_variance"]
    return EDGES[name]


# Python-only type mutations of a number argument: (source, expectation when it broadcasts,
# expectation when it does not).
TYPE_MUTATIONS = (
    ("'10'", "error", "error"), ("'abc'", "error", "error"), ("''", "error", "error"),
    ("None", "either", "either"), ("True", "either", "either"), ("False", "either", "either"),
    ("2**70", "either", "either"), ("2**1100", "error", "error"), ("-2**1100", "error", "error"),
    ("1+2j", "error", "error"), ("{}", "error", "error"), ("b'1'", "error", "error"),
    ("[]", "either", "error"), ("[[1.0], [2.0, 3.0]]", "error", "error"),
    ("np.array(['a', 'b'])", "error", "error"), ("np.array([1+1j])", "error", "error"),
    ("np.float32('nan')", "error", "either"), ("np.int64(3)", "either", "either"),
    ("np.array(1.5)", "either", "either"), ("object()", "error", "error"),
    ("np.array([], dtype=np.float64)", "either", "error"), ("(1.0, 2.0)", "either", "error"),
    ("__import__('fractions').Fraction(1, 3)", "either", "either"),
    ("__import__('decimal').Decimal('1.5')", "either", "either"),
)


def type_mutation(rng, call):
    """A number argument of another type: str, None, bool, huge int, complex, list, ndarray."""
    names = [n for n in call.fields if n not in CHOICES and n not in FLAG_FIELDS
             and n not in ("path", "scheme")]
    if not names:
        return python_choice_mutation(rng, call)
    name = rng.choice(names)
    source, if_broadcast, if_scalar = rng.choice(TYPE_MUTATIONS)
    broadcasts = call.broadcasts and name not in call.ctor_names
    expect = if_broadcast if broadcasts else if_scalar
    if name in RANGE_FIELDS:  # (low, high) or "LOW,HIGH": sequences and texts may be fine
        expect = "either"
    fields = dict(call.fields, **{name: PyCode(source)})
    return replace(call, fields=fields, expect=expect, culprits=(name,),
                   note=f"{name} = {source}")


def array_value(rng, value, shape, nan_at=None):
    """Source of an ndarray (or a list) of `shape` filled around `value`, maybe with one NaN."""
    count = math.prod(shape)
    items = [value * (1 - 1e-3 * k) for k in range(count)]  # inside the range of `value`
    if nan_at is not None:
        items[nan_at % count] = math.nan
    flat = "[" + ", ".join(py_literal(float(v)) for v in items) + "]"
    if len(shape) == 1 and rng.random() < 0.3 and nan_at is None:
        return PyCode(flat)
    return PyCode(f"np.array({flat}).reshape({shape})")


def broadcast_mutation(rng, call):
    """Numbers given as arrays: broadcast shapes, clashing shapes, or a NaN inside."""
    names = [n for n in call.fields if isinstance(call.fields[n], (float, int))
             and not isinstance(call.fields[n], bool) and n not in call.ctor_names
             and n not in INTEGER_FIELDS]
    if not call.broadcasts or not names:
        return type_mutation(rng, call)
    rng.shuffle(names)
    first = names[0]
    fields = dict(call.fields)
    u = rng.random()
    if u < 0.5 or len(names) < 2:
        shape = rng.choice(((3,), (2, 1), (1, 2), (2, 2), (1,)) if not call.optimizing else
                           ((2,), (1,)))
        fields[first] = array_value(rng, float(fields[first]), shape)
        if len(names) > 1 and rng.random() < 0.5:
            fields[names[1]] = array_value(rng, float(fields[names[1]]), (2,))
            if shape == (3,):
                return replace(call, fields=fields, expect="error", culprits=(first, names[1]),
                               note=f"{first} and {names[1]} of clashing shapes")
        return replace(call, fields=fields, expect="ok", note=f"{first} as an array")
    if u < 0.8:
        fields[first] = array_value(rng, float(fields[first]), (3,), nan_at=rng.randrange(3))
        return replace(call, fields=fields, expect="error", culprits=(first,),
                       note=f"{first} with a NaN inside")
    fields[first] = array_value(rng, float(fields[first]), (3,))
    fields[names[1]] = array_value(rng, float(fields[names[1]]), (2,))
    return replace(call, fields=fields, expect="error", culprits=(first, names[1]),
                   note=f"{first} and {names[1]} of clashing shapes")


@dataclass
class Call:
    """A Python call: a function (or a class and its method) with its fields."""

    target: str
    fields: dict
    ctor_names: tuple = ()
    broadcasts: bool = True
    expect: str = "ok"
    culprits: tuple = ()
    note: str = "valid"
    optimizing: bool = False


def call_of_request(request):
    """The Python call of a shared job's request."""
    return Call(request.job, dict(request.fields), (), PY_JOBS[request.job], request.expect,
                request.culprits, request.note, optimizes(request.job, request.fields))


def python_value_mutation(rng, call):
    """A per-sample (or Python-only function's) field at an edge, or given a bad text."""
    names = [n for n in call.fields if n not in CHOICES and n != "path"]
    if not names:
        return type_mutation(rng, call)
    name = rng.choice(names)
    if rng.random() < 0.2:
        fields = dict(call.fields, **{name: Text(rng.choice(BAD_NUMBER_TEXTS))})
        return replace(call, fields=fields, expect="error", culprits=(name,),
                       note=f"{name} as a str")
    value, expect = rng.choice(python_sample_edges(call.target, name))
    fields = dict(call.fields, **{name: value})
    if name == "snr_db" and "snr" in fields:
        del fields["snr"]
    return replace(call, fields=fields, expect=expect, culprits=(name,),
                   note=f"{name} = {py_literal(value)} ({expect})")


def python_choice_mutation(rng, call):
    """The representative (or the table's path) given a bad word or a wrong type."""
    ctor, names, _ = PY_CALLS.get(call.target, ((), JOB_FIELDS.get(call.target, ()), True))
    if "representative" in ctor + names:
        word = rng.choice(BAD_WORDS + (PyCode("1"), PyCode("None"), PyCode("b'lattice'"),
                                       PyCode("['lattice']")))
        fields = dict(call.fields, representative=word)
        return replace(call, fields=fields, expect="error", culprits=("representative",),
                       note=f"representative = {py_literal(word)}")
    return python_value_mutation(rng, call)


def python_path_mutation(rng, call):
    """A coefficient table read from a path that is not one."""
    path = rng.choice(("/nonexistent/table.csv", "/", str(REPO / "README.md"),
                       str(Path(__file__).resolve()), "", PyCode("123"), PyCode("b'/x'"),
                       str(REPO / "data" / "optimum_centroid.csv"), "/dev/null"))
    expect = "ok" if str(path).endswith("optimum_centroid.csv") else "either"
    return replace(call, fields=dict(call.fields, path=path), expect=expect, culprits=("path",),
                   note=f"path = {py_literal(path)}")


def python_si_mutation(rng, call):
    """table(): the SI given twice (px_over_pz_db and si_correlation), or not at all."""
    fields = dict(call.fields)
    if rng.random() < 0.5:
        fields.setdefault("px_over_pz_db", 10.0)
        fields.setdefault("si_correlation", 0.9)
        note = "both px_over_pz_db and si_correlation"
    else:
        fields.pop("px_over_pz_db", None)
        fields.pop("si_correlation", None)
        note = "neither px_over_pz_db nor si_correlation"
    return replace(call, fields=fields, expect="error",
                   culprits=("px_over_pz_db", "si_correlation"), note=note)


def python_case(rng, index, kind):
    """A Python case of class `kind`: a shared job or a Python-only function, maybe mutated."""
    if kind in ("job", "job_medium"):
        request = cheap_or_full_request(rng, kind == "job")
        if request.job == "sdr" and rng.random() < 0.3:
            request.fields["details"] = True
        request, mutation = mutate(rng, request, kind == "job")
        call = call_of_request(request)
        if mutation == "valid" and rng.random() < 0.4 and not (kind == "job" and call.optimizing):
            call = (type_mutation if rng.random() < 0.5 else broadcast_mutation)(rng, call)
    else:
        target = rng.choice(sorted(PY_CALLS))
        ctor, names, broadcasts = PY_CALLS[target]
        call = Call(target, sample_fields(rng, ctor + names), ctor, broadcasts)
        mutations = [python_value_mutation, type_mutation, broadcast_mutation,
                     python_choice_mutation]
        if target in ("table", "table_grid", "table_rows"):
            mutations.append(python_path_mutation)
        if target == "table":
            mutations.append(python_si_mutation)
        if rng.random() < 0.75:
            call = rng.choice(mutations)(rng, call)
        if "." in target and rng.random() < 0.1 and set(call.culprits) <= set(ctor):
            call = attribute_call(rng, call)  # a property of the object, or its repr()
    limit = OPTIMIZING_LIMIT if call.optimizing else QUICK_LIMIT
    if call.optimizing and "np.array" in str(call.fields):
        limit *= 2  # one search per element: the broadcast makes (at most) two
    return Case(index, "python", call.target, kind, call.expect, limit, note=call.note,
                expr=python_expression(call), check=call.target,
                context=context_of(Request(call.target, call.fields)) if call.target in PY_JOBS
                else {"representative": call.fields.get("representative", "lattice")},
                culprits=tuple(keyword_of(c) for c in call.culprits))


def python_expression(call):
    """The source of a call: modjscc.f(...), modjscc.Class(...).method(...), a property of an
    object, or its repr()."""
    def arguments(names):
        given = [n for n in names if n in call.fields]
        return ", ".join(f"{keyword_of(n)}={py_literal(call.fields[n])}" for n in given)

    if "." not in call.target:
        return f"modjscc.{call.target}({arguments(call.fields)})"
    cls, member = call.target.split(".")
    instance = f"modjscc.{cls}({arguments(call.ctor_names)})"
    if member == "__repr__":
        return f"repr({instance})"
    if member in PY_ATTRIBUTES[cls]:
        return f"{instance}.{member}"
    return f"{instance}.{member}({arguments(n for n in call.fields if n not in call.ctor_names)})"


# The properties of the per-sample classes (and __repr__, which all have).
PY_ATTRIBUTES = {
    "ModuloSensor": ("alpha", "beta", "delta", "representative", "power"),
    "ModuloController": ("alpha", "beta", "delta", "representative", "power", "snr", "snr_db"),
    "LinearSensor": (),
    "LinearController": ("snr", "snr_db"),
    "TwoSidedSensor": (),
    "TwoSidedController": ("snr", "snr_db"),
}


def attribute_call(rng, call):
    """The call turned into a property of its object, or its repr()."""
    cls = call.target.split(".")[0]
    member = rng.choice(PY_ATTRIBUTES[cls] + ("__repr__",))
    return replace(call, target=f"{cls}.{member}")


def python_ceiling_case(rng, index):
    """modjscc.ceiling(...): a valid search (cheaper settings), or a refused keyword."""
    fields = ceiling_fields(rng)
    expect, culprits, note = "ok", (), "valid ceiling"
    if rng.random() < 0.7:
        name, value = rng.choice((("pieces", 0), ("pieces", 2.5), ("snr_db", 41.0),
                                  ("snr_db", float("nan")), ("px", -1.0)))
        fields[name] = value
        expect, culprits, note = "error", (name,), f"{name} = {value!r}"
    call = Call("ceiling", fields, (), False, expect, culprits, note, expect == "ok")
    return Case(index, "python", "ceiling", "ceiling", expect,
                CEILING_LIMIT if expect == "ok" else QUICK_LIMIT, note=note,
                expr=python_expression(call), check="ceiling", context={},
                culprits=tuple(keyword_of(c) for c in culprits))


# riccati(A, B, Q, R)'s refused arguments: (argument, source).
RICCATI_MATRIX_ERRORS = (
    ("A", "np.eye(3)"), ("A", "[[1.0, 2.0]]"), ("A", "[[float('nan'), 0.0], [0.0, 1.0]]"),
    ("A", "[[1e4, 0.0], [0.0, 1.0]]"), ("A", "'A'"), ("A", "[[2.0, 0.0], [0.0, 3.0]]"),
    ("B", "[1.0, 0.0, 0.0]"), ("B", "[[1.0, 0.0]]"), ("B", "[float('inf'), 0.0]"),
    ("Q", "[[1.0, 0.5], [0.0, 1.0]]"), ("Q", "-np.eye(2)"), ("Q", "[[1.0, 2.0], [2.0, 1.0]]"),
    ("Q", "np.array([['a', 'b'], ['c', 'd']])"), ("R", "0.0"), ("R", "-1.0"),
    ("R", "[1.0, 2.0]"), ("R", "'1'"), ("R", "float('nan')"),
)


def python_riccati_matrix_case(rng, index):
    """modjscc.riccati(A, B, Q, R): Scheme 5's integral-action model, a random 2x2 system (which
    may have no steady state), or a refused argument (the unstabilizable A = diag(2, 3) with
    B = (1, 0) included)."""
    lam = rounded(rng, rng.uniform(-3, 3))
    q, R = (rounded(rng, log_uniform(rng, 1e-2, 1e2)) for _ in range(2))
    args = {"A": repr([[lam, 0.0], [-1.0, 1.0]]), "B": rng.choice(("[1.0, 0.0]", "[[1.0], [0.0]]")),
            "Q": repr([[q, 0.0], [0.0, q]]), "R": rng.choice((repr(R), f"[[{R!r}]]"))}
    expect, culprits, note = "ok", (), "integral-action model"
    if rng.random() < 0.3:
        args["A"] = repr([[rounded(rng, rng.uniform(-3, 3)) for _ in range(2)] for _ in range(2)])
        args["B"] = repr([rounded(rng, rng.uniform(-2, 2)) for _ in range(2)])
        expect, note = "either", "a random system"
    if rng.random() < 0.4:
        name, source = rng.choice(RICCATI_MATRIX_ERRORS)
        if source == "[[2.0, 0.0], [0.0, 3.0]]":
            args["B"] = "[1.0, 0.0]"
        args[name] = source
        expect, culprits, note = "error", (name,), f"{name} = {source}"
    expr = f"modjscc.riccati({args['A']}, {args['B']}, {args['Q']}, {args['R']})"
    return Case(index, "python", "riccati", "riccati_matrix", expect, QUICK_LIMIT, note=note,
                expr=expr, check="riccati", context={}, culprits=culprits)


PYTHON_CLASSES = (
    ("job", "cheap", 45, lambda rng, i, c: python_case(rng, i, "job")),
    ("riccati_matrix", "cheap", 4, lambda rng, i, c: python_riccati_matrix_case(rng, i)),
    ("ceiling", "medium", 1, lambda rng, i, c: python_ceiling_case(rng, i)),
    ("sample", "cheap", 55, lambda rng, i, c: python_case(rng, i, "sample")),
    ("job_medium", "medium", 20, lambda rng, i, c: python_case(rng, i, "job_medium")),
)

# ------------------------------------------------------------------------------------------------
# Checks of results (shared by both faces; plain dicts and lists of numbers)

DOCUMENTED_NULLS = {"predicted_cost", "two_sided_steady_cost", "linear_steady_cost"}
SDR_JSON_KEYS = ("snr_db", "px", "pz", "representative", "alpha", "beta", "delta", "power",
                 "admissible", "sdr", "sdr_db", "distortion", "error_estimate", "sdr_linear",
                 "sdr_two_sided", "sdr_no_si")
OPTIMIZE_JSON_KEYS = ("snr_db", "px", "pz", "representative", "alpha", "beta", "delta", "power",
                      "sdr", "sdr_db", "linear", "sdr_linear", "sdr_two_sided", "evaluations",
                      "status")
BOUNDS_JSON_KEYS = ("S", "L", "two_sided", "linear", "modulo", "impossibility", "achievable")
SIMULATE_JSON_KEYS = ("scheme", "runs", "horizon", "cost_mean", "cost_stderr", "predicted_cost",
                      "prediction", "channel_power", "seed")
STATUSES = ("converged", "roundoff_limited", "max_evaluations")


def non_finite(value, path=""):
    """The paths of the non-finite numbers in `value` (and of nulls where a number is meant)."""
    if isinstance(value, bool) or isinstance(value, str):
        return []
    if isinstance(value, float):
        return [] if math.isfinite(value) else [f"{path} = {value}"]
    if value is None:
        return [] if path.split(".")[-1].split("[")[0] in DOCUMENTED_NULLS else [f"{path} = null"]
    if isinstance(value, dict):
        return [p for k, v in value.items() for p in non_finite(v, f"{path}.{k}" if path else k)]
    if isinstance(value, list):
        return [p for i, v in enumerate(value) for p in non_finite(v, f"{path}[{i}]")]
    return []


def above(value, bound, slack=SLACK):
    """value >= bound up to the relative slack."""
    return value >= bound - slack * abs(bound)


def below(value, bound, slack=SLACK):
    """value <= bound up to the relative slack."""
    return value <= bound + slack * abs(bound)


def keys_problems(report, keys, exact=True):
    """The documented keys a report lacks (or has beyond them, when `exact`)."""
    missing = [k for k in keys if k not in report]
    extra = [k for k in report if k not in keys] if exact else []
    problems = []
    if missing:
        problems.append(("documented key missing", f"no {', '.join(missing)}"))
    if extra:
        problems.append(("undocumented key", f"also {', '.join(extra)}"))
    return problems


def check_sdr(row, context):
    """docs/model.md: for an admissible encoder 1 + P_X/P_Z <= SDR <= (1 + P_X/P_Z)(1 + SNR)."""
    problems = []
    try:
        ratio, snr = row["px"] / row["pz"], from_db(row["snr_db"])
        low, high = 1 + ratio, (1 + ratio) * (1 + snr)
        slack = max(SLACK, context.get("tolerance", 0.0))
        if row["admissible"] != (row["power"] <= 1):
            problems.append(("admissible disagrees with power", f"power {row['power']!r}, "
                             f"admissible {row['admissible']!r}"))
        if not (above(row["sdr_two_sided"], high, 1e-9) and below(row["sdr_two_sided"], high,
                                                                    1e-9)):
            problems.append(("sdr_two_sided is not (1 + P_X/P_Z)(1 + SNR)",
                             f"{row['sdr_two_sided']!r} vs {high!r}"))
        if row["power"] <= 1 and not (above(row["sdr"], low, slack)
                                      and below(row["sdr"], high, slack)):
            problems.append(("SDR outside [1 + P_X/P_Z, (1 + P_X/P_Z)(1 + SNR)]",
                             f"sdr {row['sdr']!r} not in [{low!r}, {high!r}]"))
        if not (above(row["sdr_linear"], low) and below(row["sdr_linear"], high)):
            problems.append(("sdr_linear outside the bounds of docs/model.md", f"{row['sdr_linear']!r}"))
        if row["power"] < 0 or row["error_estimate"] < 0:
            problems.append(("negative power or error estimate", repr(row)))
    except (KeyError, TypeError, ZeroDivisionError) as error:
        problems.append(("malformed sdr report", f"{type(error).__name__}: {error}"))
    return problems


def check_optimum(row):
    """optimize: sdr_linear <= SDR <= sdr_two_sided, E[A^2] <= 1 re-checked, beta >= 0."""
    problems = []
    try:
        if not above(row["sdr"], row["sdr_linear"]):
            problems.append(("optimum below the linear scheme",
                             f"sdr {row['sdr']!r} < sdr_linear {row['sdr_linear']!r}"))
        if not below(row["sdr"], row["sdr_two_sided"]):
            problems.append(("optimum above the two-sided bound",
                             f"sdr {row['sdr']!r} > {row['sdr_two_sided']!r}"))
        if row["power"] > 1 + POWER_SLACK:
            problems.append(("optimum not admissible", f"power {row['power']!r}"))
        if row["beta"] < 0:
            problems.append(("optimum not canonical (beta < 0)", f"beta {row['beta']!r}"))
        if row["status"] not in STATUSES:
            problems.append(("search status", f"status {row['status']!r}"))
    except (KeyError, TypeError) as error:
        problems.append(("malformed optimize report", f"{type(error).__name__}: {error}"))
    return problems


CEILING_JSON_KEYS = ("snr_db", "px", "pz", "sdr", "sdr_db", "sdr_error_estimate", "power",
                     "sdr_modulo", "sdr_modulo_db", "gap_db", "sdr_two_sided", "gap_to_bound_db",
                     "pieces", "symmetry", "min_slope", "max_slope", "best_start", "starts",
                     "modulo_lattice", "modulo_centroid", "breakpoints", "offsets", "slopes")


def check_ceiling(report):
    """ceiling: modulo optimum <= SDR <= two-sided bound, E[A^2] <= 1, the map's arrays fit."""
    problems = []
    try:
        if not above(report["sdr"], report["sdr_modulo"]):
            problems.append(("ceiling below the modulo optimum",
                             f"sdr {report['sdr']!r} < {report['sdr_modulo']!r}"))
        if not below(report["sdr"], report["sdr_two_sided"]):
            problems.append(("ceiling above the two-sided bound",
                             f"sdr {report['sdr']!r} > {report['sdr_two_sided']!r}"))
        if report["power"] > 1 + POWER_SLACK:
            problems.append(("ceiling not admissible", f"power {report['power']!r}"))
        pieces = report["pieces"]
        if len(report["slopes"]) != pieces or len(report["breakpoints"]) != pieces - 1:
            problems.append(("map arrays do not fit the piece count", f"{pieces} pieces"))
    except (KeyError, TypeError) as error:
        problems.append(("malformed ceiling report", f"{type(error).__name__}: {error}"))
    return problems


def check_bounds(report, context):
    """bounds: impossibility <= achievable (<= the linear cost when optimized)."""
    problems = keys_problems(report, BOUNDS_JSON_KEYS, exact=context.get("exact_keys", True))
    try:
        if not below(report["impossibility"], report["achievable"]):
            problems.append(("impossibility above achievable", f"{report['impossibility']!r} > "
                             f"{report['achievable']!r}"))
        if context.get("optimized") and not below(report["achievable"],
                                                  report["linear"]["cost"]):
            problems.append(("optimized modulo cost above the linear one",
                             f"{report['achievable']!r} > {report['linear']['cost']!r}"))
        if report["modulo"]["power"] > 1 + POWER_SLACK:
            problems.append(("modulo encoder not admissible", f"{report['modulo']['power']!r}"))
        for scheme in ("two_sided", "linear", "modulo"):
            state = report[scheme]
            if not (state["P"] > 0 and state["cost"] >= 0 and 0 <= state["rho"] <= 1):
                problems.append(("steady state out of range", f"{scheme}: {state!r}"))
    except (KeyError, TypeError) as error:
        problems.append(("malformed bounds report", f"{type(error).__name__}: {error}"))
    return problems


def check_costs(columns, strictly_positive):
    """Cost columns: finite and >= 0 (> 0 for the deterministic horizon costs)."""
    problems = []
    for name, values in columns.items():
        for t, value in enumerate(values):
            if value is None and name == "predicted_cost":
                continue
            if not isinstance(value, (int, float)) or not math.isfinite(value) or value < 0 or (
                    strictly_positive and value <= 0):
                problems.append(("cost not finite and positive", f"{name}[{t}] = {value!r}"))
                break
    return problems


def check_simulation(report, context):
    """simulate: every cost finite and >= 0, one per step."""
    columns = {k: report[k] if isinstance(report[k], list) else [report[k]]
               for k in ("cost_mean", "cost_stderr", "predicted_cost")
               if k in report and report[k] is not None}
    problems = check_costs(columns, strictly_positive=False)
    horizon = context.get("horizon")
    if isinstance(report.get("cost_mean"), list) and isinstance(horizon, int) and len(
            report["cost_mean"]) != horizon:
        problems.append(("wrong number of steps", f"{len(report['cost_mean'])} != {horizon}"))
    return problems


def check_horizon(report, context):
    """horizon: T = 1..horizon and finite costs > 0."""
    columns = {k: report[k] for k in ("two_sided_cost", "linear_cost", "modulo_cost")}
    problems = check_costs(columns, strictly_positive=context.get("q", 5.0) > 0)
    if report["T"] != list(range(1, len(report["T"]) + 1)) or (
            "horizon" in context and len(report["T"]) != context["horizon"]):
        problems.append(("wrong horizons", f"T = {report['T'][:5]}..."))
    return problems


def check_sweep_row(kind, row, context):
    """A row of a bounds or horizon sweep: the point's control coordinates, then for bounds the
    --json fields flattened with '.' (checked as check_bounds checks the object), for horizon T
    and finite costs > 0."""
    problems = keys_problems(row, ("lambda", "sigma_w2", "snr_db", "q", "r"), exact=False)
    if "sigma_z2" not in row and "si_correlation" not in row:
        problems.append(("documented key missing", "no sigma_z2 or si_correlation"))
    if row.get("status") not in (None, "ok"):  # a point a single call refuses: no results
        coordinates = ("lambda", "sigma_w2", "sigma_z2", "si_correlation", "snr_db", "q", "r",
                       "status")
        if any(v not in (None, "") for k, v in row.items() if k not in coordinates):
            problems.append(("results in a row of status " + str(row.get("status")), repr(row)))
        return problems
    if kind == "horizon_rows":
        columns = {k: [row.get(k)] for k in ("two_sided_cost", "linear_cost", "modulo_cost")}
        return problems + check_costs(columns, strictly_positive=row.get("q", 5.0) != 0)
    nested = {}
    for key, value in row.items():
        outer, _, inner = key.partition(".")
        if inner:
            nested.setdefault(outer, {})[inner] = value
        else:
            nested[key] = value
    return problems + check_bounds(nested, dict(context, exact_keys=False))


def check_table_row(row):
    """A table row: an optimum (check_optimum) with rho_c^2 = P_X/(P_X + P_Z) in (0, 1)."""
    problems = check_optimum(row)
    if not 0 < row.get("si_correlation_squared", -1) < 1:
        problems.append(("si_correlation_squared outside (0, 1)",
                         f"{row.get('si_correlation_squared')!r}"))
    return problems

# ------------------------------------------------------------------------------------------------
# The CLI: help, running a case, judging it


def read_help(cli):
    """Every command path of the CLI with its flags and choice words, from --help."""
    commands = {}

    def visit(path):
        out = subprocess.run([cli, *path, "--help"], capture_output=True, text=True,
                             env=child_environment(), timeout=30).stdout
        flags, valued, choices = set(), set(), {}
        for line in out.splitlines():
            match = re.match(r"\s+(?:-\w,)?(--[a-z][a-z0-9-]*)(?: (\S+))?", line)
            if match:
                flags.add(match.group(1))
                kind = (match.group(2) or "").split("=")[0]
                if kind:
                    valued.add(match.group(1))
                if "|" in kind:
                    choices[match.group(1)] = tuple(kind.split("|"))
        commands[tuple(path)] = {"flags": flags, "valued": valued, "choices": choices}
        section = out.split("Subcommands:")[1] if "Subcommands:" in out else ""
        for line in section.splitlines():
            match = re.match(r"\s+([a-z][a-z0-9]*)\s", line)
            if match:
                visit(path + [match.group(1)])

    visit([])
    return commands


def help_problems(commands):
    """Subcommands without a generator, and choice words the fuzzer does not know."""
    covered = {(), ("sdr",), ("optimize",), ("table",), ("bounds",), ("horizon",), ("simulate",),
               ("plot",), ("plot", "sdr"), ("reproduce",), ("example",), ("merge",),
               ("ceiling",), ("plot", "gap")}
    covered |= {("reproduce", f) for f in ("fig2", "fig3", "fig4", "fig5")}
    problems = []
    for path, info in commands.items():
        if path not in covered:
            problems.append(("subcommand without a generator", " ".join(path)))
        for flag, words in info["choices"].items():
            field = flag[2:].replace("-", "_")
            if field == "plot_format" or (field == "format" and path not in (
                    ("table",), ("bounds",), ("horizon",))):  # the drawing commands' --format
                field = "figure_format"
            known = CHOICES.get(field)
            if known is not None and tuple(words) != known:
                problems.append(("choice words differ from the fuzzer's",
                                 f"{' '.join(path)} {flag}: {words} vs {known}"))
    return problems


PYTHON_COVERED = set(PY_JOBS) | {t.split(".")[0] for t in PY_CALLS} | {"ceiling"}
PYTHON_NOT_CALLS = {"ParameterError", "InvalidParameter", "ConflictingParameters",
                    "MissingParameter", "OutsideSupportedRange", "NoSteadyState",
                    "REPRESENTATIVES"}


def python_coverage_problems(interpreter, python_path):
    """Public names of the module that no generator calls (help(modjscc) lists them)."""
    code = "import modjscc; print(' '.join(n for n in dir(modjscc) if not n.startswith('_')))"
    out = subprocess.run([interpreter, "-c", code], capture_output=True, text=True, timeout=60,
                         env=child_environment(PYTHONPATH=python_path))
    if out.returncode != 0:
        return [("the module does not import", out.stderr[-300:])]
    names = set(out.stdout.split()) - PYTHON_COVERED - PYTHON_NOT_CALLS
    return [("public name without a generator", name) for name in sorted(names)]


def child_environment(**extra):
    """The environment of the tool and of the Python worker: one passive OpenMP thread."""
    env = dict(os.environ, OMP_NUM_THREADS="1", OMP_WAIT_POLICY="passive", LC_ALL="C.UTF-8")
    env.pop("SOURCE_DATE_EPOCH", None)
    env.update(extra)
    return env


def limit_cpu(pid, seconds):
    """Gives the process `pid` `seconds` of CPU time (SIGXCPU then, SIGKILL a second later)."""
    try:
        resource.prlimit(pid, resource.RLIMIT_CPU, (math.ceil(seconds), math.ceil(seconds) + 1))
    except (ProcessLookupError, PermissionError):
        pass  # it has ended already


def is_device(path):
    """True when `path` is a character device."""
    try:
        return stat.S_ISCHR(os.stat(path).st_mode)
    except OSError:
        return False


def evaluate_content(source):
    """The bytes of an input file from its Python expression."""
    value = eval(source, {"__builtins__": {}})  # noqa: S307 - the fuzzer's own literals
    return value if isinstance(value, bytes) else value.encode("utf-8")


def files_under(folder):
    """Every file and folder below `folder`, as paths relative to it."""
    found = set()
    for root, dirs, files in os.walk(folder):
        for name in dirs + files:
            found.add(os.path.relpath(os.path.join(root, name), folder))
    return found


def cli_reproducer(case, cli):
    """A shell command that reruns a CLI case from scratch."""
    steps = ['cd "$(mktemp -d)"']
    for folder in case.folders:
        steps.append(f"mkdir -p {shlex.quote(folder)}")
    for name, source in case.files.items():
        binary = source.startswith("b'")
        code = (f"open({name!r}, 'wb').write({source})" if binary else
                f"open({name!r}, 'w', encoding='utf-8', newline='').write({source})")
        steps.append(f"/usr/bin/python3 -c {shlex.quote(code)}")
    command = "OMP_NUM_THREADS=1 " + " ".join(shlex.quote(a) for a in [cli, *case.argv])
    steps.append(command + (" > /dev/full" if case.stdout_to_full else ""))
    return " && ".join(steps)


NUMERICS = re.compile(r"outside (the )?supported range|no finite steady-state cost|not finite at "
                      r"this setting|cannot|more than \d+ cells|when the encoder is optimized|"
                      r"\((--)?px = ")  # the last: a value refused with px's (a combination)
NON_FINITE_WORD = re.compile(r"(?<![A-Za-z_])[-+]?(nan|inf|infinity)(?![A-Za-z_])", re.I)
FLAG_IN_TEXT = re.compile(r"--[a-z][a-z0-9-]*")


def run_cli_case(case, cli, root, keep=False):
    """Runs a CLI case in a private folder and returns (outcome, problems)."""
    folder = Path(tempfile.mkdtemp(prefix=f"case{case.index}-", dir=root))
    private_tmp = folder / ".tmp"
    private_tmp.mkdir()
    try:
        for name in case.folders:
            (folder / name).mkdir(parents=True, exist_ok=True)
        for name, source in case.files.items():
            (folder / name).write_bytes(evaluate_content(source))
        before = files_under(folder)
        full_before = is_device("/dev/full")
        stdout = open("/dev/full", "wb") if case.stdout_to_full else subprocess.PIPE
        started = time.monotonic()
        try:
            process = subprocess.Popen([cli, *case.argv], cwd=folder, stdin=subprocess.PIPE,
                                       stdout=stdout, stderr=subprocess.PIPE,
                                       env=child_environment(TMPDIR=str(private_tmp)),
                                       start_new_session=True)
            limit_cpu(process.pid, case.limit)
            try:
                out, err = process.communicate(timeout=WALL_FACTOR * case.limit + 10)
            except subprocess.TimeoutExpired:
                os.killpg(process.pid, signal.SIGKILL)
                process.communicate()
                return "hang", [("hang", f"no exit within {WALL_FACTOR * case.limit + 10:g} s "
                                         "of wall time")], ""
            if process.returncode in (-signal.SIGXCPU, -signal.SIGKILL):
                return "hang", [("hang", f"more than {case.limit:g} CPU seconds")], ""
        finally:
            if case.stdout_to_full:
                stdout.close()
        seconds = time.monotonic() - started
        out = (out or b"").decode("utf-8", "replace")
        err = err.decode("utf-8", "replace")
        outcome, problems = judge_cli(case, process.returncode, out, err, folder)
        problems += hygiene_problems(case, outcome, folder, before, private_tmp)
        if full_before and not is_device("/dev/full"):
            problems.append(("replaced a device", "/dev/full is no longer a device"))
        case.context["seconds"] = seconds
        detail = err.strip().removeprefix("modjscc: error: ")
        return outcome, problems + must_problems(case, detail), detail
    finally:
        if not keep:
            shutil.rmtree(folder, ignore_errors=True)


def hygiene_problems(case, outcome, folder, before, private_tmp):
    """Files the run left that it should not have, and outputs missing from their path."""
    problems = []
    after = files_under(folder) - {".tmp"}
    expected = set(before) | ({os.path.normpath(o) for o in case.outputs}
                              if outcome == "ok" else set())
    for output in list(expected):  # the folders an output lies in
        parent = os.path.dirname(output)
        while parent:
            expected.add(parent)
            parent = os.path.dirname(parent)
    stray = sorted(p for p in after - expected if not p.startswith(".tmp"))
    if stray:
        problems.append(("stray file", f"left {stray[:5]}"))
    if outcome == "ok":
        missing = [o for o in case.outputs if not (folder / o).is_file()
                   or (folder / o).stat().st_size == 0]
        if missing:
            problems.append(("output missing at its path", f"no {missing}"))
    left = files_under(private_tmp)
    if left:
        problems.append(("temporary files left", f"{sorted(left)[:5]}"))
    return problems


def judge_cli(case, status, out, err, folder):
    """The outcome class of a finished CLI run and what is wrong with it."""
    lines = err.splitlines()
    if status < 0:
        return "crash", [("killed by a signal", f"signal {-status} ({signal.Signals(-status).name})"
                          f"; stderr: {err[-300:]!r}")]
    if case.expect == "io_failure" and status != 2:
        if status == 1 and len(lines) == 1 and lines[0].startswith("modjscc: failed: ") and \
                lines[0].endswith("No space left on device"):
            return "io", []
        return "FAIL", [("I/O failure not reported", f"exit {status}, stderr {err[:300]!r}")]
    if status == 0:
        problems = [] if case.expect != "error" else [("invalid input accepted", case.note)]
        if err.strip() and case.check != "help":
            problems.append(("stderr on success", err[:300]))
        return "ok", problems + output_problems(case, out, folder)
    if status == 2:
        return "refused", refusal_problems(replace(case, expect="either") if case.expect ==
                                           "io_failure" else case, lines, out)
    return "FAIL", [(f"exit status {status}", f"stderr {err[:300]!r}")]


def refusal_problems(case, lines, out):
    """An exit 2: one line, "modjscc: error: ", naming a flag of the subcommand (or the file)."""
    problems = []
    if len(lines) != 1 or not lines[0].startswith("modjscc: error: "):
        return [("malformed error", f"{len(lines)} lines: {chr(10).join(lines)[:300]!r}")]
    message = lines[0][len("modjscc: error: "):]
    flags = COMMANDS.get(tuple(case.target.split()) if case.target not in ("(top)", "sdr --input")
                         else (() if case.target == "(top)" else ("sdr",)), {}).get("flags", set())
    named = set(FLAG_IN_TEXT.findall(message)) - {"--help"}
    names_flag = bool(named & flags)
    names_other = (case.names_file and case.names_file in message) or (
        case.unknown and case.unknown.strip() and case.unknown in message)
    numerics = bool(NUMERICS.search(message))
    # The numerics' refusals (outside the supported range, no steady state) are about a setting as
    # a whole, "SDR_inf = 2.07 <= lambda^2": they name the quantity, not a flag.
    if not (names_flag or names_other or numerics):
        problems.append(("error names no flag of the subcommand", message[:300]))
    elif case.culprits and not names_other and not numerics and not named & related_flags(
            case.culprits):
        problems.append(("error names another flag than the culprit",
                         f"expected {'/'.join(case.culprits)}: {message[:300]}"))
    if case.expect == "ok" and not numerics:
        problems.append(("valid input refused", message[:300]))
    if out.strip():
        problems.append(("stdout on error", out[:200]))
    return problems


def output_problems(case, out, folder):
    """The checks of a successful run's output (stdout, or the file it wrote)."""
    text = out
    if case.text_output:
        path = folder / case.text_output
        if not path.is_file():
            return []  # reported by hygiene_problems
        text = path.read_text("utf-8", "replace")
    check = case.check
    try:
        if check.endswith("_json"):
            return json_output_problems(check[:-5], text, case.context)
        if check in ("simulate_csv", "horizon_csv", "batch_csv", "table_csv", "bounds_rows_csv",
                     "horizon_rows_csv"):
            return csv_output_problems(check[:-4], text, case.context)
        if check in ("batch_jsonl", "table_jsonl", "bounds_rows_jsonl", "horizon_rows_jsonl"):
            return [p for line in text.splitlines() if line.strip()
                    for p in json_output_problems(check[:-6], line, case.context)]
        if check == "plot":
            data = folder / case.outputs[1]
            return csv_output_problems("plot", data.read_text("utf-8"), {}) if data.is_file() else []
        if check == "figure":
            return [p for o in case.outputs if o.endswith(".csv") and (folder / o).is_file()
                    for p in csv_output_problems("figure", (folder / o).read_text("utf-8"), {})]
        if check == "help":
            return [] if text.strip() else [("empty help", "")]
        words = NON_FINITE_WORD.findall(text)
        return [("non-finite number in the output", f"{words[:3]} in {text[:200]!r}")] if words \
            else []
    except (ValueError, KeyError, IndexError) as error:
        return [("unreadable output", f"{type(error).__name__}: {error}: {text[:200]!r}")]


def reject_constant(name):
    """json.loads' hook for NaN and Infinity, which JSON has not."""
    raise ValueError(f"non-JSON number {name}")


def json_output_problems(job, text, context):
    """A JSON object printed by `job`: finite numbers, documented keys, the job's bounds."""
    report = json.loads(text, parse_constant=reject_constant)
    problems = [("non-finite number in the output", p) for p in non_finite(report)]
    if job == "sdr":
        problems += keys_problems(report, SDR_JSON_KEYS) + check_sdr(report, context)
    elif job == "batch":
        problems += check_sdr(report, context)
    elif job == "optimize":
        problems += keys_problems(report, OPTIMIZE_JSON_KEYS) + check_optimum(report)
    elif job == "ceiling":
        problems += keys_problems(report, CEILING_JSON_KEYS) + check_ceiling(report)
    elif job == "table":
        problems += check_table_row(report)
    elif job == "bounds":
        problems += check_bounds(report, context)
    elif job in ("bounds_rows", "horizon_rows"):
        problems += check_sweep_row(job, report, context)
    elif job == "simulate":
        problems += keys_problems(report, SIMULATE_JSON_KEYS, exact=False)
        problems += check_simulation(report, context)
    return problems


def parse_number(text):
    """A CSV field as a number, or the text itself."""
    try:
        return int(text)
    except ValueError:
        try:
            return float(text)
        except ValueError:
            return text


def csv_output_problems(kind, text, context):
    """A CSV written by the tool: every number finite, and the job's bounds per row."""
    lines = [line for line in text.splitlines() if line and not line.startswith("#")]
    header, rows = lines[0].split(","), [line.split(",") for line in lines[1:]]
    problems = []
    for number, row in enumerate(rows, 2):
        if len(row) != len(header):
            return [("malformed CSV row", f"row {number}: {len(row)} fields, header {len(header)}")]
        values = {h: parse_number(v) for h, v in zip(header, row)}
        bad = [f"{h} = {v}" for h, v in values.items() if isinstance(v, str) and NON_FINITE_WORD
               .fullmatch(v) or (isinstance(v, float) and not math.isfinite(v))]
        if bad:
            problems.append(("non-finite number in the output", f"row {number}: {bad}"))
            continue
        if kind == "batch":
            values["admissible"] = values.get("admissible") == "true"
            problems += check_sdr(values, context)
        elif kind == "table":
            problems += check_table_row(values)
        elif kind in ("bounds_rows", "horizon_rows"):
            problems += check_sweep_row(kind, values, context)
    if kind == "batch" and len(rows) != context.get("rows", len(rows)):
        problems.append(("rows lost", f"{len(rows)} rows for {context['rows']}"))
    if kind in ("simulate", "horizon"):
        columns = {h: [parse_number(r[i]) if r[i] != "" else None for r in rows]
                   for i, h in enumerate(header) if h not in ("t", "T")}
        problems += check_costs(columns, strictly_positive=kind == "horizon" and context.get(
            "q", 5.0) > 0)
        if "horizon" in context and len(rows) != context["horizon"]:
            problems.append(("wrong number of steps", f"{len(rows)} rows"))
    return problems

# ------------------------------------------------------------------------------------------------
# The Python worker: a child interpreter that evaluates the cases one by one


def worker_main(python_path):
    """Reads cases (JSON lines) on stdin and writes their judged outcomes on stdout."""
    sys.path.insert(0, python_path)
    import numpy as np
    import modjscc

    namespace = {"modjscc": modjscc, "np": np, "__builtins__": __builtins__}
    for line in sys.stdin:
        task = json.loads(line)
        started = time.process_time()
        try:
            result = eval(task["expr"], namespace)  # noqa: S307 - the fuzzer's own expressions
        except Exception as error:  # noqa: BLE001 - every exception is judged
            outcome, problems = judge_python_error(modjscc, task, error)
            detail = f"{type(error).__name__}: {error}"
        else:
            outcome, problems = "ok", judge_python_result(modjscc, np, task, result)
            detail = repr(result)[:200]
        seconds = time.process_time() - started
        if seconds > task["limit"]:
            outcome, problems = "hang", problems + [
                ("hang", f"{seconds:.1f} CPU seconds, more than {task['limit']:g}")]
        reply = {"index": task["index"], "outcome": outcome, "problems": problems,
                 "detail": detail[:400], "seconds": seconds}
        sys.stdout.write(json.dumps(reply) + "\n")
        sys.stdout.flush()


def keywords_of(modjscc, target):
    """The keywords of a target's function, or of its class's constructor and method, as the
    signatures in their docstrings name them."""
    parts = target.split(".")
    objects = [getattr(modjscc, parts[0])]
    if len(parts) == 2:
        member = getattr(objects[0], parts[1])
        objects = [objects[0].__init__] + ([member] if callable(member) and
                                           parts[1] != "__repr__" else [])
    names = set()
    for obj in objects:
        lines = (obj.__doc__ or "").strip().splitlines() or [""]
        # An overloaded function (riccati) lists its signatures as "1. name(...) -> ...".
        signatures = [line.split(". ", 1)[1] for line in lines
                      if re.match(r"^\d+\. \w+\(", line)] or lines[:1]
        for signature in signatures:
            names |= set(re.findall(r"(\w+):", signature.split("->")[0])) - {"self"}
    return names


def judge_python_error(modjscc, task, error):
    """An exception: one of the module's, or a TypeError/ValueError naming the keyword."""
    message = str(error)
    culprits = task["culprits"]
    keywords = keywords_of(modjscc, task["target"])
    problems = []
    if isinstance(error, modjscc.ParameterError):
        outside = [n for n in getattr(error, "names", []) if n not in keywords]
        if not getattr(error, "names", None):
            problems.append(("ParameterError names no keyword", message[:300]))
        elif outside:
            problems.append(("error names a keyword the call does not have",
                             f"{outside}: {message[:300]}"))
        elif culprits and not any(c in error.names for c in related(culprits)):
            problems.append(("error names another keyword than the culprit",
                             f"expected {'/'.join(culprits)}: {message[:300]}"))
        if task["expect"] == "ok" and not NUMERICS.search(message):
            problems.append(("valid input refused", message[:300]))
        return "refused", problems
    if isinstance(error, (modjscc.OutsideSupportedRange, modjscc.NoSteadyState)):
        return "refused", problems
    if "incompatible function arguments" in message or "incompatible constructor" in message:
        return "FAIL", [("pybind11's generic argument error", message.splitlines()[0][:200])]
    if isinstance(error, SystemError) or not isinstance(error, (TypeError, ValueError)):
        return "FAIL", [(f"exception {type(error).__name__}", message[:300])]
    path = task.get("path_value")
    named = [k for k in (culprits or keywords) if re.search(rf"\b{re.escape(k)}\b", message)]
    if not named and not (path and path in message):
        problems.append((f"{type(error).__name__} names no offending keyword", message[:300]))
    if task["expect"] == "ok":
        problems.append(("valid input refused", message[:300]))
    return "refused", problems


# Fields whose refusal may name another of their group: the coefficients (E[A^2] > 1 names
# normalize), and the control setup, whose steady state bounds the SI noise when optimized.
RELATED = ({"alpha", "beta", "delta", "normalize", "representative"},
           {"lambda", "lambda_", "sigma_w2", "snr_db", "q", "r", "sigma_z2", "si_correlation"})


def related(names):
    """`names` and the fields of their groups (RELATED)."""
    out = set(names)
    for group in RELATED:
        if out & group:
            out |= group
    return out


def related_flags(flags):
    """`flags` and the flags of their groups (RELATED)."""
    return set(flags) | {flag_of(n) for n in related(f[2:].replace("-", "_") for f in flags)
                         if n != "lambda_"}


def plain(value, np):
    """A result with numpy arrays and scalars made lists and Python numbers (arrays flattened)."""
    if isinstance(value, np.ndarray):
        return [plain(v, np) for v in value.ravel().tolist()]
    if isinstance(value, np.generic):
        return value.item()
    if isinstance(value, dict):
        return {k: plain(v, np) for k, v in value.items()}
    if isinstance(value, (list, tuple)):
        return [plain(v, np) for v in value]
    return value


def element(value, i):
    """Element i of a broadcast result (dicts of arrays), arrays taken at i."""
    if isinstance(value, dict):
        return {k: element(v, i) for k, v in value.items()}
    return value[i] if isinstance(value, list) else value


def element_count(value):
    """The number of elements of a broadcast result (None for a scalar one)."""
    if isinstance(value, dict):
        counts = [element_count(v) for v in value.values()]
        counts = [c for c in counts if c is not None]
        return max(counts) if counts else None
    return len(value) if isinstance(value, list) else None


def judge_python_result(modjscc, np, task, result):
    """A successful call: finite numbers, and the bounds of its kind."""
    target = task["target"]
    problems = []
    if task["expect"] == "error":
        problems.append(("invalid input accepted", task["note"]))
    value = plain(result, np)
    if value == {}:  # documented for an empty broadcast, a defect otherwise
        empty = "[]" in repr(task) or "array([]" in repr(task)
        return problems + ([] if empty else [("an empty dict for a non-empty call", "{}")])
    problems += [("non-finite number in the result", p) for p in non_finite(value)][:3]
    if problems and problems[-1][0].startswith("non-finite"):
        return problems
    context = task["context"]
    count = element_count(value)
    if target in ("sdr", "optimize", "bounds") and isinstance(value, dict):
        items = [value] if count is None else [element(value, i) for i in range(count)]
        for item in items[:50]:
            problems += (check_sdr(item, context) if target == "sdr" else check_optimum(item)
                         if target == "optimize" else check_bounds(item, dict(
                             context, exact_keys=False)))
    elif target == "sdr" and isinstance(value, float) and "ratio" in context and context.get(
            "normalized"):
        problems += sdr_value_problems(value, context)
    elif target == "ceiling" and isinstance(value, dict):
        problems += check_ceiling(value)
    elif target == "simulate":
        problems += check_simulation(value, context)
    elif target == "horizon":
        problems += check_horizon(value, context)
    elif target == "unit_power":
        powers = plain(modjscc.power(*result, representative=context["representative"]), np)
        for p in powers if isinstance(powers, list) else [powers]:
            if not (1 - 1e-9 <= p <= 1 + POWER_SLACK):
                problems.append(("unit_power not at E[A^2] = 1", f"power {p!r}"))
                break
    elif target.endswith("filtered_variance") or target == "power":
        problems += negative_problems(value, "variance or power")
    elif target.endswith("moments"):
        problems += negative_problems(value["variance"], "posterior variance")
        problems += negative_problems(value["cells"], "cell count")
    elif target == "table":
        problems += negative_problems(value[2], "Delta")
    elif target == "table_rows":
        lengths = sorted({len(column) for column in value.values()})
        if len(lengths) != 1:
            problems.append(("table_rows columns of different lengths", repr(lengths)))
    elif target == "riccati":
        gain, cost = value
        if isinstance(cost, list) and len(cost) == 4 and len(gain) == 2:  # 2x2: S symmetric
            if cost[1] != cost[2]:
                problems.append(("Riccati S not symmetric", repr(cost)))
            cost = [cost[0], cost[3]]
        problems += negative_problems(cost, "Riccati S")
    return problems


def negative_problems(value, what):
    """A problem when a number (or one of a list) that must be >= 0 is negative."""
    values = value if isinstance(value, list) else [value]
    bad = [v for v in values if v < 0]
    return [(f"negative {what}", repr(bad[:3]))] if bad else []


def sdr_value_problems(sdr, context):
    """A bare SDR of a normalized (admissible) encoder against its lower bound 1 + P_X/P_Z."""
    low = 1 + 1 / context["ratio"]
    slack = max(SLACK, context.get("tolerance", 0.0))
    return [] if above(sdr, low, slack) else [("SDR below 1 + P_X/P_Z", f"{sdr!r} < {low!r}")]


class PythonWorker:
    """The child interpreter that runs the Python cases; restarted after a crash or a hang."""

    def __init__(self, interpreter, python_path):
        self.command = [interpreter, str(Path(__file__).resolve()), "--worker", "--python-path",
                        python_path]
        self.process = None
        self.replies = None
        self.restarts = 0

    def start(self):
        """Starts the child and the thread that reads its replies."""
        self.stderr = tempfile.TemporaryFile()
        self.process = subprocess.Popen(self.command, stdin=subprocess.PIPE,
                                        stdout=subprocess.PIPE, stderr=self.stderr, text=True,
                                        env=child_environment(), start_new_session=True)
        self.replies = queue.Queue()
        threading.Thread(target=self.read, args=(self.process.stdout, self.replies),
                         daemon=True).start()

    @staticmethod
    def read(stream, replies):
        """Puts every line of the child's stdout on `replies`, then None at its end."""
        for line in stream:
            replies.put(line)
        replies.put(None)

    def stop(self):
        """Ends the child (only it: its own process group)."""
        if self.process and self.process.poll() is None:
            try:
                os.killpg(self.process.pid, signal.SIGKILL)
            except ProcessLookupError:
                pass
        if self.process:
            self.process.wait()
        self.process = None

    def run(self, case):
        """Runs one case; returns (outcome, problems, detail)."""
        if self.process is None:
            self.start()
        task = {"index": case.index, "expr": case.expr, "target": case.target,
                "expect": case.expect, "culprits": list(case.culprits), "note": case.note,
                "context": case.context, "path_value": path_value(case.expr),
                "limit": case.limit}
        try:
            self.process.stdin.write(json.dumps(task) + "\n")
            self.process.stdin.flush()
        except BrokenPipeError:
            pass
        try:
            line = self.replies.get(timeout=WALL_FACTOR * case.limit + 10)
        except queue.Empty:
            self.stop()
            self.restarts += 1
            return "hang", [("hang", f"no result within {WALL_FACTOR * case.limit + 10:g} s of "
                                     "wall time")], ""
        if line is None:
            status = self.process.wait()
            self.stderr.seek(0)
            tail = self.stderr.read().decode("utf-8", "replace")[-400:]
            self.process = None
            self.restarts += 1
            return "crash", [("the module crashed the interpreter",
                              f"exit status {status}; stderr {tail!r}")], ""
        reply = json.loads(line)
        case.context["seconds"] = reply["seconds"]
        problems = [tuple(p) for p in reply["problems"]] + must_problems(case, reply["detail"])
        return reply["outcome"], problems, reply["detail"]


def path_value(expr):
    """The path=... string of a table call, which an error may name instead of the keyword."""
    match = re.search(r"path='([^']*)'", expr)
    return (match.group(1) or "''") if match else None


def python_reproducer(case, python_path, interpreter):
    """A shell command that reruns a Python case."""
    code = f"import modjscc, numpy as np; print(repr({case.expr}))"
    return (f"OMP_NUM_THREADS=1 PYTHONPATH={shlex.quote(python_path)} {interpreter} -c "
            f"{shlex.quote(code)}")

# ------------------------------------------------------------------------------------------------
# The campaign


# Failures diagnosed and left unfixed (see the report in the commit): (face, target regex,
# problem category, message regex). They are reported as known and do not fail a run unless
# --strict.
KNOWN_FAILURES = (
    # SNR 152 dB with a fine Delta: thousands of panels, each evaluation's weights underflowing
    # through libm's slow path; the work budget refuses it after 3 to 6 CPU s (to the end: 4
    # minutes). Seed 1 at 10^5 cases, case 14772.
    ("python", r"sdr", "hang", r"beta=891\.6039493607118"),
    # Scheme 3 with the authors' MSE update (the linear MSE times 10^(-1/20)) at settings where
    # the loop diverges: the controller loses track, its posteriors need more than 20000 cells,
    # and the run is refused as outside the supported range after 6 to 9 CPU s (the slowness of
    # the simulate entry of KNOWN_SLOW). Seed 1 at 10^5 cases, cases 63504 and 68594.
    ("python", r"simulate", "hang", r"lambda_=-2\.45, sigma_w2=0\.481693931403809"),
    ("python", r"simulate", "hang", r"sigma_w2=0\.795, si_correlation=0\.165"),
    # The empty broadcast of sdr(details=True), optimize and bounds gives an empty
    # dict (there is no report to take the keys from), as the module's docstring says; judged
    # as documented in judge_python_result.
)

# Valid requests left out of the generators because they exceed the time limits (reported, not
# fixed): the reproducers, for the record.
KNOWN_SLOW = (
    "modjscc sdr --snr-db 236.763 --si-correlation 0.151 --alpha -1.1035 --beta 0.4723 --delta 5.218 "
    "--representative centroid   # 2.6 CPU s (SNR 237 dB: many panels, few cells; two in one "
    "Python call exceed 5 s)",
    "modjscc simulate --scheme modulo --r 0.017 --si-correlation 0.361 --runs 66 --horizon 46 "
    "--mse-update authors --alpha -1 --beta 552174.9 --delta 0.1201 --normalize --representative "
    "centroid   # 8 CPU s before it is refused as diverging (posteriors of up to 200000 cells)",
    "modjscc optimize --snr-db 0 --pz 1e-6 --json   # 39 CPU s (P_X/P_Z = 60 dB, the documented "
    "edge); 22 s at 20 dB",
    "modjscc simulate --scheme modulo --snr-db=-1.76 --alpha=-0.2 --beta 1.14 --delta 0.05 "
    "--normalize --sigma-z2=11.09 --r 0.0212 --runs 50 --horizon 50 --json   # 8 s",
    "modjscc bounds --snr-db=-1.76 --alpha=-0.2 --beta 1.14 --delta 0.05 --normalize "
    "--sigma-z2=11.09 --r 0.0212 --json   # 4 s",
    "modjscc bounds --lambda=1000 --snr-db=38.8 --q=0 --r=73.2 --sigma-z2=0.0587 --json   # 21 s "
    "(P/sigma_Z^2 = 59.96 dB at the linear steady state); horizon and simulate alike",
)

SDR_ARGS = ["sdr", "--snr-db", "1", "--pz", "0.1", "--alpha", "0", "--beta", "1", "--delta", "2"]
# The failures this campaign found and that were fixed: fixed cases run first in every campaign
# (indices -1, -2, ...), judged as the generated ones are and, where `must` is given, required
# to show it (a regex on the error line, "Type: message", or on the result's repr).
REGRESSIONS = (
    # Boost's uniform_real_distribution redraws forever on a point range [low, low].
    ("cli", ["simulate", "--scheme", "uncertain", "--scaling", "random", "--l-range", "1,1",
             "--runs", "4", "--horizon", "3", "--json"], "ok", "simulate_json", ""),
    ("python", "modjscc.simulate('tracking', encoder='linear', scaling='random', "
     "l_range=(0.8, 0.8), r_range='2,2', runs=4, horizon=3)", "ok", "simulate", ""),
    # An empty text value read as "not given" (--out '' wrote to stdout, --input '' was dropped),
    # and --out= took the next flag as its value (the output went to a file named --json).
    ("cli", SDR_ARGS + ["--out=", "--quiet"], "error", "", r"^--out = '--quiet' is a flag"),
    ("cli", SDR_ARGS + ["--out", ""], "error", "", r"^--out = '' is empty$"),
    ("cli", SDR_ARGS + ["--out=", "--json"], "error", "", r"^--out = '--json' is a flag"),
    ("cli", ["sdr", "--input", ""], "error", "", r"^--input = '' is empty$"),
    ("cli", ["horizon", "--horizon", "2", "--plot", ""], "error", "", r"^--plot = '' is empty"),
    # A newline in an argument broke the provenance line, and so the CSV.
    ("cli", ["simulate", "--scheme", "linear", "--runs", "2", "--horizon", "2",
             "--out=a\nb.csv"], "ok", "simulate_csv", ""),
    # A state grown to inf inside the loop was refused as the internal "p_enc = nan".
    ("python", "modjscc.simulate('tracking', reference=1e308, runs=10, horizon=5)", "error",
     "simulate", r"^OutsideSupportedRange"),
    ("python", "modjscc.simulate('uncertain', lambda_=1000, alpha=0, beta=1, delta=2, runs=2, "
     "horizon=30)", "error", "simulate", r"^OutsideSupportedRange"),
    # A simulation refused at its end (a cost grown to inf) left its journal x.csv.partial
    # behind, which no rerun could use (seed 1, case 34100).
    ("cli", ["simulate", "--scheme", "linear", "--lambda", "1000", "--runs", "167",
             "--horizon", "49", "--out=x.csv"], "error", "",
     r"is not finite at this setting: outside the supported range"),
    # Python: generic pybind11 errors, OverflowError and RuntimeError for huge ints, NaN and inf
    # from the linear codecs, from_db/to_db, internal names in messages.
    ("python", "modjscc.ModuloSensor('a', 1, 2)", "error", "ModuloSensor.encode",
     r"^TypeError: alpha must be a real number"),
    ("python", "modjscc.simulate(runs=10, horizon=5)", "error", "simulate",
     r"^MissingParameter: scheme is required"),
    ("python", "modjscc.power(alpha=1.0, beta=2**1100, delta=1.0)", "error", "power",
     r"^InvalidParameter: beta = "),
    ("python", "modjscc.TwoSidedController(snr_db=-2**1100)", "error", "TwoSidedController.decode",
     r"^InvalidParameter: snr_db = "),
    ("python", "modjscc.LinearController(10).decode(float('nan'), 1)", "error",
     "LinearController.decode", r"^InvalidParameter: b = nan"),
    ("python", "modjscc.TwoSidedSensor().encode(1.0, 1.0, prior_mean=float('inf'))", "error",
     "TwoSidedSensor.encode", r"^InvalidParameter: prior_mean = inf"),
    ("python", "modjscc.LinearSensor().encode(1e300, 1e-300)", "error", "LinearSensor.encode",
     r"^OutsideSupportedRange"),
    ("python", "modjscc.TwoSidedController(10).filtered_variance(1e308, 1e308)", "error",
     "TwoSidedController.filtered_variance", r"^OutsideSupportedRange"),
    ("python", "modjscc.from_db(1e5)", "error", "from_db", r"^InvalidParameter: db = 100000"),
    ("python", "modjscc.from_db('x')", "error", "from_db", r"^TypeError: db must"),
    ("python", "modjscc.to_db(0)", "error", "to_db", r"^InvalidParameter: ratio = 0"),
    ("python", "modjscc.posterior_mean(0.1, 0.2, 0, 1.6, 2.2, -1e5)", "error", "posterior_mean",
     r"^InvalidParameter: snr_db = -100000"),
    ("python", "modjscc.ModuloController(0, 1.6, 2.2, 10).moments(0.1, 1e308, pz=1e-3)", "error",
     "ModuloController.moments", r"^OutsideSupportedRange"),
    ("python", "modjscc.simulate('uncertain', l_range=np.array(1.5), runs=4, horizon=3)", "error",
     "simulate", r"^TypeError: l_range must"),
    ("python", "modjscc.table(10, 10, path=b'/x')", "error", "table", r"^TypeError: path must"),
    ("python", "modjscc.unit_power(0.5, 0.0, 1e300)", "error", "unit_power",
     r"^ConflictingParameters: alpha and beta"),
    # 26 s (seed 7, case 4756): hundreds of cells alike to the channel at every e.
    ("cli", ["sdr", "--pz", "5.41", "--delta", "0.0537", "--snr-db", "34.9", "--alpha", "1.6",
             "--beta", "1e6", "--representative", "centroid"], "error", "",
     r"cell and pair evaluations .*outside supported range"),
    ("python", "modjscc.sdr(snr_db=300.0, si_correlation=0.836, alpha=-0.0682, beta=9.18, "
     "delta=0.0843, representative='centroid')", "error", "sdr", r"^OutsideSupportedRange"),
    # P_Z/P_X out of range named only pz (seed 7, case 636): px is named with its value.
    ("python", "modjscc.sdr(snr_db=23.9, px=1e300, pz=1.97e20, alpha=-1.87, beta=-1.57, "
     "delta=5.54)", "error", "sdr", r"^InvalidParameter: pz = .* x px = 1e\+300"),
    # P_Z = P_X (1 - rho_c^2)/rho_c^2 overflowed to inf and was refused as "pz = inf" (seed 1).
    ("python", "modjscc.sdr(snr_db=-97, px=1e300, si_correlation=1.69e-07, alpha=0.7, beta=-1.58, "
     "delta=0.38)", "error", "sdr", r"^InvalidParameter: si_correlation = .*\(px = 1e\+300\)"),
    # 5 to 7 CPU s (seed 1, cases 9680, 14772, 38897): the work budget lowered to 1 CPU s.
    ("cli", ["sdr", "--delta", "+.014572029289258251", "--pz", "+428.42464267703883",
             "--beta=-1.36742000812803877E+00", "--snr-db", "2.59000000000000000E+02", "--px=5.81",
             "--alpha=-2.23505385091202803E-02", "--json"], "either", "sdr_json", ""),
    # q = 0 and |lambda| <= 1: every cost is 0, printed as "(-inf dB)" and drawn as "inf".
    ("cli", ["bounds", "--q", "0", "--lambda", "0.5"], "ok", "text", ""),
    ("cli", ["horizon", "--q", "0", "--lambda", "1", "--horizon", "3", "--plot", "h.png"],
     "error", "", r"^--plot = 'h.png' cannot be drawn: every cost is 0"),
)


def regression_cases():
    """The REGRESSIONS as cases (indices -1, -2, ...)."""
    cases = []
    for number, (face, call, expect, check, must) in enumerate(REGRESSIONS, 1):
        case = Case(-number, face, check if face == "python" else call[0], "regression", expect,
                    OPTIMIZING_LIMIT, note="a fixed failure", check=check, must=must)
        if face == "cli":
            case.argv = call
            out = [a[len("--out="):] for a in call if a.startswith("--out=") and len(a) > 6]
            case.outputs, case.text_output = tuple(out), out[0] if out else ""
        else:
            case.expr = call
            case.context = {"representative": "lattice", "q": 5.0}
        cases.append(case)
    return cases


def must_problems(case, detail):
    """A regression's requirement on what it showed."""
    if case.must and not re.search(case.must, detail):
        return [("regression", f"expected {case.must!r}, got {detail[:300]!r}")]
    return []


COMMANDS = {}


def tier_fractions(cases):
    """The shares of medium and heavy cases: budgets that grow slower than the case count, so
    that a long run is mostly cheap cases."""
    medium = min(0.04, (60 + 0.003 * max(0, cases - 2000)) / max(cases, 1))
    heavy = min(0.004, (6 + 0.0002 * max(0, cases - 2000)) / max(cases, 1))
    return medium, heavy


def cli_fraction(cases):
    """The share of CLI cases when both faces run: a quarter of a short run, and a budget that
    grows slower than the case count (a process start costs some 10 ms; a Python call, 0.2)."""
    return min(0.25, (500 + 0.07 * max(0, cases - 2000)) / max(cases, 1))


def generate(seed, count, faces, commands, only_index=None):
    """The campaign's cases, each from its own stream seeded by (seed, index)."""
    medium, heavy = tier_fractions(count)
    classes = [c for c in CLI_CLASSES if "cli" in faces] + [
        c for c in PYTHON_CLASSES if "python" in faces]
    cli_share = (cli_fraction(count) if faces == {"cli", "python"} else
                 1.0 if "cli" in faces else 0.0)
    cases = []
    for index in range(count) if only_index is None else [only_index]:
        tiers = random.Random(f"{seed}:tier:{index}").random()
        tier = "heavy" if tiers < heavy else "medium" if tiers < heavy + medium else "cheap"
        rng = random.Random(f"{seed}:{index}")
        face = "cli" if rng.random() < cli_share else "python"
        pool = [c for c in classes if c[1] == tier and (c in CLI_CLASSES) == (face == "cli")]
        if not pool:
            pool = [c for c in classes if c[1] == "cheap" and (c in CLI_CLASSES) == (face == "cli")]
        maker = rng.choices([c[3] for c in pool], [c[2] for c in pool])[0]
        case = maker(rng, index, commands)
        case.kind = f"{tier}:{case.kind}"
        cases.append(case)
    return cases


def known(case, problem):
    """True when a failure is one of KNOWN_FAILURES (the regex searches the problem's text and
    the case's call)."""
    text = f"{problem[1]} {case.expr or ''} {' '.join(case.argv or ())}"
    return any(case.face == f and re.fullmatch(t, case.target) and category == problem[0]
               and re.search(m, text) for f, t, category, m in KNOWN_FAILURES)


def main():
    """Parses the options, runs the campaign, prints the summary; exit 1 on a failure."""
    parser = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    parser.add_argument("--cli", help="the modjscc tool (its cases are skipped without it)")
    parser.add_argument("--python-path", help="the folder of the built module modjscc*.so")
    parser.add_argument("--python", default="/usr/bin/python3" if os.path.exists(
        "/usr/bin/python3") else sys.executable, help="the interpreter (with numpy) for the module")
    parser.add_argument("--seed", type=int, default=1)
    parser.add_argument("--cases", type=int, default=2000)
    parser.add_argument("--case", type=int, help="run only this case index")
    parser.add_argument("--jobs", type=int, default=2, help="CLI cases at once")
    parser.add_argument("--strict", action="store_true", help="known failures fail the run too")
    parser.add_argument("--keep", action="store_true", help="keep the case folders")
    parser.add_argument("--list", action="store_true", help="print the cases, run nothing")
    parser.add_argument("--worker", action="store_true", help=argparse.SUPPRESS)
    options = parser.parse_args()
    if options.worker:
        return worker_main(options.python_path)

    options.cli = options.cli and os.path.abspath(options.cli)
    options.python_path = options.python_path and os.path.abspath(options.python_path)
    faces = {f for f, given in (("cli", options.cli), ("python", options.python_path)) if given}
    if not faces:
        parser.error("give --cli, --python-path or both")
    started = time.monotonic()
    problems_at_start = []
    if "cli" in faces:
        COMMANDS.update(read_help(options.cli))
        problems_at_start = help_problems(COMMANDS)
    if "python" in faces:
        problems_at_start += python_coverage_problems(options.python, options.python_path)
    cases = generate(options.seed, options.cases, faces, COMMANDS, options.case)
    if options.case is None or options.case < 0:
        chosen = [c for c in regression_cases() if c.face in faces]
        cases = [c for c in chosen if options.case in (None, c.index)] + (
            cases if options.case is None else [])
    if options.list:
        for case in cases:
            print(case.index, case.face, case.target, case.kind, case.expect, case.note,
                  case.argv if case.face == "cli" else case.expr)
        return 0
    full_is_device = is_device("/dev/full")
    results = run_all(cases, options, full_is_device)
    return report(cases, results, options, problems_at_start, time.monotonic() - started,
                  full_is_device)


def run_all(cases, options, full_is_device):
    """Runs the CLI cases on a pool of --jobs threads and the Python ones in the worker, at once;
    returns {index: (outcome, problems, detail)}."""
    results = {}
    root = tempfile.mkdtemp(prefix="modjscc-fuzz-")
    cli_cases = [c for c in cases if c.face == "cli"]
    python_cases = [c for c in cases if c.face == "python"]

    def run_cli(case):
        if case.expect == "io_failure" and not full_is_device:
            return case.index, ("skipped", [], "/dev/full is not a device here")
        return case.index, run_cli_case(case, options.cli, root, options.keep)

    def run_python():
        worker = PythonWorker(options.python, options.python_path)
        try:
            for case in python_cases:
                results[case.index] = worker.run(case)
        finally:
            worker.stop()

    thread = threading.Thread(target=run_python)
    thread.start()
    with ThreadPoolExecutor(max_workers=options.jobs) as pool:
        for index, result in pool.map(run_cli, cli_cases):
            results[index] = result
    thread.join()
    leftovers = sorted(os.listdir(root)) if not options.keep else []
    if leftovers:
        results["root"] = ("FAIL", [("stray file outside the case folders", f"{leftovers[:5]}")],
                           "")
    if not options.keep:
        shutil.rmtree(root, ignore_errors=True)
    return results


def report(cases, results, options, problems_at_start, seconds, full_is_device):
    """Prints the counts per target and outcome, then every distinct failure with reproducers;
    returns the exit status."""
    counts = defaultdict(Counter)
    groups = defaultdict(list)
    for case in cases:
        outcome, problems, detail = results[case.index]
        counts[f"{case.face} {case.target}"][outcome if not problems else "FAIL"] += 1
        for problem in problems:
            groups[(case.face, case.target, problem[0])].append((case, problem, detail))
    for problem in problems_at_start + results.get("root", ("", [], ""))[1]:
        groups[("setup", "(coverage)", problem[0])].append((None, problem, ""))
    failures = {k: v for k, v in groups.items() if options.strict or not all(
        case is not None and known(case, p) for case, p, _ in v)}
    known_groups = {k: v for k, v in groups.items() if k not in failures}
    failed_cases = {c.index for v in failures.values() for c, _, _ in v if c is not None}
    print(f"fuzz_faces: seed {options.seed}, {len(cases)} cases (cli "
          f"{sum(c.face == 'cli' for c in cases)}, python {sum(c.face == 'python' for c in cases)})"
          f" in {seconds:.1f} s; {len(failures)} distinct failures in {len(failed_cases)} cases"
          f", {len(known_groups)} known")
    if not full_is_device:
        print("  note: /dev/full is not a device on this machine: the I/O failure cases are skipped")
    for target in sorted(counts):
        print(f"  {target:40s} " + "  ".join(f"{k} {v}" for k, v in sorted(counts[target].items())))
    for title, chosen in (("FAILURE", failures), ("known, not fixed", known_groups)):
        for (face, target, category), items in sorted(chosen.items()):
            print(f"\n{title}: [{face} {target}] {category} ({len(items)} cases)")
            for case, problem, detail in items[:3]:
                if case is None:
                    print(f"  {problem[1]}")
                    continue
                print(f"  case {case.index} ({case.kind}, {case.note}): {problem[1]}")
                if detail:
                    print(f"    got: {detail[:300]}")
                print("    reproduce: " + (cli_reproducer(case, options.cli) if face == "cli"
                                          else python_reproducer(case, options.python_path,
                                                                 options.python)))
    slowest = sorted((c.context.get("seconds", 0), c.index, c.face, c.target) for c in cases)[-3:]
    print("\nslowest cases: " + ", ".join(f"#{i} {f} {t} {s:.2f} s" for s, i, f, t in slowest))
    by_class = Counter()
    for case in cases:
        by_class[f"{case.face} {case.kind}"] += case.context.get("seconds", 0)
    print("seconds by class (CLI: wall, Python: CPU): " + ", ".join(
        f"{k} {v:.1f}" for k, v in by_class.most_common()))
    print(f"{len(cases) - len(failed_cases)} passed, {len(failed_cases)} failed")
    return 1 if failures else 0


if __name__ == "__main__":
    sys.exit(main())
