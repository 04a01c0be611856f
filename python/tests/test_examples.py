"""The repository's example data are what their scripts write."""

import subprocess
import sys


def test_the_example_profile_is_its_scripts_output(root):
    written = subprocess.run(
        [sys.executable, str(root / "examples" / "profile.py")], capture_output=True, text=True, check=True
    ).stdout
    assert written == (root / "examples" / "profile.csv").read_text()
