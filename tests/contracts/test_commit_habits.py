"""Commit subjects stay readable in a one-line log: at most 72 characters (issue 18 item 7).

Checked on every commit after 0766a9c, the last one before the rule (older subjects were
written to no such limit). Skipped, with the reason, outside a git checkout or in a clone too
shallow to hold that commit.
"""

import subprocess
from pathlib import Path

import pytest

REPO = Path(__file__).resolve().parents[2]
SINCE = "0766a9c"
MAX_SUBJECT = 72


def _git(*args):
    return subprocess.run(["git", "-C", str(REPO), *args], capture_output=True, text=True)


def test_commit_subjects_are_at_most_72_characters():
    if _git("rev-parse", "--git-dir").returncode != 0:
        pytest.skip("not a git checkout")
    if _git("cat-file", "-e", f"{SINCE}^{{commit}}").returncode != 0:
        pytest.skip(f"commit {SINCE} is not in this clone (shallow)")
    log = _git("log", "--format=%h %s", f"{SINCE}..HEAD")
    assert log.returncode == 0, log.stderr
    long = [line for line in log.stdout.splitlines()
            if len(line.split(" ", 1)[1] if " " in line else "") > MAX_SUBJECT]
    assert not long, f"subjects over {MAX_SUBJECT} characters: {long}"
