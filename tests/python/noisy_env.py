"""The throw of share/examples/python/throw_env.py with a noise that only the roll-out number
decides (its `rollout` metadata): each execution of one movement lands elsewhere, the same in
process and through the pipe. Run as a script it is an --env command (dmptk.serve)."""
import math
import os
import sys

sys.path.insert(0, os.path.join(os.environ["DMPTK_SOURCE"], "share/examples/python"))
import throw_env  # noqa: E402


def noisy(table):
    n = int(table.meta("rollout"))
    landed = throw_env.throw(table)
    return {"x": landed["x"] + 0.004 * math.sin(7.0 * n),
            "y": landed["y"] + 0.003 * math.cos(5.0 * n)}


if __name__ == "__main__":
    import dmptk

    dmptk.serve(noisy)
    sys.exit(0)
