"""dmptk: robot skills from previous experience (Nemec, Vuga and Ude).

Dynamic movement primitives (fit, roll-out, the step interface), the example
database and its generalization, and the learners (learning on the manifold,
PoWER, CMA-ES, the model-based step) with a Python function as the
environment.  The whole API, with an example per call, is in doc/python.md
(installed as share/doc/dmptk/python.md).

Tables are numpy arrays without a copy: ``table.data`` and
``numpy.asarray(table)`` view the table's own storage.  ``table.to_pandas()``
and ``Table.from_pandas(frame)`` convert to and from pandas DataFrames when
pandas is installed (it is not a dependency).
"""

from ._dmptk import (  # noqa: F401
    Database,
    DatabaseIndex,
    Dmp,
    Error,
    Integrator,
    LearnResult,
    OrientationDmp,
    Stepper,
    Table,
    Trajectory,
    fit,
    fit_orientation,
    format_table,
    generalize,
    manifold_learn,
    parse_tables,
    power_learn,
    read_dmps,
    read_table,
    read_tables,
    reproduction_error,
    roll_out_orientation,
    serve,
    write_dmps,
    write_table,
)

__version__ = "0.1.0"


def roll_out(dmp, dt=None, duration=None, velocities=False, accelerations=False):
    """Integrates ``dmp`` (eqs. 1-3) every ``dt`` s over ``duration`` s, as dmp-run.

    ``dt`` defaults to the DMP's sample_dt (else 0.002), ``duration`` to tau.
    Returns a Trajectory; use an Integrator to reuse the workspace.
    """
    return Integrator().roll_out(dmp, dt, duration, velocities, accelerations)


def _to_pandas(self):
    """The table as a pandas DataFrame over the same storage (no copy)."""
    import pandas

    frame = pandas.DataFrame(self.data, columns=self.columns, copy=False)
    frame.attrs.update(self.metadata)
    return frame


def _from_pandas(frame, metadata=None):
    """A Table of a DataFrame's columns (one copy); metadata defaults to frame.attrs."""
    if metadata is None:
        metadata = {str(k): v for k, v in frame.attrs.items()}
    return Table(frame.to_numpy(dtype="float64"), [str(c) for c in frame.columns], metadata)


Table.to_pandas = _to_pandas
Table.from_pandas = staticmethod(_from_pandas)

__all__ = [
    "Database", "DatabaseIndex", "Dmp", "Error", "Integrator", "LearnResult", "OrientationDmp",
    "Stepper", "Table", "Trajectory", "fit", "fit_orientation", "format_table", "generalize",
    "manifold_learn", "parse_tables", "power_learn", "read_dmps", "read_table", "read_tables",
    "reproduction_error", "roll_out", "roll_out_orientation", "serve", "write_dmps",
    "write_table",
]
