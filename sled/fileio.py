"""Atomic file output: nothing half-written on failure.

Every writer in the project goes through :func:`atomic_path`: the content is written
to a temporary file in the destination folder, which is renamed over the destination
only once it is complete (``os.replace`` is atomic on one file system). On any error
the temporary file is removed and the destination is left as it was.
"""

from __future__ import annotations

import os
import shutil
import tempfile
from collections.abc import Iterator
from contextlib import contextmanager
from pathlib import Path


@contextmanager
def atomic_path(path: str | os.PathLike) -> Iterator[Path]:
    """Yield a temporary path next to ``path``; rename it to ``path`` if the block succeeds.

    The temporary name keeps the destination's suffix, so writers that infer the format
    from it (matplotlib, trimesh, numpy) behave as for the destination itself.
    """
    target = Path(path)
    folder = target.parent if str(target.parent) else Path(".")
    folder.mkdir(parents=True, exist_ok=True)
    fd, tmp = tempfile.mkstemp(dir=folder, prefix=f".{target.name}.", suffix=target.suffix)
    os.close(fd)
    tmp_path = Path(tmp)
    # mkstemp creates the file 0600; give the result the permissions a plain open() would
    # (or keep those of the file it replaces).
    mode = target.stat().st_mode & 0o777 if target.exists() else 0o666 & ~_umask()
    os.chmod(tmp_path, mode)
    try:
        yield tmp_path
        os.replace(tmp_path, target)
    except BaseException:
        tmp_path.unlink(missing_ok=True)
        raise


@contextmanager
def atomic_directory(path: str | os.PathLike) -> Iterator[Path]:
    """Yield a temporary folder next to ``path``; put it in place of ``path`` on success.

    An existing folder at ``path`` is replaced only once the new one is complete; on
    any error the temporary folder is removed and ``path`` is left as it was.
    """
    final = Path(path).resolve()
    final.parent.mkdir(parents=True, exist_ok=True)
    if final.exists() and not final.is_dir():
        raise ValueError(f"{final} exists and is not a folder")
    tmp = Path(tempfile.mkdtemp(dir=final.parent, prefix=f".{final.name}.tmp-"))
    os.chmod(tmp, 0o777 & ~_umask())  # mkdtemp makes it 0700
    try:
        yield tmp
        old = None
        if final.exists():
            old = Path(tempfile.mkdtemp(dir=final.parent, prefix=f".{final.name}.old-"))
            os.replace(final, old / final.name)
        os.replace(tmp, final)
        if old is not None:
            shutil.rmtree(old, ignore_errors=True)
    except BaseException:
        shutil.rmtree(tmp, ignore_errors=True)
        raise


def _umask() -> int:
    current = os.umask(0)
    os.umask(current)
    return current


def write_text(path: str | os.PathLike, text: str) -> None:
    """Write ``text`` to ``path`` atomically (UTF-8)."""
    with atomic_path(path) as tmp:
        tmp.write_text(text, encoding="utf-8")


def save_figure(fig, path: str | os.PathLike, *, close: bool = False, **savefig_kwargs) -> None:
    """Save a matplotlib figure to ``path`` atomically (format from the suffix).

    ``close``: also close the figure (pyplot), whether or not the save succeeds.
    """
    target = Path(path)
    fmt = savefig_kwargs.pop("format", target.suffix.lstrip(".") or "png")
    try:
        with atomic_path(target) as tmp:
            fig.savefig(tmp, format=fmt, **savefig_kwargs)
    finally:
        if close:
            import matplotlib.pyplot as plt

            plt.close(fig)
