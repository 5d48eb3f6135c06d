"""Shared by the tests/cli check_*.py scripts."""
import shutil


def finish(problems, work, detail=""):
    """Prints the problems (and `detail`) and returns 1, or removes the scratch directory and
    returns 0."""
    if problems:
        print("\n".join(problems) + (f"\n{detail}" if detail else ""))
        return 1
    shutil.rmtree(work, ignore_errors=True)
    return 0
