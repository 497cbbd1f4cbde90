"""Where a command writes: never over its own inputs, one writer per directory, and a
directory of files replaced as one set.

- `check_outputs`: an output path that is (or, for a directory output, holds) an input of
  the same command, or cannot be written, is a UserError before any work.
- `writer_lock`: an exclusive `flock` on `.<name>.lock` beside the directory; a second
  writer gets a UserError at once (the lock goes with the process, even on kill -9).
- `read_set`: reads that are retried when the directory was replaced meanwhile.
- `staged_dir`: the files are written into a new sibling directory, which then takes the
  old one's place in one rename (Linux `renameat2(RENAME_EXCHANGE)`; elsewhere two renames),
  so a reader sees the old set or the new set; the staging directory is removed on every
  path, and one left by a kill is removed by the next writer.
"""

from __future__ import annotations

import contextlib
import ctypes
import errno
import fcntl
import os
import shutil
import tempfile
from collections.abc import Iterator
from pathlib import Path

from ttp_drake.errors import UserError
from ttp_drake.io import check_writable, current_umask


def _same_or_inside(a: Path, b: Path) -> bool:
    """True if `a` is `b` or lies inside it (both resolved)."""
    return a == b or b in a.parents


def check_outputs(outputs: dict[str, object], inputs: dict[str, object],
                  directories: tuple[str, ...] = ()) -> None:
    """Before any work: `outputs` and `inputs` map a flag to a path (None: not given). A file
    output must be writable and must not be an input, nor a file inside an input directory;
    an output in `directories` is replaced as a whole, so no input may lie inside it."""
    ins = {flag: Path(p).resolve() for flag, p in inputs.items() if p is not None}
    for oflag, o in outputs.items():
        if o is None:
            continue
        out = Path(o).resolve()
        is_dir = oflag in directories
        for iflag, inp in ins.items():
            if is_dir:
                hit = _same_or_inside(inp, out)
            else:
                hit = out == inp or (inp.is_dir() and inp in out.parents and out.exists())
            if hit:
                raise UserError(f"{oflag}: {o}: {'is or holds' if is_dir else 'is'} the input of "
                                f"{iflag} ({inputs[iflag]}); writing it would replace that input; "
                                "choose another path")
        if not is_dir:
            check_writable(o, oflag)


def lock_path(directory: Path) -> Path:
    d = Path(directory).resolve()
    return d.parent / f".{d.name}.lock"


@contextlib.contextmanager
def writer_lock(directory: str | os.PathLike) -> Iterator[None]:
    """Held while one command writes into `directory`; a second gets a UserError."""
    path = lock_path(Path(directory))
    path.parent.mkdir(parents=True, exist_ok=True)
    while True:
        fd = os.open(path, os.O_RDWR | os.O_CREAT, 0o666)
        try:
            fcntl.flock(fd, fcntl.LOCK_EX | fcntl.LOCK_NB)
        except BlockingIOError:
            os.close(fd)
            raise UserError(f"{directory}: another ttp-drake command is writing here "
                            f"(it holds {path}); wait for it or choose another directory") from None
        try:  # the holder before us may have removed the file after we opened it: retry
            if os.fstat(fd).st_ino == os.stat(path).st_ino:
                break
        except FileNotFoundError:
            pass
        os.close(fd)
    try:
        yield
    finally:
        with contextlib.suppress(FileNotFoundError):
            os.unlink(path)
        os.close(fd)


_RENAME_EXCHANGE = 2
_AT_FDCWD = -100


def _exchange(a: Path, b: Path) -> bool:
    """Atomically swap two paths (Linux 3.15+, glibc 2.28+); False where unsupported."""
    try:
        fn = ctypes.CDLL(None, use_errno=True).renameat2
    except (OSError, AttributeError):
        return False
    r = fn(_AT_FDCWD, os.fsencode(a), _AT_FDCWD, os.fsencode(b), _RENAME_EXCHANGE)
    if r == 0:
        return True
    err = ctypes.get_errno()
    if err in (errno.EINVAL, errno.ENOSYS, errno.ENOTSUP):
        return False
    raise OSError(err, os.strerror(err), str(b))


def _fsync_dir(d: Path) -> None:
    fd = os.open(d, os.O_RDONLY)
    try:
        os.fsync(fd)
    finally:
        os.close(fd)


def _copy(src: Path, dst: Path) -> None:
    """`src`'s files into `dst` (copies, not links: a writer that rewrote a file in place
    would otherwise change the old set too); temporary files left by a kill are not copied."""
    shutil.copytree(src, dst, dirs_exist_ok=True, ignore=shutil.ignore_patterns(".*.tmp"))


def remove_stale_staging(directory: Path) -> None:
    d = Path(directory).resolve()
    for stale in d.parent.glob(f".{d.name}.new-*"):
        shutil.rmtree(stale, ignore_errors=True)


@contextlib.contextmanager
def staged_dir(directory: str | os.PathLike, keep: bool = True) -> Iterator[Path]:
    """Yields a new directory beside `directory` to write the set into (holding the current
    files when `keep`); on a normal exit it replaces `directory` at once, on an exception it
    is removed and `directory` is as it was. Call under `writer_lock`."""
    final = Path(directory).resolve()
    final.parent.mkdir(parents=True, exist_ok=True)
    if final.exists() and not final.is_dir():
        raise UserError(f"{directory}: exists and is not a directory")
    remove_stale_staging(final)
    try:
        new = Path(tempfile.mkdtemp(dir=final.parent, prefix=f".{final.name}.new-"))
    except OSError as e:
        raise UserError(f"{directory}: cannot write there: {e.strerror or e}") from None
    try:
        os.chmod(new, 0o777 & ~current_umask())
        if keep and final.is_dir():
            _copy(final, new)
        yield new
        for f in new.iterdir():
            if f.is_file():
                with open(f, "rb") as fh:
                    os.fsync(fh.fileno())
        if final.is_dir():
            if not _exchange(new, final):  # two renames: a moment with no directory
                old = Path(tempfile.mkdtemp(dir=final.parent, prefix=f".{final.name}.new-"))
                os.replace(final, old / "old")
                os.replace(new, final)
                new = old
        else:
            os.replace(new, final)
            new = None
        _fsync_dir(final.parent)
    except OSError as e:
        raise UserError(f"{directory}: cannot write: {e.strerror or e}") from None
    finally:
        if new is not None:
            shutil.rmtree(new, ignore_errors=True)


def read_set(directory: str | os.PathLike, read, attempts: int = 5):
    """`read(directory)` for files of a directory that `staged_dir` may replace meanwhile:
    read again while the directory was swapped during the read, so the result comes from one
    set (the old or the new), never from both."""
    path = Path(directory)

    def identity() -> tuple[int, int]:  # the inode alone may be reused by the next set
        st = path.stat()
        return st.st_ino, st.st_ctime_ns

    for _ in range(attempts):
        before = identity()
        try:
            out = read(path)
        except (UserError, OSError):
            if identity() == before:
                raise
            continue  # a file went with the old set
        if identity() == before:
            return out
    raise UserError(f"{directory}: replaced {attempts} times while being read; try again")

