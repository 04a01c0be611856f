"""The `railvib` command pip installs (railvib._cli:main, the Rust CLI inside the extension)
against the binary."""

import pathlib
import subprocess
import sys

import pytest

from railvib import _native

COMMAND = pathlib.Path(sys.executable).parent / "railvib"


def _run(program, *args):
    return subprocess.run([str(program), *args], capture_output=True, text=True, check=False)


@pytest.fixture(scope="module")
def command():
    if not COMMAND.exists():
        pytest.fail(f"pip install ./python puts no `railvib` command beside {sys.executable}")
    return COMMAND


@pytest.mark.parametrize(
    "args",
    [
        ["--version"],
        ["rms", "--model", "rigid", "--speed", "200", "--format", "json"],
        ["explain", "E15"],
    ],
)
def test_the_installed_command_is_the_binary(command, cli, args):
    mine, theirs = _run(command, *args), _run(cli.path, *args)
    assert mine.returncode == theirs.returncode == 0, mine.stderr
    assert mine.stdout == theirs.stdout and mine.stdout.strip()


def test_its_errors_and_exit_status_are_the_binary_s(command, cli):
    for args in (["rms", "--model", "rigid", "--speed", "-5"], ["rms", "--model", "rigid", "--speed", "200", "--set", "kzc=0"], ["nosuch"]):
        mine, theirs = _run(command, *args), _run(cli.path, *args)
        assert mine.returncode == theirs.returncode != 0, args
        assert mine.stderr == theirs.stderr, args


def test_the_entry_point_is_declared_and_calls_the_native_cli():
    from importlib.metadata import entry_points

    (ep,) = [e for e in entry_points(group="console_scripts") if e.name == "railvib"]
    assert ep.value == "railvib._cli:main"
    # The native function returns the exit status rather than exiting.
    assert _native.cli(["railvib", "explain", "E9999"]) == 2
