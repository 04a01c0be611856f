"""docs/python.md's examples run: every ```python block, in the repository's root (as the
page's paths are), each in a fresh namespace."""

import os
import re

import pytest


def _blocks(root):
    text = (root / "docs" / "python.md").read_text()
    return re.findall(r"^```python\n(.*?)^```", text, re.S | re.M)


def test_the_page_has_examples_of_every_new_function(root):
    code = "\n".join(_blocks(root))
    for call in ("m.frf(", "track_file=", "railvib.explain(", "m.plot(", "track_profile=",
                 "railvib.profile_spectrum("):
        assert call in code, call


@pytest.mark.parametrize("index", range(6))
def test_each_python_block_runs(root, index, monkeypatch):
    blocks = _blocks(root)
    assert len(blocks) == 6, "a block added or removed: update the range"
    monkeypatch.chdir(root)
    exec(compile(blocks[index], f"docs/python.md block {index + 1}", "exec"), {"__name__": "docs"})
    assert os.getcwd() == str(root)
