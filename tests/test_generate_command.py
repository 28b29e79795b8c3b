"""``python -m cafaxc.engines.generate``'s command line: bad input is one sentence (its output is checked by
tests/test_generated_kernels.py)."""
import pytest

from cafaxc.engines.generate import main


def test_into_a_file_is_one_sentence_and_writes_nothing(tmp_path, capsys):
    # it was a FileExistsError traceback from mkdir
    target = tmp_path / "a_file"
    target.write_text("mine\n")
    with pytest.raises(SystemExit) as stop:
        main(["--into", str(target)])
    assert stop.value.code == 2
    err = capsys.readouterr().err.strip().splitlines()
    assert err[-1].endswith(f"--into '{target}' is a file; expected a folder to write the kernel modules into")
    assert target.read_text() == "mine\n"
