"""railvib.explain against `railvib explain`: the same text, the same refusal."""

import pytest

import railvib


@pytest.mark.parametrize("code", ["E0015", "E15", "15", "W0001", "w1"])
def test_explain_is_the_command_s_text(cli, code):
    done = cli.run("explain", code)
    assert done.returncode == 0, done.stderr
    text = railvib.explain(code)
    assert text == done.stdout and len(text.splitlines()) > 5


def test_explain_without_a_code_lists_every_code(cli):
    done = cli.run("explain")
    assert done.returncode == 0
    listed = railvib.explain()
    assert listed == done.stdout
    assert listed.splitlines()[0].startswith("E0001  ")
    assert any(line.startswith("W0001  ") for line in listed.splitlines())


def test_an_unknown_code_is_a_value_error_with_the_command_s_message(cli):
    with pytest.raises(ValueError) as e:
        railvib.explain("E9999")
    done = cli.run("explain", "E9999")
    assert done.returncode == 2
    assert done.stderr.strip() == f"error: {e.value}"
    assert "codes are E0001 to" in str(e.value)
    with pytest.raises(TypeError, match="code"):
        railvib.explain(15)
