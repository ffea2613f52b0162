"""Errors and the checks every reader makes before it opens a path."""
import contextlib
import mmap
import os
import stat
import struct


class NotASlungFile(ValueError):
    """The path is not a Slung file or campaign: not HDF5, damaged, a directory
    or a special file, or HDF5 that Slung did not write. The message names the
    path and the reason (for a damaged object, which one)."""


_KINDS = ((stat.S_ISDIR, "a directory"), (stat.S_ISFIFO, "a FIFO"), (stat.S_ISSOCK, "a socket"),
          (stat.S_ISCHR, "a character device"), (stat.S_ISBLK, "a block device"))


def kind(mode):
    """'a directory', 'a FIFO', … for a stat mode that is not a regular file."""
    return next((name for test, name in _KINDS if test(mode)), "not a regular file")


def check_regular_file(path, what):
    """Raises FileNotFoundError when `path` does not exist, NotASlungFile when it
    is not a regular file. Checked before opening: opening a FIFO blocks until a
    writer comes."""
    try:
        mode = os.stat(path).st_mode
    except FileNotFoundError:
        raise FileNotFoundError(f"'{path}' does not exist") from None
    except OSError as e:
        raise NotASlungFile(f"'{path}' is not {what}: it cannot be examined ({e.strerror})") from e
    if not stat.S_ISREG(mode):
        raise NotASlungFile(f"'{path}' is not {what}: it is {kind(mode)}, not a regular file")


def check_global_heaps(path):
    """libhdf5 1.10 trusts the object sizes in a global heap collection (where
    every variable-length string lives: each text attribute of a Slung file):
    a damaged size makes the first string read copy past the collection (a
    segmentation fault) or loop forever. Each collection is checked first."""
    with open(path, "rb") as f:
        if os.fstat(f.fileno()).st_size < 16:
            return
        try:
            data = mmap.mmap(f.fileno(), 0, access=mmap.ACCESS_READ)
        except (OSError, ValueError):  # a file system without mmap, or a file that shrank
            data = f.read()
    try:
        at = data.find(b"GCOL")
        while at != -1:
            if data[at + 4:at + 8] == b"\x01\0\0\0":  # a version-1 header, not stray bytes
                problem = _heap_problem(data, at)
                if problem:
                    raise NotASlungFile(f"'{path}' is damaged: the global heap collection at "
                                        f"byte {at} {problem}")
            at = data.find(b"GCOL", at + 1)
    finally:
        if isinstance(data, mmap.mmap):
            data.close()


def _heap_problem(m, at):
    """What is wrong with the collection at `at` (8-byte lengths), or None. Its
    objects must tile it: a 16-byte header (index, references, size), then the
    size padded to 8 bytes; the free-space object (index 0) counts its header."""
    if at + 16 > len(m):
        return "is cut by the end of the file"
    end = at + struct.unpack_from("<Q", m, at + 8)[0]
    if end > len(m):
        return "extends past the end of the file"
    p = at + 16
    while p + 16 <= end:
        index, _, _, size = struct.unpack_from("<HHIQ", m, p)
        need = size if index == 0 else 16 + (size + 7) // 8 * 8
        if need > end - p or (index == 0 and need < 16):
            return f"has an object (index {index}) of {size} bytes that does not fit in it"
        p += need
    return None


def short(value, limit=60):
    """repr(value), cut to `limit` characters for a message."""
    text = repr(value)
    return text if len(text) <= limit else text[: limit - 3] + "..."


@contextlib.contextmanager
def reading(path, what):
    """Turns any error raised while `what` is read from the open file `path`
    into NotASlungFile. h5py maps HDF5's errors onto OSError, RuntimeError,
    KeyError (a damaged object header), ValueError, TypeError…; once the file
    has opened, each of them means damaged or crafted content."""
    try:
        yield
    except NotASlungFile:
        raise
    except Exception as e:  # noqa: BLE001 - see the docstring
        raise NotASlungFile(f"'{path}' is damaged or was not written by Slung: {what} cannot be "
                            f"read ({type(e).__name__}: {e})") from e


def exit_on_bad_input(main):
    """Runs a script's `main()`. A path that does not exist (exit 66), or a file
    that is not what Slung writes (exit 65: NotASlungFile, a missing group or
    dataset), ends it with one line naming it instead of a traceback, as the
    `slung` commands exit."""
    import sys

    script = os.path.basename(sys.argv[0])
    try:
        main()
    except FileNotFoundError as e:
        print(f"{script}: error: {e}", file=sys.stderr)
        sys.exit(66)
    except (NotASlungFile, KeyError) as e:
        print(f"{script}: error: {e.args[0] if isinstance(e, KeyError) and e.args else e}",
              file=sys.stderr)
        sys.exit(65)
