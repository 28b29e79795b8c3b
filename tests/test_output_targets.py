"""Outputs that are not plain files are never destroyed (issue 19 item 4): a character device or a FIFO is written
directly, ``-`` is standard output, a symbolic link is followed to its file (the link stays), a folder, block device
or socket is refused in one sentence. Devices are copies made with ``os.mknod`` in a temporary folder, never /dev."""
import os
import socket
import stat
import subprocess
import sys
import threading
from pathlib import Path

import pytest

import cafaxc
from cafaxc.files import OutputError, atomic_open, atomic_path, atomic_write, check_output_file, output_target

SRC = Path(cafaxc.__file__).resolve().parent
ENV = {**os.environ, "PYTHONPATH": str(SRC.parent)}
root_only = pytest.mark.skipif(os.geteuid() != 0, reason="os.mknod of a character device needs root")


def _null_device(folder):
    """A copy of /dev/null (character device 1:3) in ``folder``."""
    path = folder / "null"
    os.mknod(path, stat.S_IFCHR | 0o666, os.makedev(1, 3))
    return path


def _read_fifo(path, into):
    with open(path, "rb") as fh:
        into.append(fh.read())


@root_only
def test_a_character_device_is_written_directly_and_survives(tmp_path):
    device = _null_device(tmp_path)
    check_output_file(device, overwrite=True)
    atomic_write(device, "a" * 52_000)
    with atomic_path(device) as tmp:
        tmp.write_bytes(b"b" * 1000)
    assert stat.S_ISCHR(os.lstat(device).st_mode)
    assert os.stat(device).st_rdev == os.makedev(1, 3)
    assert sorted(p.name for p in tmp_path.iterdir()) == ["null"]  # no temporary file beside it


@root_only
def test_simulate_to_a_device_keeps_the_device(tmp_path):
    device = _null_device(tmp_path)
    proc = subprocess.run([sys.executable, "-m", "cafaxc", "simulate", "--model", "hill", "--duration", "0.05",
                           "--out", str(device), "--force"], capture_output=True, text=True, env=ENV, timeout=300)
    assert proc.returncode == 0, proc.stderr
    assert stat.S_ISCHR(os.lstat(device).st_mode)
    assert os.path.getsize(device) == 0


@pytest.mark.parametrize("writer", ["open", "path"])
def test_a_fifo_reader_gets_the_bytes(tmp_path, writer):
    fifo = tmp_path / "pipe"
    os.mkfifo(fifo)
    got = []
    reader = threading.Thread(target=_read_fifo, args=(fifo, got), daemon=True)
    reader.start()
    payload = b"time,force\n" + b"0.1,2.0\n" * 20_000  # larger than a pipe's buffer
    assert output_target(fifo).kind == "stream"
    if writer == "open":
        with atomic_open(fifo, "wb") as fh:
            fh.write(payload)
    else:
        with atomic_path(fifo) as tmp:
            tmp.write_bytes(payload)
    reader.join(timeout=60)
    assert not reader.is_alive()
    assert got == [payload]
    assert stat.S_ISFIFO(os.lstat(fifo).st_mode)
    assert sorted(p.name for p in tmp_path.iterdir()) == ["pipe"]


def test_a_symbolic_link_is_followed_and_survives(tmp_path):
    (tmp_path / "data").mkdir()
    real = tmp_path / "data" / "run.csv"
    real.write_text("old")
    os.chmod(real, 0o640)
    link = tmp_path / "link.csv"
    link.symlink_to(Path("data") / "run.csv")  # relative, resolved against the link's folder
    with pytest.raises(FileExistsError):
        check_output_file(link)
    check_output_file(link, overwrite=True)
    atomic_write(link, "new")
    assert link.is_symlink() and os.readlink(link) == os.path.join("data", "run.csv")
    assert real.read_text() == "new"
    assert real.stat().st_mode & 0o777 == 0o640  # the target's permissions are kept
    with atomic_path(link) as tmp:
        assert tmp.parent == real.parent  # the temporary file is beside the target, so os.replace stays atomic
        tmp.write_text("newer")
    assert link.is_symlink() and real.read_text() == "newer"
    assert sorted(p.name for p in (tmp_path / "data").iterdir()) == ["run.csv"]


def test_a_dangling_symbolic_link_creates_its_target(tmp_path):
    link = tmp_path / "link.csv"
    link.symlink_to(tmp_path / "later.csv")
    check_output_file(link)  # nothing exists to overwrite
    atomic_write(link, "x")
    assert link.is_symlink()
    assert (tmp_path / "later.csv").read_text() == "x"
    broken = tmp_path / "broken.csv"
    broken.symlink_to(tmp_path / "no" / "such" / "x.csv")
    with pytest.raises(OutputError, match=r"^output file '.*broken.csv' \(a symbolic link to '.*x.csv'\): the "
                                          r"folder '.*such' does not exist$"):
        check_output_file(broken)


def test_a_looping_link_a_folder_and_a_socket_are_refused(tmp_path):
    loop = tmp_path / "loop"
    loop.symlink_to(tmp_path / "loop")
    with pytest.raises(OutputError, match=r"^--out '.*loop' \(a symbolic link to '.*loop'\) cannot be used: Too "
                                          r"many levels of symbolic links$"):
        check_output_file(loop, option="--out")
    with pytest.raises(OutputError, match="is a folder; expected a file name"):
        atomic_write(tmp_path, "x")
    to_folder = tmp_path / "to_folder"
    to_folder.symlink_to(tmp_path)
    with pytest.raises(OutputError, match="a symbolic link to .* is a folder"):
        check_output_file(to_folder, overwrite=True)
    sock_path = tmp_path / "s"
    with socket.socket(socket.AF_UNIX) as sock:
        sock.bind(str(sock_path))
        with pytest.raises(OutputError, match=r"is a socket; expected a regular file, a character device, a FIFO"):
            check_output_file(sock_path, overwrite=True)
        with pytest.raises(OutputError, match="is a socket"):
            atomic_write(sock_path, "x")
        assert stat.S_ISSOCK(os.lstat(sock_path).st_mode)


@root_only
def test_a_block_device_is_refused(tmp_path):
    block = tmp_path / "blk"
    os.mknod(block, stat.S_IFBLK | 0o600, os.makedev(7, 200))  # a loop-device number; never opened
    with pytest.raises(OutputError, match="is a block device"):
        atomic_write(block, "x")
    assert stat.S_ISBLK(os.lstat(block).st_mode)


def test_dash_is_standard_output_with_the_file_bytes(tmp_path, capfd):
    result = cafaxc.simulate("hill", duration=0.02)
    result.to_csv(tmp_path / "run.csv")
    assert check_output_file("-") == "-"
    result.to_csv("-")
    out, _ = capfd.readouterr()
    assert out.encode() == (tmp_path / "run.csv").read_bytes()


def test_simulate_out_dash_writes_standard_output(tmp_path):
    args = ["simulate", "--model", "hill", "--duration", "0.05"]
    to_stdout = subprocess.run([sys.executable, "-m", "cafaxc", *args, "--out", "-"], capture_output=True,
                               env=ENV, timeout=300)
    assert to_stdout.returncode == 0, to_stdout.stderr
    assert to_stdout.stderr == b""
    subprocess.run([sys.executable, "-m", "cafaxc", *args, "--out", str(tmp_path / "r.csv")], check=True, env=ENV,
                   capture_output=True, timeout=300)
    assert to_stdout.stdout == (tmp_path / "r.csv").read_bytes()
    assert not (tmp_path / "-").exists() and not Path("-").exists()


def test_a_link_to_a_pipe_in_proc_is_written_directly(tmp_path):
    """``/proc/self/fd/N`` links to 'pipe:[…]', a name no folder holds: written through the link, never replaced."""
    read_end, write_end = os.pipe()
    try:
        path = f"/proc/self/fd/{write_end}"
        assert output_target(path).kind == "stream"
        check_output_file(path, overwrite=True)
        atomic_write(path, "through the pipe\n")
        assert os.read(read_end, 100) == b"through the pipe\n"
    finally:
        os.close(read_end)
        os.close(write_end)


def test_simulate_out_proc_self_stdout_reaches_standard_output(tmp_path):
    args = [sys.executable, "-m", "cafaxc", "simulate", "--model", "hill", "--duration", "0.05"]
    proc = subprocess.run([*args, "--out", "/proc/self/fd/1", "--force"], capture_output=True, env=ENV, timeout=300)
    assert proc.returncode == 0, proc.stderr
    subprocess.run([*args, "--out", str(tmp_path / "r.csv")], check=True, env=ENV, capture_output=True, timeout=300)
    assert proc.stdout == (tmp_path / "r.csv").read_bytes()


def test_an_empty_output_name_is_refused(capsys):
    from cafaxc.cli import main

    assert main(["simulate", "--out", ""]) == 2
    assert capsys.readouterr().err == "cafaxc: error: --out is empty; expected a file name (or '-' for standard " \
                                      "output)\n"


def test_out_dash_keeps_messages_off_standard_output(tmp_path):
    """``cafaxc opensim import … --out -``: standard output holds the TOML file alone, the message goes to stderr."""
    osim = tmp_path / "m.osim"
    osim.write_text('<?xml version="1.0" encoding="UTF-8" ?><OpenSimDocument Version="40000"><Model name="t">'
                    '<ForceSet><objects><Thelen2003Muscle name="m1"><max_isometric_force>800</max_isometric_force>'
                    '</Thelen2003Muscle></objects></ForceSet></Model></OpenSimDocument>')
    cmd = [sys.executable, "-m", "cafaxc", "opensim", "import", str(osim), "--out"]
    proc = subprocess.run([*cmd, "-"], capture_output=True, env=ENV, timeout=300)
    assert proc.returncode == 0, proc.stderr
    assert b"wrote 1 muscle (m1)" in proc.stderr
    subprocess.run([*cmd, str(tmp_path / "m.toml")], check=True, env=ENV, capture_output=True, timeout=300)
    assert proc.stdout == (tmp_path / "m.toml").read_bytes()
