"""A Python environment drives the learners in process and through the pipe alike: the same
function (share/examples/python/throw_env.py) as manifold-learn's and power-learn's --env, and
in process through dmptk.manifold_learn and dmptk.power_learn, gives byte-identical results
and roll-out logs, for every option the keywords mirror; a bad keyword raises the tool's
message with its options shown as keywords."""
import os
import re
import shutil
import subprocess
import sys
import tempfile
import unittest

import dmptk

SRC = os.environ["DMPTK_SOURCE"]
BIN = os.environ["DMPTK_BIN"]
sys.path.insert(0, os.path.join(SRC, "share/examples/python"))
import throw_env  # noqa: E402

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
import noisy_env  # noqa: E402

ENV = f"{sys.executable} {os.path.join(SRC, 'share/examples/python/throw_env.py')}"
NOISY = f"{sys.executable} {os.path.abspath(noisy_env.__file__)}"


def run(*args):
    p = subprocess.run([os.path.join(BIN, args[0]), "-q", *args[1:]], capture_output=True,
                       env={**os.environ, "ASAN_OPTIONS": "detect_leaks=0"})
    if p.returncode != 0:
        raise AssertionError(p.stderr.decode())


def tool_error(*args):
    """A tool's usage message, its options shown as the binding's keywords (--stall-fraction
    as stall_fraction), without the tool's name and its pointer to --help."""
    p = subprocess.run([os.path.join(BIN, args[0]), "-q", *args[1:]], capture_output=True,
                       env={**os.environ, "ASAN_OPTIONS": "detect_leaks=0"})
    assert p.returncode == 2, (args, p.returncode, p.stderr)
    line = p.stderr.decode().strip()
    prefix, suffix = args[0] + ": ", f" (try '{args[0]} --help')"
    assert line.startswith(prefix) and line.endswith(suffix), line
    return re.sub(r"--([a-z][a-z-]*)", lambda m: m.group(1).replace("-", "_"),
                  line[len(prefix):-len(suffix)])


def read(path):
    with open(path, "rb") as f:
        return f.read()


class Pipe(unittest.TestCase):
    def setUp(self):
        self.tmp = tempfile.TemporaryDirectory()
        self.d = self.tmp.name
        self.db = os.path.join(self.d, "db")
        shutil.copytree(os.path.join(SRC, "data/throw-db"), self.db,
                        ignore=shutil.ignore_patterns("cache"))

    def tearDown(self):
        self.tmp.cleanup()

    def path(self, name):
        return os.path.join(self.d, name)

    def test_the_python_throw_is_throw_sims(self):
        # The shipped examples were planned by throw-sim to land on their queries.
        db = dmptk.Database(self.db)
        index = db.index()
        for i, id_ in enumerate(index.ids):
            landed = throw_env.throw(db.example(id_).to_table())
            self.assertAlmostEqual(landed["x"], index.queries[i, 0], delta=1e-9)
            self.assertAlmostEqual(landed["y"], index.queries[i, 1], delta=1e-9)

    def test_manifold_learn(self):
        for method in ("secant", "fd", "const"):
            with self.subTest(method=method):
                run("manifold-learn", "--db", self.db, "-t", "x=2.1,y=0.2", "-e", ENV,
                    "--method", method, "--max-rollouts", "6", "--precision", "1e-6",
                    "--log", self.path(f"pipe-{method}.log"), "-o", self.path(f"pipe-{method}.csv"))
                r = dmptk.manifold_learn(self.db, {"x": 2.1, "y": 0.2}, throw_env.throw,
                                         method=method, max_rollouts=6, precision=1e-6,
                                         log=self.path(f"in-{method}.log"))
                dmptk.write_dmps(self.path(f"in-{method}.csv"), [r.dmp])
                self.assertEqual(read(self.path(f"in-{method}.csv")),
                                 read(self.path(f"pipe-{method}.csv")))
                self.assertEqual(read(self.path(f"in-{method}.log")),
                                 read(self.path(f"pipe-{method}.log")))
                self.assertGreater(r.rollouts, 1)

    def test_power_and_cmaes(self):
        (start,) = dmptk.generalize(self.db, [[2.0, 0.0]])
        dmptk.write_dmps(self.path("start.csv"), [start])
        for method in ("power", "cmaes"):
            with self.subTest(method=method):
                run("power-learn", "-t", "x=2.2,y=0.1", "-e", ENV, "--method", method,
                    "--max-rollouts", "12", "--seed", "7", "--log", self.path(f"pipe-{method}.log"),
                    "-o", self.path(f"pipe-{method}.csv"), self.path("start.csv"))
                (again,) = dmptk.read_dmps(self.path("start.csv"))
                r = dmptk.power_learn(again, {"x": 2.2, "y": 0.1}, throw_env.throw, method=method,
                                      max_rollouts=12, seed=7, log=self.path(f"in-{method}.log"))
                dmptk.write_dmps(self.path(f"in-{method}.csv"), [r.dmp])
                self.assertEqual(read(self.path(f"in-{method}.csv")),
                                 read(self.path(f"pipe-{method}.csv")))
                self.assertEqual(read(self.path(f"in-{method}.log")),
                                 read(self.path(f"pipe-{method}.log")))

    def same(self, name, tool_args, learn, *call):
        """Runs the tool with tool_args and learn(*call, log=...), and compares the two results
        and logs byte for byte; returns the in-process result."""
        pipe, inproc = self.path(f"pipe-{name}"), self.path(f"in-{name}")
        run(*tool_args, "--log", pipe + ".log", "-o", pipe + ".csv")
        r = learn(*call, log=inproc + ".log")
        dmptk.write_dmps(inproc + ".csv", [r.dmp])
        self.assertEqual(read(inproc + ".csv"), read(pipe + ".csv"))
        self.assertEqual(read(inproc + ".log"), read(pipe + ".log"))
        return r

    def test_manifold_learn_options(self):
        target = {"x": 2.1, "y": 0.2}
        cases = (
            ("fixed", ["--method", "fd", "--step", "fixed"], {"method": "fd", "step": "fixed"}),
            ("decaying", ["--method", "fd", "--step", "decaying", "--rate", "0.03",
                          "--stop-on-update"],
             {"method": "fd", "step": "decaying", "rate": 0.03, "stop_on_update": True}),
            ("tolerance", ["--tolerance", "x+y=0.002"], {"tolerance": "x+y=0.002"}),
            ("stall", ["--method", "const", "--rate", "0.01", "--stall", "3",
                       "--stall-fraction", "0.5", "--max-rollouts", "30"],
             {"method": "const", "rate": 0.01, "stall": 3, "stall_fraction": 0.5,
              "max_rollouts": 30}),
            ("repeats", ["--repeats", "3", "-e", NOISY], {"repeats": 3, "env": noisy_env.noisy}),
            ("section", ["--log-section", "two", "--kernel", "tricube", "--bandwidth", "0.8",
                         "--forcing-scale", "none"],
             {"log_section": "two", "kernel": "tricube", "bandwidth": 0.8,
              "forcing_scale": "none"}),
        )
        for name, args, kw in cases:
            with self.subTest(case=name):
                kw = {"max_rollouts": 8, "precision": 1e-6, **kw}
                env = kw.pop("env", throw_env.throw)
                tool_args = ["manifold-learn", "--db", self.db, "-t", "x=2.1,y=0.2", "-e", ENV,
                             "--max-rollouts", "8", "--precision", "1e-6", *args]
                r = self.same(name, tool_args,
                              lambda *a, **k: dmptk.manifold_learn(*a, **k, **kw),
                              self.db, target, env)
                self.assertGreater(r.rollouts, 1)
                if name == "tolerance":
                    self.assertTrue(r.reached)
                if name == "stall":
                    self.assertTrue(r.stalled)
                    self.assertLess(r.rollouts, 30)
                    self.assertEqual(r.dmp.metadata["stalled"], "1")
                if name == "repeats":
                    self.assertEqual(r.dmp.metadata["repeats"], "3")
                    self.assertGreater(float(r.dmp.metadata["spread"]), 0)
                if name == "decaying":
                    self.assertIn("# step=decaying", read(self.path("in-decaying.log")).decode())

    def test_power_learn_options(self):
        (start,) = dmptk.generalize(self.db, [[2.0, 0.0]])
        dmptk.write_dmps(self.path("start.csv"), [start])
        cases = (
            ("model", ["--method", "model"], {"method": "model"}),
            ("model-options", ["--method", "model", "--directions", "3", "--probe", "4",
                               "--radius", "2", "--widen", "1"],
             {"method": "model", "directions": 3, "probe": 4, "radius": 2, "widen": 1}),
            ("model-broyden", ["--method", "model", "--broyden", "--directions", "3",
                               "--shrink", "0.125"],
             {"method": "model", "broyden": True, "directions": 3, "shrink": 0.125}),
            ("power-repeats", ["--repeats", "2", "--batch", "2", "-e", NOISY],
             {"repeats": 2, "batch": 2, "env": noisy_env.noisy}),
            ("cmaes-repeats", ["--method", "cmaes", "--repeats", "3", "--population", "4",
                               "-e", NOISY],
             {"method": "cmaes", "repeats": 3, "population": 4, "env": noisy_env.noisy}),
            ("power-adapt", ["--adapt-variance", "--sigma-clip", "0.5,1.5", "--best", "5"],
             {"adapt_variance": True, "sigma_clip": (0.5, 1.5), "best": 5}),
            ("power-decay", ["--decay", "0.9", "--rollouts-per-update", "2"],
             {"decay": 0.9, "rollouts_per_update": 2}),
            ("model-tolerance", ["--method", "model", "--tolerance", "x+y=0.05",
                                 "--log-section", "three"],
             {"method": "model", "tolerance": "x+y=0.05", "log_section": "three"}),
        )
        for name, args, kw in cases:
            with self.subTest(case=name):
                kw = {"max_rollouts": 12, "seed": 7, **kw}
                env = kw.pop("env", throw_env.throw)
                (again,) = dmptk.read_dmps(self.path("start.csv"))
                tool_args = ["power-learn", "-t", "x=2.2,y=0.1", "-e", ENV, "--max-rollouts",
                             "12", "--seed", "7", *args]
                r = self.same(name, [*tool_args, self.path("start.csv")],
                              lambda *a, **k: dmptk.power_learn(*a, **k, **kw),
                              again, {"x": 2.2, "y": 0.1}, env)
                self.assertGreater(r.rollouts, 1)
                if "repeats" in kw:
                    self.assertEqual(r.dmp.metadata["repeats"], str(kw["repeats"]))

    def test_bad_keywords_say_what_the_tools_say(self):
        (start,) = dmptk.generalize(self.db, [[2.0, 0.0]])
        dmptk.write_dmps(self.path("start.csv"), [start])
        manifold = ["manifold-learn", "--db", self.db, "-t", "x=2.1,y=0.2", "-e", ENV]
        power = ["power-learn", "-t", "x=2.2,y=0.1", "-e", ENV, self.path("start.csv")]
        cases = (
            (manifold, ["--step", "fixed"], {"step": "fixed"}),
            (manifold, ["--stop-on-update"], {"stop_on_update": True}),
            (manifold, ["--method", "fd", "--step", "big"], {"method": "fd", "step": "big"}),
            (manifold, ["--stall-fraction", "0.1"], {"stall_fraction": 0.1}),
            (manifold, ["--stall", "0"], {"stall": 0}),
            (manifold, ["--stall", "2", "--stall-fraction", "1"],
             {"stall": 2, "stall_fraction": 1.0}),
            (manifold, ["--repeats", "0"], {"repeats": 0}),
            (manifold, ["--rate", "0"], {"rate": 0.0}),
            (manifold, ["--log-section", "two"], {"log_section": "two"}),
            (manifold, ["--tolerance", "x+z=0.1"], {"tolerance": "x+z=0.1"}),
            (manifold, ["--kernel", "box"], {"kernel": "box"}),
            (power, ["--method", "cmaes", "--directions", "3"],
             {"method": "cmaes", "directions": 3}),
            (power, ["--widen", "2"], {"widen": 2}),
            (power, ["--broyden"], {"broyden": True}),
            (power, ["--method", "cmaes", "--shrink", "0.5"], {"method": "cmaes", "shrink": 0.5}),
            (power, ["--method", "model", "--shrink", "0"], {"method": "model", "shrink": 0.0}),
            (power, ["--method", "model", "--shrink", "2"], {"method": "model", "shrink": 2.0}),
            (power, ["--method", "model", "--batch", "2"], {"method": "model", "batch": 2}),
            (power, ["--method", "model", "--population", "6"],
             {"method": "model", "population": 6}),
            (power, ["--method", "model", "--directions", "0"],
             {"method": "model", "directions": 0}),
            (power, ["--method", "model", "--probe", "-1"], {"method": "model", "probe": -1.0}),
            (power, ["--method", "model", "--radius", "0"], {"method": "model", "radius": 0.0}),
            (power, ["--method", "newton"], {"method": "newton"}),
            (power, ["--repeats", "1000001"], {"repeats": 1000001}),
            (power, ["--sigma-clip", "0.1,2"], {"sigma_clip": (0.1, 2.0)}),
            (power, ["--tolerance", "x=0.01", "--success", "x"],
             {"tolerance": "x=0.01", "success": "x"}),
        )
        for base, args, kw in cases:
            with self.subTest(tool=base[0], args=args):
                expected = tool_error(*base, *args)
                with self.assertRaises(dmptk.Error) as e:
                    if base is manifold:
                        dmptk.manifold_learn(self.db, {"x": 2.1, "y": 0.2}, throw_env.throw, **kw)
                    else:
                        dmptk.power_learn(start, {"x": 2.2, "y": 0.1}, throw_env.throw, **kw)
                self.assertEqual(str(e.exception), expected)
                self.assertEqual(e.exception.kind, "usage")


if __name__ == "__main__":
    unittest.main(verbosity=2)
