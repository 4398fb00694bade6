"""Safe outputs: files appear whole or not at all, and nothing is overwritten unasked; and
the run metadata written beside every result (:func:`run_metadata`)."""

from __future__ import annotations

import json
import os
import platform
import subprocess
import sys
import tempfile
import time
from contextlib import contextmanager
from pathlib import Path
from typing import Any, Iterator, Mapping

import numpy as np

from ._version import __version__

__all__ = ["atomic_path", "write_json", "save_npz", "save_figure", "check_output_dir", "prepare_output_dir",
           "git_commit", "run_metadata"]


@contextmanager
def atomic_path(path: str | Path, suffix: str | None = None) -> Iterator[Path]:
    """Yield a temporary path beside ``path``; on success it is renamed onto ``path``.

    On an exception the temporary file is removed and ``path`` is untouched.
    ``suffix`` (default: that of ``path``) keeps writers that look at the extension happy.
    """
    path = Path(path)
    path.parent.mkdir(parents=True, exist_ok=True)
    fd, tmp = tempfile.mkstemp(dir=path.parent, prefix=f".{path.name}.", suffix=suffix or path.suffix)
    os.close(fd)
    tmp_path = Path(tmp)
    try:
        yield tmp_path
        umask = os.umask(0)
        os.umask(umask)
        os.chmod(tmp_path, 0o666 & ~umask)  # mkstemp makes 0600; give the usual mode
        os.replace(tmp_path, path)
    finally:
        if tmp_path.exists():
            tmp_path.unlink()


def write_json(path: str | Path, data: Any) -> None:
    """Write ``data`` as indented JSON, atomically."""
    with atomic_path(path) as tmp:
        tmp.write_text(json.dumps(data, indent=2, default=_json_default) + "\n")


def read_json(path: str | Path, what: str) -> Any:
    """The JSON content of ``path``; a missing file raises ``FileNotFoundError`` and a corrupt
    one ``ValueError``, both naming ``what`` (e.g. "gait file") and the path."""
    p = Path(path)
    if not p.is_file():
        raise FileNotFoundError(f"{what} {p} is missing")
    try:
        return json.loads(p.read_text())
    except (json.JSONDecodeError, UnicodeDecodeError) as exc:
        raise ValueError(f"{what} {p} is corrupt: {exc}") from None


def save_npz(path: str | Path, **arrays: np.ndarray) -> None:
    """``numpy.savez_compressed``, atomically."""
    with atomic_path(path, suffix=".npz") as tmp:
        np.savez_compressed(tmp, **arrays)


def save_figure(fig, path: str | Path, **kwargs) -> None:
    """``fig.savefig``, atomically (format from ``path``'s extension)."""
    path = Path(path)
    with atomic_path(path) as tmp:
        fig.savefig(tmp, format=path.suffix.lstrip(".") or "png", **kwargs)


def check_output_dir(path: str | Path, overwrite: bool = False) -> Path:
    """Refuse an output folder that is a file, or non-empty without ``overwrite``; create
    nothing (call it before any work, :func:`prepare_output_dir` when writing)."""
    p = Path(path)
    if p.exists() and not p.is_dir():
        raise ValueError(f"output path {str(p)!r} exists and is not a folder")
    if p.is_dir() and any(p.iterdir()) and not overwrite:
        raise ValueError(f"output folder {str(p)!r} is not empty; pass --overwrite to replace its results")
    return p


def prepare_output_dir(path: str | Path, overwrite: bool = False) -> Path:
    """Create an output folder; refuse a non-empty existing one unless ``overwrite``."""
    p = check_output_dir(path, overwrite)
    p.mkdir(parents=True, exist_ok=True)
    return p


def _json_default(obj: Any) -> Any:
    if isinstance(obj, np.ndarray):
        return obj.tolist()
    if isinstance(obj, np.generic):
        return obj.item()
    if isinstance(obj, Path):
        return str(obj)
    raise TypeError(f"cannot write {type(obj).__name__} as JSON")


def git_commit() -> str | None:
    """The source tree's git commit, or None (not a checkout, or no git)."""
    try:
        root = Path(__file__).resolve().parents[1]
        r = subprocess.run(["git", "-C", str(root), "rev-parse", "HEAD"], capture_output=True, text=True, timeout=5)
        return r.stdout.strip() or None
    except (OSError, subprocess.SubprocessError):
        return None


def run_metadata(extra: Mapping[str, Any] | None = None, first: Mapping[str, Any] | None = None) -> dict[str, Any]:
    """What produced a result: package version, git commit, command, library versions, time.

    ``first`` entries come before these (e.g. the experiment's name and config), ``extra``
    after them (e.g. the versions of torch and stable-baselines3, or the gaits run).
    """
    import numba

    return {
        **(dict(first) if first else {}),
        "package": "bridgewalk",
        "version": __version__,
        "git_commit": git_commit(),
        "command": sys.argv,
        "python": platform.python_version(),
        "numpy": np.__version__,
        "numba": numba.__version__,
        "created": time.strftime("%Y-%m-%dT%H:%M:%S%z"),
        **(dict(extra) if extra else {}),
    }
