"""The command line the package is checked against: ``RAILVIB_CLI``, or the workspace's
release build, or its debug build (``cargo test`` builds it)."""

import json
import os
import pathlib
import subprocess

import pytest

ROOT = pathlib.Path(__file__).resolve().parents[2]


def _cli() -> pathlib.Path:
    given = os.environ.get("RAILVIB_CLI")
    if given:
        return pathlib.Path(given)
    for profile in ("release", "debug"):
        path = ROOT / "target" / profile / "railvib"
        if path.exists():
            return path
    pytest.exit("no railvib binary: build it (cargo build --release) or set RAILVIB_CLI", 2)


class Cli:
    """Runs ``railvib`` in the repository root."""

    def __init__(self, path: pathlib.Path) -> None:
        self.path = path

    def run(self, *args: str) -> subprocess.CompletedProcess:
        return subprocess.run(
            [str(self.path), *args], cwd=ROOT, capture_output=True, text=True, check=False
        )

    def json(self, *args: str) -> dict:
        done = self.run(*args, "--format", "json")
        assert done.returncode == 0, done.stderr
        return json.loads(done.stdout)

    def csv(self, *args: str) -> tuple:
        """Header and rows of a CSV the command prints (floats parsed exactly)."""
        done = self.run(*args)
        assert done.returncode == 0, done.stderr
        lines = done.stdout.strip().splitlines()
        return lines[0].split(","), [[float(x) for x in line.split(",")] for line in lines[1:]]


@pytest.fixture(scope="session")
def cli() -> Cli:
    return Cli(_cli())


@pytest.fixture(scope="session")
def root() -> pathlib.Path:
    return ROOT
