"""Bad replay files give one-line errors; writing never leaves a broken file behind."""

from __future__ import annotations

import json
import zipfile

import numpy as np
import pytest

from mirosot_sim.cli import main
from mirosot_sim.replay import ReplayError, load, save
from mirosot_sim.replay import io as replay_io


def refused(path, *needles: str) -> str:
    with pytest.raises(ReplayError) as info:
        load(path)
    message = str(info.value)
    assert "\n" not in message and str(path) in message
    for needle in needles:
        assert needle in message, message
    return message


def rewrite_header(src, dst, **changes) -> None:
    """Copy a replay, changing keys of its JSON header."""
    with zipfile.ZipFile(src) as zin, zipfile.ZipFile(dst, "w") as zout:
        for info in zin.infolist():
            data = zin.read(info)
            if info.filename == "replay.json":
                header = json.loads(data)
                header.update(changes)
                data = json.dumps(header).encode()
            zout.writestr(info, data)


def member_data_offset(path, name: str) -> tuple[int, int]:
    """Where a member's compressed bytes start in the file, and how many there are."""
    with zipfile.ZipFile(path) as zf:
        info = zf.getinfo(name)
    raw = path.read_bytes()
    start = info.header_offset
    name_len = int.from_bytes(raw[start + 26 : start + 28], "little")
    extra_len = int.from_bytes(raw[start + 28 : start + 30], "little")
    return start + 30 + name_len + extra_len, info.compress_size


def test_a_truncated_file(replay_file, tmp_path):
    _, path = replay_file
    raw = path.read_bytes()
    for keep in (len(raw) // 2, len(raw) - 10, 100, 0):
        cut = tmp_path / f"cut{keep}.mrsreplay"
        cut.write_bytes(raw[:keep])
        refused(cut, "not a replay file")


@pytest.mark.parametrize("member", ["robots.npy", "replay.json"])
def test_flipped_bytes(replay_file, tmp_path, member):
    _, path = replay_file
    raw = bytearray(path.read_bytes())
    start, size = member_data_offset(path, member)
    for i in range(start + size // 3, start + size // 3 + 8):
        raw[i] ^= 0x5A
    bad = tmp_path / "flipped.mrsreplay"
    bad.write_bytes(bytes(raw))
    refused(bad, "corrupt replay", member)


def test_a_zip_that_is_not_a_replay(tmp_path):
    foreign = tmp_path / "foreign.mrsreplay"
    np.savez_compressed(foreign.with_suffix(".npz"), a=np.arange(3))
    foreign.write_bytes(foreign.with_suffix(".npz").read_bytes())
    refused(foreign, "not a mirosot replay", "without replay.json")
    other = tmp_path / "other.mrsreplay"
    with zipfile.ZipFile(other, "w") as zf:
        zf.writestr("replay.json", json.dumps({"format": "something-else"}))
    refused(other, "not a mirosot replay")
    text = tmp_path / "notes.mrsreplay"
    text.write_text("hello")
    refused(text, "not a replay file")


def test_a_version_from_the_future(replay_file, tmp_path):
    _, path = replay_file
    future = tmp_path / "future.mrsreplay"
    rewrite_header(path, future, version=99)
    refused(future, "format version 99 is newer", "upgrade")


def test_inconsistent_contents(replay_file, tmp_path):
    replay, path = replay_file
    bad = tmp_path / "sizes.mrsreplay"
    rewrite_header(path, bad, team_sizes={"blue": 5, "yellow": 3})
    refused(bad, "corrupt replay")
    bad = tmp_path / "league.mrsreplay"
    rewrite_header(path, bad, league={"name": "x", "team_size": 99})
    refused(bad, "corrupt replay (league", "team_size")
    bad = tmp_path / "roles.mrsreplay"
    rewrite_header(path, bad, roles=["goalkeeper"])
    refused(bad, "corrupt replay (roles outside")
    bad = tmp_path / "events.mrsreplay"
    rewrite_header(path, bad, events=[{"t": 0, "kind": "goal"}])
    refused(bad, "corrupt replay (event 0")


def test_a_pickled_array_is_never_loaded(replay_file, tmp_path):
    _, path = replay_file
    bad = tmp_path / "pickled.mrsreplay"
    with zipfile.ZipFile(path) as zin, zipfile.ZipFile(bad, "w") as zout:
        for info in zin.infolist():
            data = zin.read(info)
            if info.filename == "t.npy":
                import io

                buf = io.BytesIO()
                np.save(buf, np.array([object()], dtype=object), allow_pickle=True)
                data = buf.getvalue()
            zout.writestr(info, data)
    refused(bad, "corrupt replay (t.npy", "allow_pickle")


def test_missing_files_and_directories(tmp_path):
    refused(tmp_path / "nothing.mrsreplay", "no such file")
    refused(tmp_path, "is a directory")


def test_a_write_killed_half_way_leaves_the_old_file_and_no_debris(replay_file, monkeypatch):
    replay, path = replay_file
    before = path.read_bytes()
    calls = {"n": 0}
    real = replay_io.codec.encode

    def dies_on_the_fourth_array(a, codec):
        calls["n"] += 1
        if calls["n"] == 4:
            raise KeyboardInterrupt  # as if the run were stopped mid-write
        return real(a, codec)

    monkeypatch.setattr(replay_io.codec, "encode", dies_on_the_fourth_array)
    with pytest.raises(KeyboardInterrupt):
        save(replay, path)
    new = path.with_name("new.mrsreplay")
    calls["n"] = 0
    with pytest.raises(KeyboardInterrupt):
        save(replay, new)
    assert path.read_bytes() == before and not new.exists()
    assert sorted(p.name for p in path.parent.iterdir()) == [path.name]  # no temporary files
    monkeypatch.undo()
    assert load(path).arrays["t"].shape == replay.arrays["t"].shape


@pytest.mark.parametrize("command", [["verify"], ["watch"], ["render", "-o", "x.mp4"]])
def test_the_commands_report_a_bad_file_on_one_line_with_status_2(
    replay_file, tmp_path, capsys, command
):
    _, path = replay_file
    cut = tmp_path / "cut.mrsreplay"
    cut.write_bytes(path.read_bytes()[:1000])
    assert main([command[0], str(cut), *command[1:]]) == 2
    err = capsys.readouterr().err
    assert len(err.strip().splitlines()) == 1 and "not a replay file" in err
    assert "Traceback" not in err
