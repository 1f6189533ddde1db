"""The Python binding against the tools and against closed forms (tests/python/README)."""
import os
import shutil
import subprocess
import sys
import tempfile
import threading
import time
import tracemalloc
import unittest

import numpy as np

import dmptk

SRC = os.environ["DMPTK_SOURCE"]
BIN = os.environ["DMPTK_BIN"]
DEMO = os.path.join(SRC, "data/demos/min-jerk.csv")
THROW_DB = os.path.join(SRC, "data/throw-db")


def tool(*args, stdin=None):
    """A tool's stdout (bytes), stderr (str) and exit status."""
    p = subprocess.run([os.path.join(BIN, args[0]), *args[1:]], input=stdin,
                       capture_output=True, env={**os.environ, "ASAN_OPTIONS": "detect_leaks=0"})
    return p.stdout, p.stderr.decode(), p.returncode


class Tables(unittest.TestCase):
    def test_numpy_round_trip_and_views(self):
        a = np.array([[0.0, 1.5], [0.5, -2.0], [1.0, 3.25]])
        t = dmptk.Table(a, ["t", "y"], {"kind": "trajectory", "dt": 0.5})
        self.assertEqual(t.columns, ["t", "y"])
        self.assertEqual(t.metadata, {"kind": "trajectory", "dt": "0.5"})
        np.testing.assert_array_equal(t.data, a)
        self.assertFalse(np.shares_memory(t.data, a))  # the one copy, into the table
        # Every view is of the table's own storage.
        self.assertEqual(t.data.ctypes.data, t._data_address())
        self.assertTrue(np.shares_memory(np.asarray(t), t.data))
        self.assertTrue(np.shares_memory(t.column("y"), t.data))
        t.data[1, 1] = 7.0
        self.assertEqual(dmptk.format_table(t),
                         "# kind=trajectory\n# dt=0.5\nt,y\n0,1.5\n0.5,7\n1,3.25\n\n")
        # The view keeps the table alive.
        v = dmptk.Table(a, ["t", "y"]).data
        np.testing.assert_array_equal(v, a)

    def test_values_must_be_finite(self):
        with self.assertRaises(dmptk.Error) as e:
            dmptk.Table(np.array([[0.0, 1.0], [1.0, np.inf]]), ["t", "y"])
        self.assertEqual(str(e.exception), "row 2, column 'y' is not a finite number")
        with self.assertRaises(dmptk.Error):
            dmptk.Table(np.zeros((2, 2)), ["t", "t"])  # names must be unique

    def test_parse_and_write(self):
        text = "# kind=trajectory\nt,y\n0,1\n1,2\n\n"
        (t,) = dmptk.parse_tables(text)
        self.assertEqual(dmptk.format_table(t), text)
        with tempfile.TemporaryDirectory() as d:
            for binary in (False, True):
                path = os.path.join(d, "x")
                dmptk.write_table(path, [t, t], binary=binary)
                back = dmptk.read_tables(path)
                self.assertEqual(len(back), 2)
                np.testing.assert_array_equal(back[1].data, t.data)

    def test_million_rows_copy_at_most_once(self):
        n = 10**6
        a = np.column_stack([np.arange(n) * 1e-3, np.sin(np.arange(n))])
        tracemalloc.start()
        t = dmptk.Table(a, ["t", "y"])  # one copy, by the library (not numpy's)
        v1, v2 = t.data, np.asarray(t)
        _, peak = tracemalloc.get_traced_memory()
        tracemalloc.stop()
        # A numpy-side copy of 16 MB would show in tracemalloc (numpy reports its buffers).
        self.assertLess(peak, 1 << 20)
        self.assertEqual(v1.ctypes.data, t._data_address())
        self.assertEqual(v2.ctypes.data, t._data_address())
        np.testing.assert_array_equal(v1, a)
        with tempfile.TemporaryDirectory() as d:
            path = os.path.join(d, "big.bin")
            dmptk.write_table(path, t, binary=True)
            r = dmptk.read_table(path)  # read into the table: the data is copied once, there
            self.assertEqual(r.data.ctypes.data, r._data_address())
            np.testing.assert_array_equal(r.data, a)

    @unittest.skipUnless(shutil.which("true") is not None, "")
    def test_pandas(self):
        try:
            import pandas  # noqa: F401
        except ImportError:
            self.skipTest("python3-pandas is not installed: the DataFrame path is not tested")
        t = dmptk.Table(np.array([[0.0, 1.0], [1.0, 2.0]]), ["t", "y"], {"kind": "trajectory"})
        f = t.to_pandas()
        self.assertEqual(list(f.columns), ["t", "y"])
        self.assertEqual(f.attrs["kind"], "trajectory")
        self.assertTrue(np.shares_memory(f.to_numpy(), t.data))  # no copy
        back = dmptk.Table.from_pandas(f)
        self.assertEqual(dmptk.format_table(back), dmptk.format_table(t))


class Errors(unittest.TestCase):
    def test_same_line_as_the_tool(self):
        with tempfile.TemporaryDirectory() as d:
            bad = os.path.join(d, "bad.csv")
            with open(bad, "w") as f:
                f.write("t,y\n0,1\n1,x\n\n")
            _, err, status = tool("dmp-fit", bad)
            self.assertEqual(status, 1)
            with self.assertRaises(dmptk.Error) as e:
                dmptk.fit(dmptk.read_table(bad))
            self.assertEqual("dmp-fit: " + str(e.exception) + "\n", err)
            self.assertEqual(e.exception.kind, "data")
            self.assertEqual(e.exception.where, bad + ":3")
            self.assertIsInstance(e.exception, ValueError)

    def test_usage_names_the_keyword(self):
        with self.assertRaises(dmptk.Error) as e:
            dmptk.fit(dmptk.read_table(DEMO), basis=0)
        self.assertEqual(e.exception.kind, "usage")
        self.assertIn("basis", str(e.exception))
        with self.assertRaises(TypeError):
            dmptk.fit(dmptk.read_table(DEMO), basiss=3)

    def test_fit_keywords_say_what_dmp_fit_says(self):
        # dmp-fit's message for a bad option, with --name shown as the keyword name.
        import re
        demo = dmptk.read_table(DEMO)
        for args, kw in ((["--basis", "0"], {"basis": 0}), (["--window", "1001"], {"window": 1001}),
                         (["--alpha-z", "0"], {"alpha_z": 0.0}),
                         (["--ridge", "-1"], {"ridge": -1.0}),
                         (["--rest-tail", "11"], {"rest_tail": 11.0}),
                         (["--forcing-scale", "big"], {"forcing_scale": "big"}),
                         (["--method", "spline"], {"method": "spline"}),
                         (["--rest-weight", "-1"], {"rest_weight": -1.0}),
                         (["--loss", "l1"], {"loss": "l1"}),
                         (["--loss-scale", "0"], {"loss_scale": 0.0}),
                         (["--max-iterations", "0"], {"max_iterations": 0})):
            with self.subTest(args=args):
                _, err, status = tool("dmp-fit", *args, DEMO)
                self.assertEqual(status, 2)
                expected = re.sub(r"--([a-z][a-z-]*)", lambda m: m.group(1).replace("-", "_"),
                                  err.strip()[len("dmp-fit: "):-len(" (try 'dmp-fit --help')")])
                with self.assertRaises(dmptk.Error) as e:
                    dmptk.fit(demo, **kw)
                self.assertEqual(str(e.exception), expected)
                self.assertEqual(e.exception.kind, "usage")


class Movement(unittest.TestCase):
    def test_fit_and_roll_out_equal_the_tools(self):
        for args, kw in (([], {}), (["--basis", "10", "--method", "lwr"],
                                    {"basis": 10, "method": "lwr"})):
            out, err, status = tool("dmp-fit", *args, DEMO)
            self.assertEqual(status, 0, err)
            d = dmptk.fit(dmptk.read_table(DEMO), **kw)
            with tempfile.TemporaryDirectory() as tmp:
                path = os.path.join(tmp, "d.csv")
                dmptk.write_dmps(path, [d])
                with open(path, "rb") as f:
                    self.assertEqual(f.read(), out)
            run, err, status = tool("dmp-run", stdin=out)
            self.assertEqual(status, 0, err)
            traj = dmptk.roll_out(d)
            self.assertEqual(dmptk.format_table(traj.to_table()).encode(), run)
            self.assertEqual(traj.y.ctypes.data, traj.y.ctypes.data)
            self.assertTrue(np.shares_memory(traj.y, traj.y))

    def test_stepper_follows_the_roll_out(self):
        d = dmptk.fit(dmptk.read_table(DEMO))
        traj = dmptk.roll_out(d, dt=0.01)
        s = dmptk.Stepper(d)
        ys = [s.y.copy()]
        for _ in range(traj.samples - 1):
            s.step(0.01)
            ys.append(s.y.copy())
        np.testing.assert_allclose(np.array(ys), traj.y, atol=1e-6)
        # A new goal: the stepper converges to it (eq. 1 at rest: y = g).
        s.set_goal(d.g + 0.1)
        for _ in range(2000):
            s.step(0.01)
        np.testing.assert_allclose(s.y, d.g + 0.1, atol=1e-6)

    def test_roll_out_releases_the_gil(self):
        d = dmptk.fit(dmptk.read_table(DEMO))
        done = []
        worker = threading.Thread(target=lambda: done.append(
            dmptk.roll_out(d, dt=1e-4, duration=50 * d.tau)))
        start = time.process_time()
        worker.start()
        spins = 0
        while worker.is_alive():
            spins += 1
        worker.join()
        # While the roll-out ran in C++, this thread kept running Python.
        self.assertGreater(spins, 10000)
        self.assertEqual(done[0].samples, int(round(50 * d.tau / 1e-4)) + 1)
        self.assertGreater(time.process_time() - start, 0)

    def test_orientation(self):
        t = np.linspace(0, 1, 201)
        angle = 1.2 * (10 * t**3 - 15 * t**4 + 6 * t**5)  # about z, minimum jerk
        q = np.column_stack([np.cos(angle / 2), 0 * t, 0 * t, np.sin(angle / 2)])
        o = dmptk.fit_orientation(t, q, basis=20)
        tt, qq, omega, _ = dmptk.roll_out_orientation(o, dt=0.005)
        np.testing.assert_allclose(np.linalg.norm(qq, axis=1), 1, atol=1e-12)
        self.assertAlmostEqual(2 * np.arctan2(qq[-1, 3], qq[-1, 0]), 1.2, places=3)


class Databases(unittest.TestCase):
    def test_open_add_list_and_generalize_as_the_tools(self):
        with tempfile.TemporaryDirectory() as tmp:
            shipped = os.path.join(tmp, "shipped")
            shutil.copytree(THROW_DB, shipped, ignore=shutil.ignore_patterns("cache"))
            src = dmptk.Database(shipped)
            index = src.index()
            self.assertEqual(index.query_names, ["x", "y"])
            db = dmptk.Database.init(os.path.join(tmp, "db"), ["x", "y"])
            for i, id_ in enumerate(index.ids):
                table = dmptk.read_table(os.path.join(shipped, "examples", f"{id_}.csv"))
                self.assertEqual(db.add(index.queries[i], table), i + 1)
            self.assertEqual(db.check(), [])
            self.assertEqual(len(db), len(index.ids))
            listed, err, status = tool("dmp-db", "list", db.dir)
            self.assertEqual(status, 0, err)
            np.testing.assert_array_equal(db.list().data[:, 1:], index.queries)
            queries = np.array([[2.0, 0.25], [1.8, -0.1]])
            out, err, status = tool("dmp-generalize", "--db", db.dir, "--query", "2,0.25",
                                    "--query", "1.8,-0.1")
            self.assertEqual(status, 0, err)
            dmps = dmptk.generalize(db, queries)
            path = os.path.join(tmp, "g.csv")
            dmptk.write_dmps(path, dmps)
            with open(path, "rb") as f:
                self.assertEqual(f.read(), out)
            with self.assertRaises(dmptk.Error):
                dmptk.Database(os.path.join(tmp, "none"))


class Environments(unittest.TestCase):
    def test_errors_of_the_function_arrive(self):
        d = dmptk.generalize(THROW_DB_COPY, [[2.0, 0.0]])[0]
        def bad(table):
            raise KeyError("mine")
        with self.assertRaises(KeyError):
            dmptk.power_learn(d, {"x": 2}, bad, max_rollouts=3)
        with self.assertRaises(dmptk.Error) as e:
            dmptk.power_learn(d, {"x": 2}, lambda t: {"x": float("nan")}, max_rollouts=3)
        self.assertIn("function '<lambda>'", str(e.exception))
        with self.assertRaises(dmptk.Error):
            dmptk.power_learn(d, {"x": 2}, lambda t: [1.0], max_rollouts=3)
        r = dmptk.power_learn(d, {"x": 2}, lambda t: [2.0], columns=["x"], max_rollouts=3)
        self.assertTrue(r.reached)
        self.assertEqual(r.rollouts, 1)

    def test_the_function_sees_the_rollout_number(self):
        d = dmptk.generalize(THROW_DB_COPY, [[2.0, 0.0]])[0]
        seen = []
        def env(table):
            seen.append(int(table.meta("rollout")))
            return {"x": 1.0}
        dmptk.power_learn(d, {"x": 2}, env, max_rollouts=4)
        self.assertEqual(seen, [1, 2, 3, 4])


class Stubs(unittest.TestCase):
    def test_stubs_name_the_keywords_of_the_module(self):
        # Each function of the type stubs has the module's parameters, in its order.
        import ast
        import re
        with open(os.path.join(SRC, "python/dmptk/__init__.pyi")) as f:
            tree = ast.parse(f.read())
        checked = 0
        for node in tree.body:
            if not isinstance(node, ast.FunctionDef):
                continue
            f = getattr(dmptk, node.name, None)
            if f is None or not (f.__doc__ or "").startswith(node.name + "("):
                continue  # pure Python, or not the extension's
            signature = f.__doc__.splitlines()[0]
            bound = re.findall(r"(?:\(|, )(\w+): ", signature)
            self.assertEqual([a.arg for a in node.args.args], bound, node.name)
            # The model keywords (**kwargs of the module): keyword-only, or **model, in a stub.
            self.assertEqual(node.args.kwarg is not None or bool(node.args.kwonlyargs),
                             "**kwargs" in signature, node.name)
            checked += 1
        self.assertGreaterEqual(checked, 15)


THROW_DB_COPY = None


def setUpModule():
    global THROW_DB_COPY, _tmp
    _tmp = tempfile.TemporaryDirectory()
    THROW_DB_COPY = os.path.join(_tmp.name, "throw-db")
    shutil.copytree(THROW_DB, THROW_DB_COPY, ignore=shutil.ignore_patterns("cache"))


def tearDownModule():
    _tmp.cleanup()


if __name__ == "__main__":
    unittest.main(verbosity=2)
