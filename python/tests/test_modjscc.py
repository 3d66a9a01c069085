"""Tests of the Python module `modjscc` (standard-library unittest).

Every number is compared with == against what the C++ code computes: the command-line tool's
JSON and CSV output (17 significant digits, which round-trip exactly) and a small C++ reference
program printing exact hexadecimal doubles. Run through CTest (`ctest -R python_module`), or by
hand:

    PYTHONPATH=build/python MODJSCC_CLI=build/tools/modjscc \
    MODJSCC_PYTHON_REFERENCE=build/python/modjscc_python_reference \
    /usr/bin/python3 -m unittest discover -s python/tests -v
"""

import csv
import io
import json
import math
import os
import pydoc
import re
import shutil
import subprocess
import sys
import threading
import unittest
from pathlib import Path

import numpy as np

import modjscc

try:  # SciPy's DARE solver, when installed, as a third reference for riccati()
    import scipy.linalg as scipy_linalg
except ImportError:
    scipy_linalg = None

ROOT = Path(__file__).resolve().parents[2]


def _program(variable, fallback):
    """The program named by the environment (CTest sets it; empty: not built), else the default
    build folder's."""
    if variable in os.environ:
        return os.environ[variable] or None
    candidate = ROOT / "build" / fallback
    return str(candidate) if candidate.exists() else None


CLI = _program("MODJSCC_CLI", "tools/modjscc")
REFERENCE = _program("MODJSCC_PYTHON_REFERENCE", "python/modjscc_python_reference")


def run_cli(*arguments):
    """Runs the CLI and returns its stdout (raises on a non-zero exit)."""
    out = subprocess.run([CLI, *map(str, arguments)], check=True, capture_output=True, text=True)
    return out.stdout


def cli_json(*arguments):
    return json.loads(run_cli(*arguments, "--json"))


def reference_lines():
    out = subprocess.run([REFERENCE], check=True, capture_output=True, text=True).stdout
    cases = []
    for line in out.splitlines():
        head, tail = line.split(" | ")
        fields = head.split()
        tag = fields[0]
        rep = None
        if fields[1] in ("lattice", "centroid"):
            rep = fields[1]
            fields = fields[2:]
        else:
            fields = fields[1:]
        inputs = [float.fromhex(v) for v in fields]
        outputs = [float.fromhex(v) for v in tail.split()]
        cases.append((tag, rep, inputs, outputs))
    return cases


# ---------------------------------------------------------------------------------------------
@unittest.skipUnless(CLI, "set MODJSCC_CLI to the modjscc command-line tool")
class CliEquality(unittest.TestCase):
    """The module against `modjscc ... --json` (and CSV), bit for bit."""

    SDR_CASES = [
        dict(snr_db=10, px=1, pz=0.111111, alpha=0, beta=1.6, delta=2.2),
        dict(snr_db=6, px=1.3, si_correlation=0.9, alpha=0.75, beta=-1.18, delta=3.2,
             representative="centroid"),
        dict(snr_db=6, px=1.3, si_correlation=0.9, alpha=0.75, beta=-1.18, delta=3.2,
             representative="centroid", normalize=True),
        dict(snr_db=20.5, px=2.5, pz=0.07, alpha=0.3, beta=2.1, delta=0.9,
             relative_tolerance=1e-11),
        dict(snr=7.25, px=1, pz=0.5, alpha=1.0, beta=0.0, delta=1.5),
        dict(snr_db=-3, px=0.4, pz=3.0, alpha=0.7, beta=0.7, delta=2.0),
    ]

    @staticmethod
    def flags(case):
        args = []
        for key, value in case.items():
            if key == "normalize":
                if value:
                    args.append("--normalize")
                continue
            args += ["--" + key.replace("_", "-"), repr(value) if isinstance(value, float)
                     else str(value)]
        return args

    def test_sdr_matches_cli(self):
        for case in self.SDR_CASES:
            with self.subTest(case=case):
                expected = cli_json("sdr", *self.flags(case))
                got = modjscc.sdr(**case, details=True)
                for key, value in expected.items():
                    self.assertEqual(got[key], value, key)
                self.assertIsInstance(modjscc.sdr(**case), float)
                self.assertEqual(modjscc.sdr(**case), expected["sdr"])
                if not case.get("normalize"):
                    power = modjscc.power(case["alpha"], case["beta"], case["delta"],
                                          case.get("representative", "lattice"))
                    self.assertEqual(power, expected["power"])

    def test_sdr_array_matches_cli_input_loop(self):
        rows = []
        snr_db = np.linspace(-5.0, 30.0, 8)
        pz = np.array([0.05, 0.3])[:, None]
        for p in pz[:, 0]:
            for s in snr_db:
                rows.append((s, 1.7, p, 0.2, 1.4, 2.6, "centroid"))
        text = "snr_db,px,pz,alpha,beta,delta,representative\n" + "".join(
            ",".join(repr(v) if isinstance(v, float) else str(v) for v in row) + "\n"
            for row in rows)
        path = Path(os.environ.get("TMPDIR", "/tmp")) / f"modjscc_py_sdr_{os.getpid()}.csv"
        path.write_text(text)
        try:
            table = list(csv.DictReader(io.StringIO(run_cli("sdr", "--input", path))))
        finally:
            path.unlink()
        got = modjscc.sdr(snr_db=snr_db, px=1.7, pz=pz, alpha=0.2, beta=1.4, delta=2.6,
                          representative="centroid", details=True)
        self.assertEqual(got["sdr"].shape, (2, 8))
        flat = {key: np.asarray(value).reshape(-1) if isinstance(value, np.ndarray) else value
                for key, value in got.items()}
        for i, row in enumerate(table):
            for key in ("snr_db", "px", "pz", "power", "sdr", "sdr_db", "distortion",
                        "error_estimate", "sdr_linear", "sdr_two_sided", "sdr_no_si"):
                self.assertEqual(flat[key][i], float(row[key]), f"row {i} {key}")
            self.assertEqual(flat["admissible"][i], row["admissible"] == "true")

    def test_optimize_matches_cli(self):
        cases = [dict(snr_db=10, pz=0.111111),
                 dict(snr_db=6, px=1.3, si_correlation=0.9, representative="centroid"),
                 dict(snr=30.0, px=2.0, pz=0.5)]
        for case in cases:
            with self.subTest(case=case):
                expected = cli_json("optimize", *self.flags(case))
                got = modjscc.optimize(**case)
                for key, value in expected.items():
                    self.assertEqual(got[key], value, key)
                self.assertIsInstance(got["sdr"], float)
                self.assertIsInstance(got["evaluations"], int)

    def test_sloped_family_matches_cli(self):
        case = dict(snr_db=10, pz=0.111111, family="sloped")
        expected = cli_json("optimize", *self.flags(case))
        got = modjscc.optimize(**case)
        for key, value in expected.items():
            if isinstance(value, list):
                np.testing.assert_array_equal(got[key], np.array(value), key)
            else:
                self.assertEqual(got[key], value, key)
        with self.assertRaises(modjscc.InvalidParameter):
            modjscc.optimize(snr_db=10, pz=0.1, family="curved")

    def test_ceiling_matches_cli(self):
        case = dict(snr_db=0, pz=1.0)
        expected = cli_json("ceiling", *self.flags(case))
        got = modjscc.ceiling(**case)
        for key, value in expected.items():
            if isinstance(value, list) and value and isinstance(value[0], float):
                np.testing.assert_array_equal(got[key], np.array(value), key)
            else:
                self.assertEqual(got[key], value, key)
        self.assertGreaterEqual(got["sdr"], got["sdr_modulo"] * (1 - 1e-9))
        self.assertLessEqual(got["power"], 1.0)
        self.assertIn("seconds", got)
        with self.assertRaises(modjscc.InvalidParameter) as caught:
            modjscc.ceiling(snr_db=50, pz=1.0)
        self.assertIn("snr_db = 50", str(caught.exception))

    def test_optimize_array_equals_scalar_calls(self):
        snr_db = np.array([[3.0], [12.0]])
        got = modjscc.optimize(snr_db=snr_db, pz=[0.1, 0.4])
        self.assertEqual(got["alpha"].shape, (2, 2))
        self.assertEqual(got["status"].shape, (2, 2))
        for i in range(2):
            for j in range(2):
                one = modjscc.optimize(snr_db=float(snr_db[i, 0]), pz=[0.1, 0.4][j])
                for key in ("alpha", "beta", "delta", "power", "sdr", "sdr_db", "evaluations",
                            "status", "message", "sdr_error_estimate"):
                    self.assertEqual(got[key][i, j], one[key], key)

    def check_bounds(self, expected, got):
        for key, value in expected.items():
            if isinstance(value, dict):
                for inner, v in value.items():
                    self.assertEqual(got[key][inner], v, f"{key}.{inner}")
            else:
                self.assertEqual(got[key], value, key)

    def test_bounds_matches_cli(self):
        cases = [
            ({}, []),
            (dict(sigma_z2=0.125), ["--sigma-z2", "0.125"]),
            (dict(alpha=0.75, beta=-1.18, delta=3.2, representative="centroid", normalize=True,
                  sigma_z2=0.125),
             ["--alpha", "0.75", "--beta", "-1.18", "--delta", "3.2", "--representative",
              "centroid", "--normalize", "--sigma-z2", "0.125"]),
            (dict(lambda_=1.5, sigma_w2=0.5, snr_db=10, q=2, r=0.5, si_correlation=0.8,
                  representative="centroid"),
             ["--lambda", "1.5", "--sigma-w2", "0.5", "--snr-db", "10", "--q", "2", "--r", "0.5",
              "--si-correlation", "0.8", "--representative", "centroid"]),
        ]
        for kwargs, flags in cases:
            with self.subTest(kwargs=kwargs):
                self.check_bounds(cli_json("bounds", *flags), modjscc.bounds(**kwargs))

    def test_bounds_array_equals_scalar_calls(self):
        got = modjscc.bounds(snr_db=[6.0, 9.0], alpha=0.0, beta=1.0, delta=3.0)
        for i, snr_db in enumerate([6.0, 9.0]):
            one = modjscc.bounds(snr_db=snr_db, alpha=0.0, beta=1.0, delta=3.0)
            self.assertEqual(got["achievable"][i], one["achievable"])
            self.assertEqual(got["modulo"]["P"][i], one["modulo"]["P"])
            self.assertEqual(got["two_sided"]["cost"][i], one["two_sided"]["cost"])
            self.assertEqual(got["si_model"][i], one["si_model"])

    def check_simulation(self, kwargs, flags):
        text = run_cli("simulate", *flags, "--quiet")
        rows = list(csv.DictReader(line for line in text.splitlines()
                                   if not line.startswith("#")))
        got = modjscc.simulate(**kwargs)
        self.assertEqual(len(rows), len(got["t"]))
        for i, row in enumerate(rows):
            self.assertEqual(int(row["t"]), got["t"][i])
            self.assertEqual(float(row["cost_mean"]), got["cost_mean"][i])
            self.assertEqual(float(row["cost_stderr"]), got["cost_stderr"][i])
            if got["predicted_cost"] is None:
                self.assertEqual(row["predicted_cost"], "")
            else:
                self.assertEqual(float(row["predicted_cost"]), got["predicted_cost"][i])
        js = json.loads(run_cli("simulate", *flags, "--quiet", "--json"))
        for key in ("scheme", "runs", "horizon", "prediction", "channel_power", "seed", "alpha",
                    "beta", "delta", "representative"):
            if key in js:
                self.assertEqual(got[key], js[key], key)
        self.assertEqual(got["cost_mean"][-1], js["cost_mean"])

    def test_simulate_matches_cli(self):
        self.check_simulation(
            dict(scheme="modulo", alpha=0.75, beta=-1.18, delta=3.2, representative="centroid",
                 normalize=True, runs=64, horizon=12, seed=3),
            ["--scheme", "modulo", "--alpha", "0.75", "--beta", "-1.18", "--delta", "3.2",
             "--representative", "centroid", "--normalize", "--runs", "64", "--horizon", "12",
             "--seed", "3"])
        self.check_simulation(
            dict(scheme="two_sided", sigma_z2=0.125, runs=50, horizon=8),
            ["--scheme", "two-sided", "--sigma-z2", "0.125", "--runs", "50", "--horizon", "8"])
        self.check_simulation(
            dict(scheme="uncertain", encoder="linear", scaling="random", l_range="1/2,2",
                 runs=40, horizon=9),
            ["--scheme", "uncertain", "--encoder", "linear", "--scaling", "random",
             "--l-range", "1/2,2", "--runs", "40", "--horizon", "9"])
        self.check_simulation(
            dict(scheme="tracking", alpha=0.0, beta=1.0, delta=3.0, reference=5,
                 r_range=(0.5, 2.0), runs=32, horizon=7),
            ["--scheme", "tracking", "--alpha", "0", "--beta", "1", "--delta", "3",
             "--reference", "5", "--r-range", "0.5,2", "--runs", "32", "--horizon", "7"])
        self.check_simulation(
            dict(scheme="uncertain", encoder="linear", scaling="random",
                 control_weight_range=(5 / 3, 15), runs=40, horizon=9),
            ["--scheme", "uncertain", "--encoder", "linear", "--scaling", "random",
             "--control-weight-range", "1.6666666666666667,15", "--runs", "40", "--horizon", "9"])
        self.check_simulation(
            dict(scheme="tracking", encoder="linear", scaling="random", runs=24, horizon=8,
                 shortcuts={"draw": "shared", "power_factor": 0.925, "decoder_si": "none",
                            "tracking_cost": "state-and-control", "eta_start": "reference"}),
            ["--scheme", "tracking", "--encoder", "linear", "--scaling", "random", "--runs", "24",
             "--horizon", "8", "--draw", "shared", "--power-factor", "0.925", "--decoder-si",
             "none", "--tracking-cost", "state-and-control", "--eta-start", "reference"])
        with self.assertRaises(modjscc.ConflictingParameters):
            modjscc.simulate(scheme="linear", shortcuts={"si_noise": "state-power"})
        with self.assertRaises(modjscc.InvalidParameter):
            modjscc.simulate(scheme="uncertain", shortcuts={"no_such_switch": "on"})

    def test_version_matches_cli(self):
        self.assertEqual(modjscc.__version__, "0.1.0")
        self.assertIn(" " + modjscc.__version__ + " ", run_cli("--version"))


# ---------------------------------------------------------------------------------------------
def cli_flags(kwargs):
    """The command line of a Python call's keyword arguments: keyword k is the flag --k with
    dashes (lambda_ is --lambda), True a bare flag, a (low, high) range the text LOW,HIGH, every
    float in its repr (which both faces read back exactly)."""
    args = []
    for key, value in kwargs.items():
        flag = "--" + key.rstrip("_").replace("_", "-")
        if value is True:
            args.append(flag)
        elif isinstance(value, tuple):
            args += [flag, ",".join(str(v) for v in value)]
        else:
            args += [flag, repr(value) if isinstance(value, float) else str(value)]
    return args


def as_flags(message, keywords):
    """A Python error message with its keywords spelled as the command line's flags."""
    for keyword in sorted(set(keywords), key=len, reverse=True):
        flag = "--" + keyword.rstrip("_").replace("_", "-")
        message = re.sub(r"(?<![\w-])" + re.escape(keyword) + r"(?![\w-])", flag, message)
    return message


@unittest.skipUnless(CLI, "set MODJSCC_CLI to the modjscc command-line tool")
class SameRequestSameAnswer(unittest.TestCase):
    """One request through both faces: the same numbers, and for bad requests the same kind of
    error with the same message (spelled with flags on the command line, exit status 2)."""

    E = modjscc
    BAD = [
        # (job, keyword arguments, the error kind)
        ("sdr", dict(snr_db=10, pz=0.1, alpha=0, beta=1, delta=-1.0), E.InvalidParameter),
        ("sdr", dict(snr_db=math.nan, pz=0.1, alpha=0, beta=1, delta=2), E.InvalidParameter),
        ("sdr", dict(snr_db=10, pz=0.1, alpha=0, beta=1, delta=2, representative="middle"),
         E.InvalidParameter),
        ("sdr", dict(snr_db=10, pz=0.1, alpha=0, beta=1, delta=2, relative_tolerance=1e-20),
         E.InvalidParameter),
        ("sdr", dict(snr_db=10, pz=0.1, si_correlation=0.9, alpha=0, beta=1, delta=2),
         E.ConflictingParameters),
        ("sdr", dict(snr_db=10, snr=3.0, pz=0.1, alpha=0, beta=1, delta=2),
         E.ConflictingParameters),
        ("sdr", dict(snr_db=10, pz=0.1, beta=1, delta=2), E.MissingParameter),
        ("sdr", dict(pz=0.1, alpha=0, beta=1, delta=2), E.MissingParameter),
        ("sdr", dict(snr_db=10, pz=1, alpha=1, beta=1, delta=1e-9), E.OutsideSupportedRange),
        ("optimize", dict(snr_db=10, pz=0), E.InvalidParameter),
        ("optimize", dict(snr_db=400.0, pz=1), E.InvalidParameter),
        ("optimize", dict(snr_db=10), E.MissingParameter),
        ("optimize", dict(snr_db=10, si_correlation=1.5), E.InvalidParameter),
        ("bounds", dict(r=0), E.InvalidParameter),
        ("bounds", dict(lambda_=math.nan), E.InvalidParameter),
        ("bounds", dict(sigma_z2=0.1, si_correlation=0.9), E.ConflictingParameters),
        ("bounds", dict(alpha=1, beta=1), E.MissingParameter),
        ("bounds", dict(alpha=0.8, beta=-1.15, delta=3.15), E.ConflictingParameters),
        ("bounds", dict(normalize=True), E.ConflictingParameters),
        ("bounds", dict(lambda_=30), E.NoSteadyState),
        ("horizon", dict(horizon=0), E.InvalidParameter),
        ("horizon", dict(), E.MissingParameter),
        ("horizon", dict(horizon=5, schedule="weekly"), E.InvalidParameter),
        ("horizon", dict(horizon=5, q=-2), E.InvalidParameter),
        ("simulate", dict(scheme="modulos"), E.InvalidParameter),
        ("simulate", dict(scheme="linear", runs=1), E.InvalidParameter),
        ("simulate", dict(scheme="linear", horizon=0), E.InvalidParameter),
        ("simulate", dict(scheme="uncertain", l_range=(3, 1)), E.InvalidParameter),
        ("simulate", dict(scheme="tracking", r_range=(0, 3)), E.InvalidParameter),
        ("simulate", dict(scheme="tracking", reference=math.inf), E.InvalidParameter),
        ("simulate", dict(scheme="linear", mse_update="authors"), E.ConflictingParameters),
        ("simulate", dict(scheme="modulo", scaling="random"), E.ConflictingParameters),
        ("simulate", dict(scheme="linear", encoder="linear"), E.ConflictingParameters),
        ("simulate", dict(scheme="uncertain", encoder="two-sided"), E.ConflictingParameters),
        ("simulate", dict(scheme="linear", alpha=1, beta=1, delta=3), E.ConflictingParameters),
        ("simulate", dict(scheme="modulo", alpha=2, beta=2, delta=3), E.ConflictingParameters),
        ("simulate", dict(scheme="modulo", alpha=1), E.MissingParameter),
        ("simulate", dict(scheme="tracking", encoder="two-sided", r_range=(0.5, 2)),
         E.ConflictingParameters),
    ]

    def test_bad_requests_fail_alike(self):
        for job, kwargs, kind in self.BAD:
            with self.subTest(job=job, kwargs=kwargs):
                call = dict(kwargs)
                if job == "simulate":
                    scheme = call.pop("scheme")
                    python = lambda: modjscc.simulate(scheme, **call)
                else:
                    python = lambda: getattr(modjscc, job)(**call)
                with self.assertRaises(kind) as caught:
                    python()
                error = caught.exception
                out = subprocess.run([CLI, job, *cli_flags(kwargs)], capture_output=True,
                                     text=True)
                self.assertEqual(out.returncode, 2, out.stderr)
                expected = str(error)
                if isinstance(error, modjscc.ParameterError):
                    expected = as_flags(expected, error.names)
                self.assertEqual(out.stderr, "modjscc: error: " + expected + "\n")

    def test_horizon_matches_cli(self):
        for kwargs in (dict(horizon=6), dict(horizon=5, sigma_z2=0.125, schedule="adaptive"),
                       dict(horizon=4, lambda_=1.2, snr_db=3.0, si_correlation=0.8,
                            representative="centroid")):
            with self.subTest(kwargs=kwargs):
                text = run_cli("horizon", *cli_flags(kwargs))
                rows = list(csv.DictReader(line for line in text.splitlines()
                                           if not line.startswith("#")))
                got = modjscc.horizon(**kwargs)
                self.assertEqual(len(rows), kwargs["horizon"])
                for column in rows[0]:  # the CLI's columns, as numpy arrays
                    self.assertIsInstance(got[column], np.ndarray, column)
                for i, row in enumerate(rows):
                    self.assertEqual(int(row["T"]), got["T"][i])
                    for key in ("two_sided_cost", "linear_cost", "modulo_cost"):
                        self.assertEqual(float(row[key]), got[key][i], key)
                self.assertIn(got["description"], text)


# ---------------------------------------------------------------------------------------------
@unittest.skipUnless(REFERENCE, "set MODJSCC_PYTHON_REFERENCE to modjscc_python_reference")
class ReferenceEquality(unittest.TestCase):
    """The module against the C++ library called directly (python/tests/reference.cpp)."""

    @classmethod
    def setUpClass(cls):
        cls.cases = reference_lines()
        cls.by_tag = {}
        for case in cls.cases:
            cls.by_tag.setdefault(case[0], []).append(case)

    def test_every_kind_present(self):
        for tag in ("power", "unit_power", "from_db", "posterior", "modulo_encode",
                    "linear_encode", "linear_decode", "two_sided_encode", "two_sided_decode",
                    "table"):
            self.assertIn(tag, self.by_tag)
        self.assertGreaterEqual(len(self.by_tag["posterior"]), 100)

    def test_scalar_calls(self):
        for tag, rep, x, expected in self.cases:
            with self.subTest(tag=tag, rep=rep, inputs=x):
                if tag == "power":
                    got = [modjscc.power(*x, representative=rep)]
                elif tag == "unit_power":
                    got = list(modjscc.unit_power(*x, representative=rep))
                elif tag == "from_db":
                    got = [modjscc.from_db(x[0])]
                elif tag == "posterior":
                    alpha, beta, delta, snr_db, b, y, mu, v, pz, p_enc = x
                    m = modjscc.posterior_moments(b, y, alpha, beta, delta, snr_db, mu, v, pz,
                                                  p_enc, representative=rep)
                    controller = modjscc.ModuloController(alpha, beta, delta, snr_db, rep)
                    got = [m["mean"], m["variance"], m["log_evidence"], float(m["cells"]),
                           controller.decode(b, y, mu, v, pz, p_enc)]
                    self.assertEqual(modjscc.posterior_mean(b, y, alpha, beta, delta, snr_db,
                                                            mu, v, pz, p_enc, rep), expected[0])
                    self.assertEqual(controller.moments(b, y, mu, v, pz, p_enc)["variance"],
                                     expected[1])
                elif tag == "modulo_encode":
                    alpha, beta, delta, xv, p_enc = x
                    got = [modjscc.ModuloSensor(alpha, beta, delta, rep).encode(xv, p_enc)]
                elif tag == "linear_encode":
                    got = [modjscc.LinearSensor().encode(*x)]
                elif tag == "linear_decode":
                    c = modjscc.LinearController(x[0])
                    got = [c.decode(*x[1:]), c.filtered_variance(*x[4:])]
                elif tag == "two_sided_encode":
                    got = [modjscc.TwoSidedSensor().encode(*x)]
                elif tag == "two_sided_decode":
                    c = modjscc.TwoSidedController(x[0])
                    got = [c.decode(*x[1:]), c.filtered_variance(*x[4:])]
                elif tag == "table":
                    got = list(modjscc.table(*x, representative=rep))
                else:
                    self.fail(f"unknown reference line {tag}")
                for g in got:
                    self.assertIsInstance(g, float)
                self.assertEqual(got, expected)

    def test_vectorized_posterior(self):
        for rep in ("lattice", "centroid"):
            rows = [c for c in self.by_tag["posterior"] if c[1] == rep]
            x = np.array([c[2] for c in rows])
            expected = np.array([c[3] for c in rows])
            # posterior_mean's order: b, y, alpha, beta, delta, snr_db, prior_mean, ...
            args = x[:, [4, 5, 0, 1, 2, 3, 6, 7, 8, 9]].T
            # Every argument an array: the decoder changes along the array.
            mean = modjscc.posterior_mean(*args, representative=rep)
            self.assertTrue(np.array_equal(mean, expected[:, 0]))
            m = modjscc.posterior_moments(*args, representative=rep)
            self.assertTrue(np.array_equal(m["variance"], expected[:, 1]))
            self.assertTrue(np.array_equal(m["log_evidence"], expected[:, 2]))
            self.assertTrue(np.array_equal(m["cells"], expected[:, 3].astype(np.int64)))
            self.assertEqual(m["cells"].dtype, np.int64)
            # One controller per encoder and SNR over its samples.
            keys = {tuple(r[:4]) for r in x}
            for key in keys:
                select = np.all(x[:, :4] == key, axis=1)
                c = modjscc.ModuloController(*key, representative=rep)
                got = c.decode(*x[select, 4:].T)
                self.assertTrue(np.array_equal(got, expected[select, 4]))

    def test_vectorized_codecs(self):
        for tag, call in (
                ("linear_encode", lambda x: modjscc.LinearSensor().encode(*x.T)),
                ("two_sided_encode", lambda x: modjscc.TwoSidedSensor().encode(*x.T))):
            rows = self.by_tag[tag]
            x = np.array([c[2] for c in rows])
            self.assertTrue(np.array_equal(call(x), np.array([c[3][0] for c in rows])))
        rows = self.by_tag["table"]
        for rep in ("lattice", "centroid"):
            sel = [c for c in rows if c[1] == rep]
            x = np.array([c[2] for c in sel])
            got = np.stack(modjscc.table(x[:, 0], x[:, 1], rep), axis=1)
            self.assertTrue(np.array_equal(got, np.array([c[3] for c in sel])))


# ---------------------------------------------------------------------------------------------
class Broadcasting(unittest.TestCase):
    FIG3 = dict(alpha=0.75, beta=-1.18, delta=3.2, snr_db=6.0, prior_variance=1.3,
                pz=1.3 * 0.19 / 0.81, p_enc=1.3, representative="centroid")

    def samples(self, n, seed=5):
        rng = np.random.default_rng(seed)
        P = self.FIG3["prior_variance"]
        x = math.sqrt(P) * rng.standard_normal(n)
        y = x + math.sqrt(self.FIG3["pz"]) * rng.standard_normal(n)
        sensor = modjscc.ModuloSensor(0.75, -1.18, 3.2, "centroid")
        b = sensor.encode(x, P) + rng.standard_normal(n) / math.sqrt(modjscc.from_db(6.0))
        return x, y, b

    def test_scalar_in_float_out(self):
        kw = dict(self.FIG3)
        self.assertIsInstance(modjscc.posterior_mean(0.3, 0.2, **kw), float)
        self.assertIsInstance(modjscc.posterior_mean(np.float64(0.3), np.int64(0), **kw), float)
        self.assertIsInstance(modjscc.posterior_mean(np.array(0.3), True, **kw), float)
        self.assertIsInstance(modjscc.power(1, 1, 2), float)
        self.assertIsInstance(modjscc.sdr(snr_db=5, pz=1, alpha=1, beta=1, delta=2), float)
        self.assertIsInstance(modjscc.table(6, 6), tuple)
        self.assertIsInstance(modjscc.table(6, 6)[0], float)
        m = modjscc.posterior_moments(0.3, 0.2, **kw)
        self.assertIsInstance(m["mean"], float)
        self.assertIsInstance(m["cells"], int)
        self.assertIsInstance(modjscc.ModuloController(0.75, -1.18, 3.2, 6).decode(0, 0), float)
        one = modjscc.posterior_mean([0.3], 0.2, **kw)
        self.assertIsInstance(one, np.ndarray)
        self.assertEqual(one.shape, (1,))

    def test_shapes(self):
        kw = dict(self.FIG3)
        b = np.linspace(-2, 2, 4)
        y = np.linspace(-1, 1, 3)[:, None]
        out = modjscc.posterior_mean(b, y, **kw)
        self.assertEqual(out.shape, (3, 4))
        self.assertEqual(out.dtype, np.float64)
        kw["prior_mean"] = np.zeros((2, 1, 1))
        self.assertEqual(modjscc.posterior_mean(b, y, **kw).shape, (2, 3, 4))
        self.assertEqual(modjscc.posterior_mean(np.empty((0, 3)), 0.0, **self.FIG3).shape, (0, 3))
        self.assertEqual(modjscc.power([[1.0, 0.5]], 1.0, [[2.0], [3.0], [4.0]]).shape, (3, 2))
        with self.assertRaisesRegex(ValueError, r"b has shape \(4,\).*y has shape \(3,\)"):
            modjscc.posterior_mean(b, np.zeros(3), **self.FIG3)

    def test_vectorized_equals_elementwise(self):
        x, y, b = self.samples(400)
        kw = dict(self.FIG3)
        vec = modjscc.posterior_mean(b, y, **kw)
        scalar = np.array([modjscc.posterior_mean(float(bi), float(yi), **kw)
                           for bi, yi in zip(b, y)])
        self.assertTrue(np.array_equal(vec, scalar))
        c = modjscc.ModuloController(0.75, -1.18, 3.2, 6.0, "centroid")
        dec = c.decode(b, y, 0.0, kw["prior_variance"], kw["pz"], kw["p_enc"])
        self.assertTrue(np.array_equal(dec, vec))
        sensor = modjscc.ModuloSensor(0.75, -1.18, 3.2, "centroid")
        self.assertTrue(np.array_equal(sensor.encode(x, 1.3),
                                       np.array([sensor.encode(float(v), 1.3) for v in x])))
        # Every element a different setting and encoder.
        alphas = np.linspace(0.1, 1.0, 7)[:, None]
        snr = np.array([0.0, 6.0, 17.5])
        out = modjscc.posterior_mean(b[:3], y[:3], alphas, -1.18, 3.2, snr, 0.2, 1.3,
                                     kw["pz"], 1.1, representative="centroid")
        self.assertEqual(out.shape, (7, 3))
        for i in range(7):
            for j in range(3):
                self.assertEqual(out[i, j], modjscc.posterior_mean(
                    b[j], y[j], alphas[i, 0], -1.18, 3.2, snr[j], 0.2, 1.3, kw["pz"], 1.1,
                    representative="centroid"))

    def test_strided_and_typed_inputs(self):
        x, y, b = self.samples(60)
        kw = dict(self.FIG3)
        base = modjscc.posterior_mean(b, y, **kw)
        grid_b = np.tile(b, (3, 1)).T  # (60, 3), column-major view of the samples
        self.assertTrue(np.array_equal(
            modjscc.posterior_mean(np.asfortranarray(grid_b), y[:, None], **kw)[:, 1], base))
        big = np.zeros(120)
        big[::2] = b
        self.assertTrue(np.array_equal(modjscc.posterior_mean(big[::2], y, **kw), base))
        self.assertTrue(np.array_equal(modjscc.posterior_mean(b[::-1], y[::-1], **kw),
                                       base[::-1]))
        self.assertTrue(np.array_equal(
            modjscc.posterior_mean(b.astype(">f8"), list(y), **kw), base))
        f32 = b.astype(np.float32)
        self.assertTrue(np.array_equal(modjscc.posterior_mean(f32, y, **kw),
                                       modjscc.posterior_mean(f32.astype(np.float64), y, **kw)))
        ints = np.arange(-3, 4)
        self.assertTrue(np.array_equal(modjscc.power(1, 1, ints + 4),
                                       modjscc.power(1, 1, (ints + 4).astype(float))))

    def test_sdr_array_equals_scalar_calls(self):
        snr_db = np.linspace(0, 20, 5)
        si = np.array([0.8, 0.95])[:, None]
        got = modjscc.sdr(snr_db=snr_db, px=2.0, si_correlation=si, alpha=0.3, beta=1.2,
                          delta=2.5)
        self.assertEqual(got.shape, (2, 5))
        for i in range(2):
            for j in range(5):
                self.assertEqual(got[i, j], modjscc.sdr(snr_db=snr_db[j], px=2.0,
                                                        si_correlation=si[i, 0], alpha=0.3,
                                                        beta=1.2, delta=2.5))

    def test_identities(self):
        # alpha = beta is linear: SDR = 1 + alpha^2 SNR + P_X/P_Z (docs/model.md).
        got = modjscc.sdr(snr_db=10, px=1, pz=0.25, alpha=0.8, beta=0.8, delta=[1.0, 2.0, 5.0])
        exact = 1 + 0.64 * 10 + 4
        self.assertTrue(np.allclose(got, exact, rtol=1e-8))
        lin = modjscc.LinearController(6.0)
        self.assertAlmostEqual(lin.filtered_variance(1.0, 1.0, 1.0),
                               1 / (2 + modjscc.from_db(6.0)))

    def test_threads_with_different_encoders(self):
        x, y, b = self.samples(2000)
        codes = [(0.75, -1.18, 3.2, "centroid"), (0.0, 1.6, 2.2, "lattice")]
        expected = [modjscc.ModuloController(a, be, d, 6.0, rep).decode(b, y, 0.0, 1.3, 0.3, 1.3)
                    for a, be, d, rep in codes]
        got = [[], []]

        def work(k):
            a, be, d, rep = codes[k]
            for i in range(0, len(b), 100):  # scalar and short calls, alternating encoders
                got[k].append(modjscc.posterior_mean(b[i:i + 100], y[i:i + 100], a, be, d, 6.0,
                                                     0.0, 1.3, 0.3, 1.3, rep))
                got[k].append(np.array([modjscc.posterior_mean(b[i], y[i], *codes[1 - k][:3],
                                                               6.0, 0.0, 1.3, 0.3, 1.3,
                                                               codes[1 - k][3])]))

        threads = [threading.Thread(target=work, args=(k,)) for k in range(2)]
        for t in threads:
            t.start()
        for t in threads:
            t.join()
        for k in range(2):
            self.assertTrue(np.array_equal(np.concatenate(got[k][0::2]), expected[k]))
            self.assertTrue(np.array_equal(np.concatenate(got[k][1::2]),
                                           expected[1 - k][0::100]))

    def test_gil_released(self):
        x, y, b = self.samples(1 << 18)
        started = threading.Event()

        def work():
            started.set()
            modjscc.posterior_mean(b, y, **self.FIG3)

        thread = threading.Thread(target=work)
        thread.start()
        started.wait()
        count = 0
        while thread.is_alive():
            count += 1
        thread.join()
        # With the GIL held for the whole call this loop could hardly run at all.
        self.assertGreater(count, 1000)


# ---------------------------------------------------------------------------------------------
class Errors(unittest.TestCase):
    def assertNames(self, error, call, *names):
        with self.assertRaises(error) as caught:
            call()
        for name in names:
            self.assertIn(name, str(caught.exception))
        return caught.exception

    def test_invalid_parameters_name_the_parameter(self):
        e = self.assertNames(modjscc.InvalidParameter,
                             lambda: modjscc.sdr(snr_db=10, pz=0.1, alpha=0, beta=1, delta=-1),
                             "delta = -1 is outside the valid range (0, inf)")
        self.assertIsInstance(e, ValueError)
        self.assertEqual(e.name, "delta")
        self.assertEqual(e.value, -1.0)
        self.assertEqual(e.valid_range, "(0, inf)")
        fig3 = dict(alpha=0.75, beta=-1.18, delta=3.2, snr_db=6.0)
        for kwargs, name in ((dict(pz=-1), "pz"), (dict(prior_variance=0), "prior_variance"),
                             (dict(p_enc=math.inf), "p_enc"), (dict(prior_mean=math.nan),
                                                                "prior_mean")):
            with self.subTest(name=name):
                self.assertNames(ValueError,
                                 lambda: modjscc.posterior_mean(0, 0, **fig3, **kwargs),
                                 name + " = ")
        self.assertNames(ValueError, lambda: modjscc.posterior_mean([0, math.nan], 0, **fig3),
                         "b = nan")
        self.assertNames(ValueError, lambda: modjscc.sdr(snr_db=math.inf, pz=1, alpha=1, beta=1,
                                                         delta=1), "snr_db = inf")
        self.assertNames(ValueError, lambda: modjscc.sdr(snr_db=1, px=-2, pz=1, alpha=1, beta=1,
                                                         delta=1), "px = -2")
        self.assertNames(ValueError, lambda: modjscc.sdr(snr_db=1, si_correlation=1.5, alpha=1,
                                                         beta=1, delta=1), "si_correlation = 1.5")
        self.assertNames(ValueError, lambda: modjscc.optimize(snr_db=1, pz=0), "pz = 0")
        self.assertNames(ValueError, lambda: modjscc.table(50, 0), "snr_db = 50")
        self.assertNames(ValueError, lambda: modjscc.table(6, 99), "px_over_pz_db = 99")
        self.assertNames(ValueError, lambda: modjscc.bounds(r=0), "r = 0")
        self.assertNames(ValueError, lambda: modjscc.bounds(sigma_z2=-1), "sigma_z2 = -1")
        self.assertNames(ValueError, lambda: modjscc.ModuloController(1, 1, 0, 6), "delta = 0")
        self.assertNames(ValueError, lambda: modjscc.LinearSensor().encode(1, -1), "p_enc = -1")
        self.assertNames(ValueError, lambda: modjscc.TwoSidedSensor().encode(1, 1, 0, -1),
                         "prior_variance = -1")
        self.assertNames(ValueError, lambda: modjscc.unit_power(0, 0, 1),
                         "alpha and beta send nothing (E[A^2] = 0)")
        self.assertNames(ValueError, lambda: modjscc.simulate("modulo", runs=1), "runs = 1")

    def test_other_value_errors(self):
        self.assertNames(ValueError, lambda: modjscc.power(1, 1, 1, "lattices"),
                         "representative = 'lattices'")
        self.assertNames(ValueError, lambda: modjscc.ModuloSensor(1, 1, 1, "x"), "representative")
        self.assertNames(ValueError, lambda: modjscc.simulate("modulos"), "scheme = 'modulos'")
        self.assertNames(ValueError, lambda: modjscc.simulate("linear", encoder="x"),
                         "encoder = 'x'")
        self.assertNames(ValueError, lambda: modjscc.simulate("uncertain", l_range=(3, 1)),
                         "l_range", "inverted")
        self.assertNames(ValueError, lambda: modjscc.bounds(alpha=0.75, beta=-1.18, delta=3.2),
                         "E[A^2] = 2.33", "normalize rescales")
        self.assertNames(modjscc.NoSteadyState, lambda: modjscc.bounds(lambda_=30),
                         "no finite steady-state cost")
        self.assertTrue(issubclass(modjscc.NoSteadyState, ValueError))
        self.assertNames(modjscc.OutsideSupportedRange,
                         lambda: modjscc.sdr(snr_db=10, pz=1, alpha=1, beta=1, delta=1e-9),
                         "delta = 1e-09")
        self.assertTrue(issubclass(modjscc.OutsideSupportedRange, ValueError))

    def test_type_errors(self):
        self.assertNames(TypeError, lambda: modjscc.sdr(snr_db=1, pz=1, si_correlation=0.9,
                                                        alpha=1, beta=1, delta=1),
                         "pz", "si_correlation")
        self.assertNames(TypeError, lambda: modjscc.sdr(snr_db=1, alpha=1, beta=1, delta=1), "pz")
        self.assertNames(TypeError, lambda: modjscc.sdr(pz=1, alpha=1, beta=1, delta=1),
                         "snr_db")
        self.assertNames(TypeError, lambda: modjscc.sdr(snr_db=1, snr=2, pz=1, alpha=1, beta=1,
                                                        delta=1), "snr")
        self.assertNames(TypeError, lambda: modjscc.sdr(snr_db=1, pz=1, beta=1, delta=1), "alpha")
        self.assertNames(TypeError, lambda: modjscc.bounds(alpha=1), "alpha, beta and delta")
        self.assertNames(TypeError, lambda: modjscc.bounds(sigma_z2=1, si_correlation=0.9),
                         "sigma_z2")
        self.assertNames(TypeError, lambda: modjscc.power("1", 1, 1), "alpha")
        self.assertNames(TypeError, lambda: modjscc.power(1, None, 1), "beta")
        self.assertNames(TypeError, lambda: modjscc.power(1, 1, [1j]), "delta")
        self.assertNames(TypeError, lambda: modjscc.LinearController(), "snr_db")


# ---------------------------------------------------------------------------------------------
class Hostile(unittest.TestCase):
    """Calls that used to return wrong or non-finite values, hang, or fail without naming the
    argument: each now gives a finite right answer or a named refusal."""

    def test_extreme_samples_are_refused_not_wrapped(self):
        sensor = modjscc.ModuloSensor(0.75, -1.18, 3.2)
        with self.assertRaises(modjscc.OutsideSupportedRange):  # the cell index overflowed
            sensor.encode(3e19)
        self.assertGreater(abs(sensor.encode(3e13)), 0)  # still representable: a value
        for bad in (math.nan, math.inf, -math.inf):
            with self.assertRaises(modjscc.InvalidParameter) as caught:
                sensor.encode(bad)
            self.assertEqual(caught.exception.name, "x")
        with self.assertRaises(modjscc.InvalidParameter) as caught:
            modjscc.ModuloController(1e300, 1, 1, 6)
        self.assertEqual(caught.exception.name, "alpha")

    def test_settings_beyond_the_supported_range_name_the_argument(self):
        with self.assertRaises(modjscc.InvalidParameter) as caught:
            modjscc.optimize(snr_db=10, pz=1e-320)
        self.assertEqual(caught.exception.name, "pz")
        with self.assertRaises(modjscc.OutsideSupportedRange):  # used to take 20 s, deaf to ^C
            modjscc.sdr(snr_db=10, pz=1, alpha=0, beta=1, delta=0.01, normalize=True)
        self.assertTrue(math.isfinite(modjscc.sdr(snr_db=10, pz=0.1, alpha=1e6, beta=1.6,
                                                  delta=2.2)))

    def test_a_bad_element_of_an_array_is_named_by_its_index(self):
        with self.assertRaisesRegex(modjscc.InvalidParameter,
                                    r"^at index \(1, 0\): alpha = nan is outside"):
            modjscc.sdr(snr_db=[[10.0], [10.0]], pz=0.1, alpha=[[0.0], [math.nan]], beta=1,
                        delta=2)

    def test_wrong_types_are_named(self):
        calls = [
            (lambda: modjscc.sdr(snr_db="x", pz=1, alpha=0, beta=1, delta=2), "snr_db"),
            (lambda: modjscc.sdr(snr_db=1, pz=1, alpha=0, beta=1, delta=2, normalize="yes"),
             "normalize"),
            (lambda: modjscc.sdr(snr_db=1, pz=1, alpha=0, beta=1, delta=2, details=1), "details"),
            (lambda: modjscc.ModuloSensor("a", 1, 1), "alpha"),
            (lambda: modjscc.ModuloController(1, 1, [2], 6), "delta"),
            (lambda: modjscc.simulate("linear", runs=2.5), "runs"),
            (lambda: modjscc.simulate("linear", lambda_="2"), "lambda_"),
            (lambda: modjscc.simulate(3), "scheme"),
            (lambda: modjscc.bounds(representative=1), "representative"),
            (lambda: modjscc.horizon(5, schedule=None), "schedule"),
        ]
        for call, keyword in calls:
            with self.subTest(keyword=keyword):
                with self.assertRaises(TypeError) as caught:
                    call()
                self.assertIn(keyword, str(caught.exception))
                self.assertNotIn("incompatible function arguments", str(caught.exception))
        with self.assertRaisesRegex(modjscc.InvalidParameter, "seed = '-1'"):
            modjscc.simulate("linear", seed=-1, runs=2, horizon=1)


# ---------------------------------------------------------------------------------------------
class Riccati(unittest.TestCase):
    """riccati() against closed forms, a direct iteration written here, and SciPy's DARE."""

    @staticmethod
    def iterate(lam, q, r, horizon, terminal_q):
        """The scalar recursion backwards from S_{T+1} = terminal_q (independent of the C++)."""
        S = [0.0] * (horizon + 1)
        L = [0.0] * horizon
        S[horizon] = terminal_q
        for t in range(horizon - 1, -1, -1):
            nxt = S[t + 1]
            L[t] = lam * nxt / (nxt + r)
            S[t] = q + lam * lam * r * nxt / (nxt + r)
        return np.array(L), np.array(S)

    def test_scalar_steady_state_closed_form(self):
        L, S = modjscc.riccati(2.0, 5.0, 1.0)
        self.assertIsInstance(L, float)
        self.assertIsInstance(S, float)
        self.assertAlmostEqual(S, 4 + math.sqrt(21), delta=1e-12 * S)
        self.assertAlmostEqual(S, 8.5825756950, places=9)
        self.assertAlmostEqual(L, 1.7912878475, places=9)
        self.assertEqual(modjscc.riccati(), (L, S))  # the Fig. 3 defaults
        for lam, q, r in ((2.0, 5.0, 1.0), (0.5, 0.0, 2.0), (-1.5, 3.0, 0.25), (3.0, 0.0, 1.0),
                          (0.9, 1e-3, 1e3)):
            with self.subTest(lam=lam, q=q, r=r):
                L, S = modjscc.riccati(lambda_=lam, q=q, r=r)
                self.assertAlmostEqual(S, q + lam * lam * r * S / (S + r),
                                       delta=1e-12 * max(S, 1))
                self.assertAlmostEqual(L, lam * S / (S + r), delta=1e-12 * max(abs(L), 1))
                self.assertGreaterEqual(S, 0)

    def test_scalar_horizon_against_direct_iteration(self):
        for lam, q, r, T, qT in ((2.0, 5.0, 1.0, 7, None), (1.2, 0.5, 3.0, 12, 10.0),
                                 (-0.7, 2.0, 0.1, 1, 0.0)):
            with self.subTest(lam=lam, T=T, qT=qT):
                L, S = modjscc.riccati(lam, q, r, horizon=T, terminal_q=qT)
                self.assertEqual(L.shape, (T,))
                self.assertEqual(S.shape, (T + 1,))
                want_L, want_S = self.iterate(lam, q, r, T, q if qT is None else qT)
                np.testing.assert_allclose(L, want_L, rtol=1e-14, atol=0)
                np.testing.assert_allclose(S, want_S, rtol=1e-14, atol=0)
        # A long horizon starts at the steady state.
        L, S = modjscc.riccati(2.0, 5.0, 1.0, horizon=200)
        steady_L, steady_S = modjscc.riccati(2.0, 5.0, 1.0)
        self.assertAlmostEqual(L[0], steady_L, delta=1e-12)
        self.assertAlmostEqual(S[0], steady_S, delta=1e-12 * steady_S)
        self.assertEqual(S[-1], 5.0)

    def dare_residual(self, A, B, Q, R, S):
        B = B.reshape(2, 1)
        gain = np.linalg.solve(B.T @ S @ B + R, B.T @ S @ A)
        return Q + A.T @ S @ A - A.T @ S @ B @ gain - S, gain

    def test_vector_tracking_model(self):
        for lam, q, r in ((2.0, 5.0, 1.0), (0.5, 1.0, 2.0), (-1.3, 0.2, 0.5)):
            with self.subTest(lam=lam, q=q, r=r):
                A = np.array([[lam, 0.0], [-1.0, 1.0]])
                B = np.array([1.0, 0.0])
                Q = q * np.eye(2)
                L, S = modjscc.riccati(A, B, Q, r)
                self.assertEqual(L.shape, (1, 2))
                self.assertEqual(S.shape, (2, 2))
                residual, gain = self.dare_residual(A, B, Q, r, S)
                self.assertLess(np.abs(residual).max(), 1e-9 * np.abs(S).max())
                np.testing.assert_allclose(L, gain, rtol=1e-12, atol=1e-14)
                # The closed loop A - B L is stable.
                self.assertLess(np.abs(np.linalg.eigvals(A - B.reshape(2, 1) @ L)).max(), 1)
                # The recursion iterated here from S = Q.
                P = Q.copy()
                for _ in range(5000):
                    P = Q + A.T @ P @ A - np.outer(A.T @ P @ B, B @ P @ A) / (B @ P @ B + r)
                np.testing.assert_allclose(S, P, rtol=1e-10, atol=1e-12)
                if scipy_linalg is not None:
                    want = scipy_linalg.solve_discrete_are(A, B.reshape(2, 1), Q, np.array([[r]]))
                    np.testing.assert_allclose(S, want, rtol=1e-8, atol=1e-10)
                # Other spellings of B and R.
                L2, S2 = modjscc.riccati(A.tolist(), B.reshape(2, 1), Q, np.array([[r]]))
                self.assertTrue(np.array_equal(L2, L) and np.array_equal(S2, S))

    def test_vector_embeds_the_scalar_one(self):
        A = np.array([[2.0, 0.0], [0.0, 0.0]])
        L, S = modjscc.riccati(A, [1.0, 0.0], np.diag([5.0, 0.0]), 1.0)
        scalar_L, scalar_S = modjscc.riccati(2.0, 5.0, 1.0)
        self.assertAlmostEqual(S[0, 0], scalar_S, delta=1e-12 * scalar_S)
        self.assertAlmostEqual(L[0, 0], scalar_L, delta=1e-12)

    def test_errors_name_the_argument(self):
        A, B, Q = np.array([[2.0, 0.0], [-1.0, 1.0]]), np.array([1.0, 0.0]), np.eye(2)
        cases = (
            (lambda: modjscc.riccati(r=0.0), modjscc.InvalidParameter, "r = 0"),
            (lambda: modjscc.riccati(q=-1.0), modjscc.InvalidParameter, "q = -1"),
            (lambda: modjscc.riccati(lambda_=math.nan), modjscc.InvalidParameter, "lambda_ = nan"),
            (lambda: modjscc.riccati(horizon=0), modjscc.InvalidParameter, "horizon = 0"),
            (lambda: modjscc.riccati(horizon=3, terminal_q=-2.0), modjscc.InvalidParameter,
             "terminal_q = -2"),
            (lambda: modjscc.riccati(terminal_q=1.0), modjscc.ConflictingParameters,
             "terminal_q"),
            (lambda: modjscc.riccati(horizon=2.5), TypeError, "horizon"),
            (lambda: modjscc.riccati(np.eye(3), B, Q, 1.0), modjscc.InvalidParameter, "A = "),
            (lambda: modjscc.riccati(A, [1.0, 0.0, 0.0], Q, 1.0), modjscc.InvalidParameter,
             "B = "),
            (lambda: modjscc.riccati(A, B, [[1.0, 0.5], [0.0, 1.0]], 1.0),
             modjscc.InvalidParameter, "not symmetric"),
            (lambda: modjscc.riccati(A, B, -np.eye(2), 1.0), modjscc.InvalidParameter,
             "not positive semidefinite"),
            (lambda: modjscc.riccati(A, B, Q, -1.0), modjscc.InvalidParameter, "R = -1"),
            (lambda: modjscc.riccati([[math.inf, 0], [0, 1]], B, Q, 1.0),
             modjscc.InvalidParameter, "A = inf"),
            (lambda: modjscc.riccati(A, B, Q, "1"), TypeError, "R"),
            (lambda: modjscc.riccati(np.diag([2.0, 3.0]), B, Q, 1.0), modjscc.NoSteadyState,
             "does not settle"),
        )
        for call, kind, text in cases:
            with self.subTest(text=text):
                with self.assertRaises(kind) as caught:
                    call()
                self.assertIn(text, str(caught.exception))
                self.assertNotIn("incompatible function arguments", str(caught.exception))


# ---------------------------------------------------------------------------------------------
class TableRowsAndSiCorrelation(unittest.TestCase):
    """table_rows() against the CSV parsed here, and table(si_correlation=...)."""

    def read_csv(self, representative):
        path = ROOT / "data" / f"optimum_{representative}.csv"
        with open(path, newline="") as f:
            rows = list(csv.reader(line for line in f if not line.startswith("#")))
        return rows[0], rows[1:]

    def test_table_rows_equal_the_file(self):
        for rep in modjscc.REPRESENTATIVES:
            with self.subTest(rep=rep):
                header, rows = self.read_csv(rep)
                got = modjscc.table_rows(rep)
                self.assertEqual(list(got), header)
                for name, column in got.items():
                    self.assertIsInstance(column, np.ndarray)
                    self.assertEqual(len(column), len(rows), name)
                for row in (rows[0], rows[len(rows) // 2], rows[-1]):
                    index = rows.index(row)
                    for name, text in zip(header, row):
                        value = got[name][index]
                        try:
                            number = float(text)
                        except ValueError:
                            self.assertEqual(got[name].dtype.kind, "U", name)
                            self.assertEqual(value, text, name)
                        else:
                            self.assertEqual(got[name].dtype, np.float64, name)
                            self.assertEqual(value, number, name)
                self.assertEqual(set(got["representative"]), {rep})
                grid = modjscc.table_grid(rep)
                self.assertTrue(np.array_equal(np.unique(got["snr_db"]), grid["snr_db"]))
                # The column of P_X/(P_X + P_Z) (whatever its name) is rho_c^2.
                ratio = 10 ** (got["px_over_pz_db"] / 10)
                matching = [n for n, c in got.items() if c.dtype == np.float64 and
                            np.allclose(c, ratio / (1 + ratio), rtol=1e-12, atol=0)]
                self.assertEqual(len(matching), 1, matching)

    def test_table_rows_of_a_path_and_numpy_reading(self):
        path = ROOT / "data" / "optimum_centroid.csv"
        got = modjscc.table_rows(path=path)
        shipped = modjscc.table_rows("centroid")
        self.assertEqual(list(got), list(shipped))
        for name in got:
            self.assertTrue(np.array_equal(got[name], shipped[name]), name)
        with open(path) as f:  # names=True would take the provenance comment for the header
            lines = [line for line in f if not line.startswith("#")]
        parsed = np.genfromtxt(lines, delimiter=",", names=True, dtype=None, encoding=None)
        self.assertEqual(len(parsed), len(got["snr_db"]))
        for name in parsed.dtype.names:
            for i in (0, -1):
                self.assertEqual(parsed[name][i], got[name][i], name)

    def test_si_correlation_equals_its_px_over_pz_db(self):
        for rho in (0.9, 0.5, 0.99):
            with self.subTest(rho=rho):
                # The request layer's conversion: P_Z/P_X = (1 - rho)(1 + rho)/rho^2, in dB.
                ratio_db = 10 * math.log10(1.0 / ((1 - rho) * (1 + rho) / (rho * rho)))
                for rep in modjscc.REPRESENTATIVES:
                    self.assertEqual(modjscc.table(6.5, si_correlation=rho, representative=rep),
                                     modjscc.table(6.5, ratio_db, rep))
        closed = modjscc.table(6.5, 10 * math.log10(0.81 / 0.19))
        np.testing.assert_allclose(modjscc.table(6.5, si_correlation=0.9), closed, rtol=1e-12)
        rho = np.array([[0.5], [0.9]])
        got = modjscc.table([0.0, 6.0, 12.0], si_correlation=rho)
        self.assertEqual(got[0].shape, (2, 3))
        self.assertEqual(got[2][1, 1], modjscc.table(6.0, si_correlation=0.9)[2])

    def test_si_correlation_errors(self):
        cases = (
            (lambda: modjscc.table(6, 10, si_correlation=0.9), modjscc.ConflictingParameters,
             ("px_over_pz_db", "si_correlation")),
            (lambda: modjscc.table(6), modjscc.MissingParameter,
             ("px_over_pz_db", "si_correlation")),
            (lambda: modjscc.table(6, si_correlation=1.0), modjscc.InvalidParameter,
             ("si_correlation = 1",)),
            (lambda: modjscc.table(6, si_correlation=[0.9, 0.1]), modjscc.InvalidParameter,
             ("at index (1,)", "si_correlation = 0.1 ", "the table's grid")),
            (lambda: modjscc.table(None, si_correlation=0.9), TypeError, ("snr_db",)),
        )
        for call, kind, texts in cases:
            with self.subTest(texts=texts):
                with self.assertRaises(kind) as caught:
                    call()
                for text in texts:
                    self.assertIn(text, str(caught.exception))


# ---------------------------------------------------------------------------------------------
class Documentation(unittest.TestCase):
    PUBLIC = ("power", "unit_power", "from_db", "to_db", "sdr", "optimize", "table",
              "table_grid", "posterior_mean", "posterior_moments", "bounds", "simulate",
              "ModuloSensor", "ModuloController", "LinearSensor", "LinearController",
              "TwoSidedSensor", "TwoSidedController", "horizon", "ParameterError",
              "InvalidParameter", "ConflictingParameters", "MissingParameter",
              "OutsideSupportedRange", "NoSteadyState", "riccati", "table_rows")

    def test_docstrings(self):
        self.assertIn("snr_db", modjscc.__doc__)
        for name in self.PUBLIC:
            with self.subTest(name=name):
                doc = getattr(modjscc, name).__doc__
                self.assertTrue(doc and len(doc) > 60, name)
        for cls, methods in ((modjscc.ModuloSensor, ("encode",)),
                             (modjscc.ModuloController, ("decode", "moments")),
                             (modjscc.LinearSensor, ("encode",)),
                             (modjscc.LinearController, ("decode", "filtered_variance")),
                             (modjscc.TwoSidedSensor, ("encode",)),
                             (modjscc.TwoSidedController, ("decode", "filtered_variance"))):
            for method in methods:
                self.assertGreater(len(getattr(cls, method).__doc__), 60)
        self.assertIn("lambda_", modjscc.bounds.__doc__)
        self.assertIn("dB", modjscc.sdr.__doc__)

    def test_help_renders(self):
        text = pydoc.render_doc(modjscc, renderer=pydoc.plaintext)
        for name in self.PUBLIC:
            self.assertIn(name, text)
        self.assertIn("posterior_mean(b: object, y: object", text)


if __name__ == "__main__":
    unittest.main()
