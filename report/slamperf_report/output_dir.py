"""The report folder, by the rule of every slamperf result folder: a missing or empty folder is
used as it is; a non-empty one is refused unless --overwrite is given, and then replaced whole,
but only when it holds a report this package made (so a typo never deletes a user's folder)."""

from __future__ import annotations

import os
import shutil
from typing import Iterable

# In the <head> of every page templates/report.html.j2 renders.
MARKER = "<title>slamperf report</title>"


class OutputDirError(Exception):
    """A folder the report must not be written into (a usage error: exit status 2)."""


def _is_report(path: str) -> bool:
    try:
        with open(os.path.join(path, "index.html"), encoding="utf-8", errors="replace") as f:
            return MARKER in f.read(4096)
    except OSError:
        return False


def _within(path: str, folder: str) -> bool:
    p, d = os.path.realpath(path), os.path.realpath(folder)
    return p == d or p.startswith(d.rstrip(os.sep) + os.sep)


def check(path: str, overwrite: bool, inputs: Iterable[str] = ()) -> bool:
    """Raises OutputDirError when `path` may not be written; True when it holds an earlier
    report that replace() will remove."""
    if not path:
        raise OutputDirError("-o '': the output directory must not be an empty string")
    name = f"output directory '{path}'"
    if not os.path.lexists(path):
        return False
    if not os.path.isdir(path):
        raise OutputDirError(f"{name} exists and is not a directory")
    if not os.listdir(path):
        return False
    if not overwrite:
        raise OutputDirError(f"{name} is not empty; pass --overwrite to replace it")
    if not _is_report(path):
        raise OutputDirError(f"{name} is not empty and is not a slamperf report output "
                             "(no index.html of a slamperf report): not replacing it, "
                             "even with --overwrite")
    for run in inputs:
        if _within(run, path):
            raise OutputDirError(f"{name} holds the input '{run}', which --overwrite would delete")
    return True


def replace(path: str) -> None:
    """Empties `path` (the folder itself stays: it may be a mount point or a link) or creates it."""
    if not os.path.isdir(path):
        os.makedirs(path)
        return
    for entry in os.listdir(path):
        full = os.path.join(path, entry)
        if os.path.isdir(full) and not os.path.islink(full):
            shutil.rmtree(full)
        else:
            os.remove(full)
