"""Replay files: a zip of one JSON header and one ``.npy`` per array, written atomically.

``replay.json`` holds the metadata, the event log and an index of the arrays (dtype,
shape, codec); ``NAME.npy`` holds array NAME's byte planes (:mod:`.codec`), stored with
deflate. Nothing is pickled: the arrays load with ``allow_pickle=False``. A file that
cannot be read raises :class:`~.replay.ReplayError` with one line naming the problem.
"""

from __future__ import annotations

import contextlib
import io
import json
import lzma
import os
import secrets
import struct
import zipfile
import zlib
from collections.abc import Callable
from pathlib import Path
from typing import Any, BinaryIO

import numpy as np

from mirosot_sim.config import ConfigError
from mirosot_sim.replay import codec
from mirosot_sim.replay.replay import (
    ACTION_FIELDS,
    FIELDS,
    FORMAT,
    VERSION,
    Field,
    Replay,
    ReplayError,
    league_from_dict,
)
from mirosot_sim.state import TEAMS

HEADER = "replay.json"
_EPOCH = (1980, 1, 1, 0, 0, 0)  # fixed member times: the same match gives the same bytes
# whatever reading a damaged archive raises, from zipfile, zlib, numpy or json
_DAMAGE = (
    zipfile.BadZipFile,
    zlib.error,
    lzma.LZMAError,
    EOFError,
    OSError,
    ValueError,
    KeyError,
    TypeError,
    IndexError,
    struct.error,
    NotImplementedError,
    RuntimeError,
)


def _one_line(exc: BaseException) -> str:
    text = " ".join(str(exc).split()) or type(exc).__name__
    return text if len(text) <= 160 else text[:157] + "..."


# --- writing ------------------------------------------------------------------------------


def atomic_write(path: str | os.PathLike, write: Callable[[BinaryIO], None]) -> Path:
    """Write a file through ``write(fh)`` into a temporary file beside it, fsync it, then
    rename it into place: a run stopped part-way never leaves a broken file at ``path``
    (an older file there stays as it was)."""
    path = Path(path)
    parent = path.parent
    if not parent.is_dir():
        raise FileNotFoundError(f"{parent}: no such directory to write {path.name} into")
    tmp = parent / f".{path.name}.{os.getpid()}.{secrets.token_hex(4)}.part"
    try:
        with open(tmp, "xb") as fh:
            write(fh)
            fh.flush()
            os.fsync(fh.fileno())
        os.replace(tmp, path)
    except BaseException:
        with contextlib.suppress(FileNotFoundError):
            os.unlink(tmp)
        raise
    with contextlib.suppress(OSError):  # the rename itself, on file systems that allow it
        fd = os.open(parent, os.O_RDONLY)
        try:
            os.fsync(fd)
        finally:
            os.close(fd)
    return path


def _fields(replay: Replay) -> dict[str, Field]:
    return {**FIELDS, **ACTION_FIELDS} if "actions" in replay.arrays else dict(FIELDS)


def save(replay: Replay, path: str | os.PathLike) -> Path:
    """Write ``replay`` to ``path`` (atomically; see :func:`atomic_write`)."""
    fields = _fields(replay)
    header = dict(replay.meta)
    header.update(format=FORMAT, version=VERSION, rows=len(replay))
    header["arrays"] = {
        name: {"dtype": f.dtype, "shape": list(replay.arrays[name].shape), "codec": f.codec}
        for name, f in fields.items()
    }
    header["events"] = replay.events
    text = json.dumps(header, indent=1, allow_nan=False, ensure_ascii=False)

    def write(fh: BinaryIO) -> None:
        with zipfile.ZipFile(fh, "w", compression=zipfile.ZIP_DEFLATED, compresslevel=6) as zf:
            zf.writestr(_member(HEADER), text.encode("utf-8"))
            for name, f in fields.items():
                a = np.asarray(replay.arrays[name]).astype(f.dtype, copy=False)
                planes = codec.encode(a, f.codec)
                with zf.open(_member(f"{name}.npy"), "w") as out:
                    np.lib.format.write_array(out, planes, allow_pickle=False)

    return atomic_write(path, write)


def _member(name: str) -> zipfile.ZipInfo:
    info = zipfile.ZipInfo(name, date_time=_EPOCH)
    info.compress_type = zipfile.ZIP_DEFLATED
    info.external_attr = 0o644 << 16
    return info


# --- reading ------------------------------------------------------------------------------


def load(path: str | os.PathLike) -> Replay:
    """Read a replay file; anything that is not a readable replay of a version this code
    knows raises :class:`ReplayError` naming the file and the problem."""
    path = Path(path)
    where = str(path)
    if not path.exists():
        raise ReplayError(f"{where}: no such file")
    if path.is_dir():
        raise ReplayError(f"{where}: is a directory, not a replay file")
    try:
        zf = zipfile.ZipFile(path)
    except (zipfile.BadZipFile, OSError, ValueError, EOFError) as exc:
        raise ReplayError(
            f"{where}: not a replay file (not a zip archive, or cut short: {_one_line(exc)})"
        ) from None
    with zf:
        if HEADER not in zf.namelist():
            raise ReplayError(f"{where}: not a mirosot replay (a zip archive without {HEADER})")
        try:
            header = json.loads(zf.read(HEADER).decode("utf-8"))
        except (*_DAMAGE, UnicodeDecodeError) as exc:
            raise ReplayError(f"{where}: corrupt replay ({HEADER}: {_one_line(exc)})") from None
        meta = _check_header(header, where)
        arrays = {}
        for name, spec in header["arrays"].items():
            member = f"{name}.npy"
            try:
                planes = np.load(io.BytesIO(zf.read(member)), allow_pickle=False)
                arrays[name] = codec.decode(
                    planes, spec["codec"], spec["dtype"], tuple(spec["shape"])
                )
            except _DAMAGE as exc:
                raise ReplayError(f"{where}: corrupt replay ({member}: {_one_line(exc)})") from None
    events = header["events"]
    _check_arrays(arrays, meta, where)
    _check_events(events, len(arrays["t"]), where)
    return Replay(meta=meta, events=events, arrays=arrays)


def _check_header(header: Any, where: str) -> dict[str, Any]:
    if not isinstance(header, dict) or header.get("format") != FORMAT:
        raise ReplayError(f"{where}: not a mirosot replay ({HEADER} is not a '{FORMAT}' header)")
    version = header.get("version")
    if isinstance(version, bool) or not isinstance(version, int) or version < 1:
        raise ReplayError(f"{where}: corrupt replay (format version {version!r})")
    if version > VERSION:
        raise ReplayError(
            f"{where}: replay format version {version} is newer than this mirosot-sim "
            f"reads (version {VERSION}); upgrade mirosot-sim to read it"
        )
    need = ("league", "team_sizes", "control_dt", "roles", "path_points", "arrays", "events")
    missing = [k for k in need if k not in header]
    if missing:
        raise ReplayError(f"{where}: corrupt replay ({HEADER} has no '{missing[0]}')")
    sizes = header["team_sizes"]
    if not isinstance(sizes, dict) or not all(
        isinstance(sizes.get(t), int) and sizes[t] >= 0 for t in TEAMS
    ):
        raise ReplayError(f"{where}: corrupt replay (team_sizes {sizes!r})")
    arrays = header["arrays"]
    if not isinstance(arrays, dict) or not all(
        isinstance(s, dict) and {"dtype", "shape", "codec"} <= set(s) for s in arrays.values()
    ):
        raise ReplayError(f"{where}: corrupt replay (bad array index in {HEADER})")
    for name in arrays:
        if name not in FIELDS and name not in ACTION_FIELDS:
            raise ReplayError(f"{where}: corrupt replay (unknown array {name!r})")
    try:
        league_from_dict(header["league"])
    except (*_DAMAGE, ConfigError) as exc:
        raise ReplayError(f"{where}: corrupt replay (league: {_one_line(exc)})") from None
    return {k: v for k, v in header.items() if k not in ("arrays", "events", "rows")}


def _check_arrays(arrays: dict[str, np.ndarray], meta: dict[str, Any], where: str) -> None:
    fields = dict(FIELDS)
    if "actions" in arrays or "action_rows" in arrays:
        fields.update(ACTION_FIELDS)
    missing = [k for k in fields if k not in arrays]
    if missing:
        raise ReplayError(f"{where}: corrupt replay (no array '{missing[0]}')")
    rows = arrays["t"].shape[0] if arrays["t"].ndim == 1 else -1
    if rows < 1:
        raise ReplayError(f"{where}: corrupt replay (no frames)")
    sizes = {
        "N": sum(meta["team_sizes"][t] for t in TEAMS),
        "K": meta["path_points"],
        "A": arrays["actions"].shape[-1] if "actions" in arrays else 0,
    }
    steps = arrays["action_rows"].shape[0] if "action_rows" in arrays else 0
    for name, f in fields.items():
        a = arrays[name]
        lead = steps if name in ACTION_FIELDS else rows
        want = (lead, *(sizes[d] if isinstance(d, str) else d for d in f.shape))
        if a.dtype != np.dtype(f.dtype) or a.shape != want:
            raise ReplayError(
                f"{where}: corrupt replay (array '{name}' is {a.dtype} {a.shape}, "
                f"expected {np.dtype(f.dtype)} {want})"
            )
    if "action_rows" in arrays and len(arrays["action_rows"]):
        r = arrays["action_rows"]
        if r.min() < 0 or r.max() >= rows or (np.diff(r) < 0).any():
            raise ReplayError(f"{where}: corrupt replay (action rows out of order or range)")
    if not np.isfinite(arrays["t"]).all() or (np.diff(arrays["t"]) <= 0).any():
        raise ReplayError(f"{where}: corrupt replay (times not increasing)")
    names, roles = meta["roles"], arrays["roles"]
    if not (isinstance(names, list) and all(isinstance(n, str) for n in names)):
        raise ReplayError(f"{where}: corrupt replay (role names {names!r})")
    if roles.size and not (roles.min() >= -1 and roles.max() < len(names)):
        raise ReplayError(f"{where}: corrupt replay (roles outside the {len(names)} named)")


def _check_events(events: Any, rows: int, where: str) -> None:
    keys = {"t", "kind", "team", "x", "y", "detail", "row"}
    if not isinstance(events, list):
        raise ReplayError(f"{where}: corrupt replay (events are not a list)")
    last = 0
    for i, e in enumerate(events):
        if not isinstance(e, dict) or not keys <= set(e):
            raise ReplayError(f"{where}: corrupt replay (event {i} lacks {sorted(keys)})")
        row = e["row"]
        if isinstance(row, bool) or not isinstance(row, int) or not last <= row < rows:
            raise ReplayError(f"{where}: corrupt replay (event {i} at row {row!r})")
        last = row
